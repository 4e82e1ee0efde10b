#include "common/scenario/sensing_yaml.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/core/error.hpp"

namespace tcf {
namespace {

void read_pose(const YamlField& field, PoseErrorModel& pose) {
  field.expect_map({}, {"position_white_m", "attitude_white_rad", "position_bias_m",
                        "attitude_bias_rad", "bias_time_s"});
  auto read = [&](const char* key, double& value, double hi) {
    if (field.has(key)) value = field.child(key).as_number_in(0.0, hi);
  };
  read("position_white_m", pose.position_white_m, 10.0);
  read("attitude_white_rad", pose.attitude_white_rad, 1.0);
  read("position_bias_m", pose.position_bias_m, 10.0);
  read("attitude_bias_rad", pose.attitude_bias_rad, 1.0);
  if (field.has("bias_time_s"))
    pose.bias_time_s = field.child("bias_time_s").as_number_in(0.01, 1e6);
}

SensingModel base_model(const YamlField& field) {
  const std::string name = field.as_string();
  if (name == "default") return SensingModel{};
  if (name == "ideal") return SensingModel::ideal();
  field.fail(fmt::format("unknown sensing model '{}' (default or ideal)", name));
}

// Normalised radius at which the radial factor r (1 + k1 r^2 + k2 r^4) stops growing, or
// infinity when it grows everywhere up to r_max.
double fold_radius(double k1, double k2, double r_max) {
  for (double r = 0.0; r <= r_max; r += 1e-3) {
    if (1.0 + 3.0 * k1 * r * r + 5.0 * k2 * r * r * r * r <= 0.05) return r;
  }
  return INFINITY;
}

}  // namespace

SensingModel read_sensing(const YamlField& root) {
  if (!root.has("sensing")) return SensingModel{};
  const YamlField field = root.child("sensing");
  if (field.node.IsScalar()) return base_model(field);
  field.expect_map({}, {"model", "pose", "lens", "exposure_s", "image_noise_gray",
                        "exposure_gain_sigma", "undistort"});
  const SensingModel base = field.has("model") ? base_model(field.child("model")) : SensingModel{};
  SensingModel s = base;
  if (field.has("pose")) read_pose(field.child("pose"), s.pose);
  if (field.has("lens")) {
    const YamlField lens = field.child("lens");
    const std::vector<double> k = lens.as_numbers(4);
    for (int i = 0; i < 4; ++i) {
      const double limit = i < 2 ? 1.0 : 0.1;
      if (std::abs(k[i]) > limit) {
        lens.element(i).fail(
            fmt::format("{} must be in [-{}, {}]", i < 2 ? "k" : "p", limit, limit));
      }
      s.lens[i] = k[i];
    }
  }
  if (field.has("exposure_s")) s.exposure_s = field.child("exposure_s").as_number_in(0.0, 0.1);
  if (field.has("image_noise_gray")) {
    s.image_noise_gray = field.child("image_noise_gray").as_number_in(0.0, 100.0);
  }
  if (field.has("exposure_gain_sigma")) {
    s.exposure_gain_sigma = field.child("exposure_gain_sigma").as_number_in(0.0, 1.0);
  }
  if (field.has("undistort")) s.undistort = field.child("undistort").as_bool();
  SensingModel compare = s;
  compare.model = base.model;
  if (!(compare == base)) s.model = "custom";
  return s;
}

void apply_sensing(Scenario& scenario, const YamlField* root) {
  const auto& lens = scenario.sensing.lens;
  for (RobotTypeParams& type : scenario.robot_types) {
    if (!type.camera) continue;
    CameraConfig& camera = *type.camera;
    camera.distortion = lens;
    // The undistorted radius of the image corner is at most a few times the distorted one
    // for any accepted lens; the sim inverts the lens over that range.
    const double corner = std::hypot(std::max(camera.cx_px, camera.width_px - camera.cx_px),
                                     std::max(camera.cy_px, camera.height_px - camera.cy_px)) /
                          camera.focal_px;
    double r = corner;  // smallest undistorted radius whose distorted radius reaches it
    for (double u = 0.0; u <= 4.0 * corner; u += 1e-3) {
      if (u * (1.0 + lens[0] * u * u + lens[1] * u * u * u * u) >= 1.05 * corner) {
        r = u;
        break;
      }
      r = INFINITY;
    }
    if (!std::isfinite(r) || std::isfinite(fold_radius(lens[0], lens[1], r))) {
      const std::string reason =
          "the lens folds back inside the image of a camera (1 + 3 k1 r^2 + 5 k2 r^4 must stay "
          "> 0 up to the image corner)";
      if (root == nullptr) throw InputError("sensing.lens: " + reason);
      root->child("sensing").child("lens").fail(reason);
    }
  }
}

std::string sensing_to_yaml(const SensingModel& s) {
  if (s == SensingModel{}) return "sensing: default\n";
  if (s == SensingModel::ideal()) return "sensing: ideal\n";
  const PoseErrorModel& p = s.pose;
  return fmt::format(
      "sensing: {{model: default, pose: {{position_white_m: {}, attitude_white_rad: {}, "
      "position_bias_m: {}, attitude_bias_rad: {}, bias_time_s: {}}}, lens: [{}, {}, {}, {}], "
      "exposure_s: {}, image_noise_gray: {}, exposure_gain_sigma: {}, undistort: {}}}\n",
      p.position_white_m, p.attitude_white_rad, p.position_bias_m, p.attitude_bias_rad,
      p.bias_time_s, s.lens[0], s.lens[1], s.lens[2], s.lens[3], s.exposure_s, s.image_noise_gray,
      s.exposure_gain_sigma, s.undistort);
}

}  // namespace tcf
