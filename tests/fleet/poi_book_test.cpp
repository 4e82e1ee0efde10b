// The coordinator's POI book (coordinator/mission/poi_book.hpp): newest revisions win, frames
// are taken once, and a lost robot's part comes back from its JSON bit for bit.
#include "coordinator/mission/poi_book.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tcf::mission {
namespace {

perception::PoiEstimate estimate(int tag, double x) {
  perception::PoiEstimate e;
  e.id = e.tag_id = tag;
  e.position_m = {x, std::nextafter(1.0 / 3.0, 1.0), -0.0};  // digits a short print loses
  e.covariance_m2 = Eigen::Matrix3d::Identity() * 1e-5;
  e.covariance_m2(0, 1) = e.covariance_m2(1, 0) = 3.3e-7;
  e.observations = 4;
  e.inlier_weight = 3.75;
  return e;
}

perception::RawObservation seen(int robot, long step, int tag, double x) {
  perception::RawObservation o;
  o.robot_id = robot;
  o.step = step;
  o.tag_id = tag;
  o.position_m = {x, 2.0, 0.0};
  o.range_m = 1.9;
  return o;
}

TEST(PoiBook, NewestRevisionWinsAndFramesAreTakenOnce) {
  PoiBook book;
  EXPECT_TRUE(book.add_estimate(2, 5, estimate(7, 1.0)));
  EXPECT_FALSE(book.add_estimate(2, 4, estimate(7, 9.0)));  // an older one sent again
  EXPECT_EQ(book.estimates().at({2, 7}).position_m.x(), 1.0);
  EXPECT_EQ(book.revisions().at(2), 5);
  EXPECT_TRUE(book.add_frame(2, 30, {seen(2, 30, 7, 1.0), seen(2, 30, 8, 4.0)}));
  EXPECT_FALSE(book.add_frame(2, 30, {seen(2, 30, 7, 1.0)}));
  EXPECT_EQ(book.detections().size(), 2u);
  EXPECT_EQ(book.detection_counts().at({2, 7}), 1);
}

TEST(PoiBook, ALostRobotsPartComesBackBitForBit) {
  PoiBook book;
  book.add_estimate(1, 3, estimate(4, 0.1));
  book.add_estimate(2, 2, estimate(7, 0.1 + 0.2));
  book.add_estimate(2, 6, estimate(9, -12.345678901234567));
  book.add_frame(1, 10, {seen(1, 10, 4, 0.5)});
  book.add_frame(2, 10, {seen(2, 10, 7, 0.7), seen(2, 10, 9, 0.9)});
  book.add_frame(2, 15, {seen(2, 15, 7, 0.71)});
  // Through text, as the file is written and read.
  const nlohmann::json json = nlohmann::json::parse(lost_pois_to_json(book, {2}).dump());

  PoiBook restored;
  restore_lost_pois(json, restored);
  ASSERT_EQ(restored.estimates().size(), 2u);  // robot 2's only
  for (const int tag : {7, 9}) {
    const perception::PoiEstimate& a = book.estimates().at({2, tag});
    const perception::PoiEstimate& b = restored.estimates().at({2, tag});
    EXPECT_EQ(a.position_m, b.position_m);  // exact, also the sign of -0.0
    EXPECT_EQ(std::signbit(a.position_m.z()), std::signbit(b.position_m.z()));
    EXPECT_EQ(a.covariance_m2, b.covariance_m2);
    EXPECT_EQ(a.observations, b.observations);
    EXPECT_EQ(a.inlier_weight, b.inlier_weight);
  }
  EXPECT_EQ(restored.revisions().at(2), 6);
  ASSERT_EQ(restored.detections().size(), 3u);
  EXPECT_EQ(restored.detections()[2].position_m.x(), 0.71);
  EXPECT_EQ(restored.detection_counts().at({2, 7}), 2);
  // The frames are known: the same frame sent again by DDS is not counted twice, nor is
  // an estimate of an older revision taken.
  EXPECT_FALSE(restored.add_frame(2, 15, {seen(2, 15, 7, 0.71)}));
  EXPECT_FALSE(restored.add_estimate(2, 1, estimate(7, 5.0)));
}

TEST(PoiBook, AMalformedFileThrows) {
  PoiBook book;
  EXPECT_THROW(restore_lost_pois(nlohmann::json::parse(R"({"estimates": [{"robot": 2}]})"), book),
               nlohmann::json::exception);
  EXPECT_THROW(restore_lost_pois(nlohmann::json::parse(R"({"estimates": []})"), book),
               nlohmann::json::exception);
}

}  // namespace
}  // namespace tcf::mission
