// foxglove.FrameTransform written directly (frame_transform_text, the recorder's /tf of
// every robot and step) is byte for byte what the json tree's dump() writes, for values that
// exercise nlohmann's number formatting (integral doubles, negatives, exponents, the yaw
// quaternion's signs) and times past one second; and it parses to the hand-computed fields.
#include "dashboard/record/foxglove_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tcf::dash::fox {
namespace {

TEST(FoxgloveJson, FrameTransformTextEqualsTheJsonDump) {
  struct Case {
    std::uint64_t ns;
    double x, y, z, yaw;
  };
  const Case cases[] = {{0, 0.0, 0.0, 0.0, 0.0},
                        {100000000, 1.0, -2.5, 2.0, M_PI},
                        {297300000000ULL, 12.345678901234, -0.000012, 1e21, -M_PI / 2},
                        {4000000001ULL, -3.0e-7, 7.0, 0.1 + 0.2, 3.0}};
  for (const Case& c : cases) {
    EXPECT_EQ(frame_transform_text(c.ns, "world", "r7", c.x, c.y, c.z, c.yaw),
              frame_transform(c.ns, "world", "r7", c.x, c.y, c.z, c.yaw).dump());
  }
}

TEST(FoxgloveJson, FrameTransformTextFields) {
  const auto tf = nlohmann::json::parse(
      frame_transform_text(2500000000ULL, "world", "r12", 1.5, -2.0, 0.25, M_PI / 2));
  EXPECT_EQ(tf["timestamp"]["sec"], 2);
  EXPECT_EQ(tf["timestamp"]["nsec"], 500000000);
  EXPECT_EQ(tf["parent_frame_id"], "world");
  EXPECT_EQ(tf["child_frame_id"], "r12");
  EXPECT_DOUBLE_EQ(tf["translation"]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(tf["translation"]["y"].get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(tf["translation"]["z"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(tf["rotation"]["z"].get<double>(), std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(tf["rotation"]["w"].get<double>(), std::sqrt(0.5));
  EXPECT_EQ(tf["rotation"]["x"].get<double>(), 0.0);
}

TEST(FoxgloveJson, FrameIdsWithQuotesAreEscaped) {
  EXPECT_EQ(frame_transform_text(0, "wo\"rld", "r\n1", 0, 0, 0, 0),
            frame_transform(0, "wo\"rld", "r\n1", 0, 0, 0, 0).dump());
}

}  // namespace
}  // namespace tcf::dash::fox
