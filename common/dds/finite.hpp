#pragma once
// Finite checks of the IDL's geometry types, shared by the sample validators.
#include <cmath>

#include "idl/geometry.h"

namespace tcf::dds {

inline bool finite(const tcf_msg_Pose& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.roll) &&
         std::isfinite(p.pitch) && std::isfinite(p.yaw);
}

inline bool finite(const tcf_msg_Twist& v) {
  return std::isfinite(v.vx) && std::isfinite(v.vy) && std::isfinite(v.vz) &&
         std::isfinite(v.yaw_rate);
}

}  // namespace tcf::dds
