// The POI conversions both sides use (common/perception/poi_messages): what the agent writes
// is what the coordinator reads back, field for field, covariance row-major as the IDL says.
#include "common/perception/poi_messages.hpp"

#include <gtest/gtest.h>

namespace tcf::perception {
namespace {

TEST(PoiMessages, AnEstimateRoundTripsWithARowMajorCovariance) {
  PoiEstimate e;
  e.id = 4;
  e.tag_id = 4;
  e.position_m = {1.5, -2.25, 0.125};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e.covariance_m2(r, c) = 10.0 * r + c;
  }
  e.observations = 17;
  const tcf_msg_PoiEstimate msg = to_message(e, 2, 340, 9);
  EXPECT_EQ(msg.robot_id, 2);
  EXPECT_EQ(msg.step, 340);
  EXPECT_EQ(msg.revision, 9);
  EXPECT_EQ(msg.covariance_m2[1], 1.0);   // row 0, column 1
  EXPECT_EQ(msg.covariance_m2[5], 12.0);  // row 1, column 2
  const PoiEstimate back = from_message(msg);
  EXPECT_EQ(back.id, 4);
  EXPECT_EQ(back.tag_id, 4);
  EXPECT_EQ(back.position_m, e.position_m);
  EXPECT_EQ(back.covariance_m2, e.covariance_m2);
  EXPECT_EQ(back.observations, 17);
}

TEST(PoiMessages, ADetectionRoundTripsWithTheSamplesRobotAndStep) {
  RawObservation o;
  o.tag_id = 586;
  o.position_m = {3.0, 4.0, -0.5};
  o.range_m = 6.5;
  const tcf_msg_PoiDetection d = to_message(o);
  const RawObservation back = from_message(d, 1, 1234567890123LL);
  EXPECT_EQ(back.tag_id, 586);
  EXPECT_EQ(back.position_m, o.position_m);
  EXPECT_EQ(back.range_m, 6.5);
  EXPECT_EQ(back.robot_id, 1);
  EXPECT_EQ(back.step, 1234567890123L);
  EXPECT_EQ(back.camera_m, Eigen::Vector3d::Zero());  // not sent
}

}  // namespace
}  // namespace tcf::perception
