#include "robot_agent/agent/poi_observer.hpp"

#include <algorithm>
#include <cmath>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic_names.hpp"
#include "common/perception/camera_model.hpp"
#include "common/perception/poi_messages.hpp"
#include "robot_agent/agent/frame_check.hpp"

namespace tcf::agent {
namespace {
perception::PoiLocalizerParams localizer_params(const std::vector<Poi>& pois,
                                                const SensingModel& sensing) {
  perception::PoiLocalizerParams params;
  params.undistort = sensing.undistort;
  // The apriltag library's advice for noisy images: segmentation on a slightly blurred copy
  // (without it the sensor noise makes many small components and doubles the time).
  if (sensing.image_noise_gray > 0.0) params.detector.quad_sigma = 0.8;
  for (const Poi& poi : pois) params.tag_sizes_m.emplace(poi.tag_id, poi.size_m);
  return params;
}

}  // namespace

PoiObserver::PoiObserver(const dds::Participant& participant, int robot_id,
                         const CameraConfig& camera, const std::vector<Poi>& pois,
                         const SensingModel& sensing, const perception::PoseNoise& pose_noise,
                         std::uint64_t pose_noise_seed)
    : robot_id_(robot_id),
      camera_(camera),
      localizer_(camera, localizer_params(pois, sensing)),
      pose_error_(perception::pose_error_model(pose_noise, sensing.pose)),
      pose_rng_(pose_noise_seed + static_cast<std::uint64_t>(robot_id)),
      frame_topic_(participant, topics::camera_image(robot_id)),
      frame_reader_(participant, frame_topic_, dds::qos::lockstep()),
      waitset_(participant),
      estimate_topic_(participant, topics::kPoiEstimates),
      // Every revision kept for a reader that matches late (a recording), not the newest only.
      estimate_writer_(participant, estimate_topic_, dds::qos::latched_keep_all()),
      detection_topic_(participant, topics::kPoiDetections),
      // Every frame also for a coordinator restarted mid-mission (its report lists them).
      detection_writer_(participant, detection_topic_, dds::qos::latched_history()) {
  waitset_.attach(frame_reader_.data_available());
}

bool PoiObserver::valid(const tcf_msg_CameraFrame& frame) const {
  if (auto reason = check_camera_frame(frame, {robot_id_, camera_.width_px, camera_.height_px})) {
    log::error("rejected {} step {}: {}", frame_topic_.name(), frame.step, *reason);
    return false;
  }
  return true;
}

perception::BodyPose PoiObserver::believed_pose(const Observation& observation) {
  perception::BodyPose body;
  body.position_m = observation.self.position_m;
  body.yaw_rad = observation.self.yaw_rad;
  return pose_error_.believed(body, observation.time_s, pose_rng_);  // the pose it believes
}

void PoiObserver::replay(const Observation& observation,
                         const std::vector<perception::RawObservation>& seen) {
  believed_pose(observation);  // the same draws from the pose-error generator
  localizer_.add_frame(seen);
  publish_frame(seen, observation.step);
}

void PoiObserver::publish_frame(const std::vector<perception::RawObservation>& seen,
                                long long step) {
  publish_detections(seen, step);
  std::vector<int> tags;
  for (const auto& o : seen) tags.push_back(o.tag_id);
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  publish_estimates(tags, step);
}

bool PoiObserver::process(const Observation& observation, std::chrono::duration<double> timeout,
                          std::vector<perception::RawObservation>* seen_out) {
  seen_out->clear();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool processed = false;
    frame_reader_.take_each([&](const tcf_msg_CameraFrame& frame) {
      if (processed || frame.step != observation.step || !valid(frame)) return;
      // The lent pixels, viewed as an 8-bit image without a copy.
      const cv::Mat gray(frame.height, frame.width, CV_8UC1,
                         const_cast<std::uint8_t*>(frame.pixels._buffer));
      const perception::BodyPose body = believed_pose(observation);
      const std::vector<perception::RawObservation> seen = localizer_.process(
          gray, perception::camera_pose_in_world(body, camera_), observation.step, robot_id_);
      *seen_out = seen;
      publish_frame(seen, observation.step);
      processed = true;
    });
    if (processed) return true;
    if (dds::stop_requested()) return false;  // the waitset no longer waits: do not spin
    if (std::chrono::steady_clock::now() >= deadline) {
      log::error("no camera frame for step {} within {} s", observation.step, timeout.count());
      return false;
    }
    waitset_.wait(deadline - std::chrono::steady_clock::now());
  }
}

void PoiObserver::publish_detections(const std::vector<perception::RawObservation>& seen,
                                     long long step) {
  if (seen.empty()) return;
  std::vector<tcf_msg_PoiDetection> detections;
  detections.reserve(seen.size());
  for (const perception::RawObservation& o : seen) {
    detections.push_back(perception::to_message(o));
  }
  tcf_msg_PoiDetections msg{};
  msg.robot_id = robot_id_;
  msg.step = step;
  dds::borrow(msg.detections, detections);
  detection_writer_.write(msg);
}

void PoiObserver::publish_estimates(const std::vector<int>& tag_ids, long long step) {
  if (tag_ids.empty()) return;
  for (const perception::PoiEstimate& e : localizer_.estimates(tag_ids)) {
    estimate_writer_.write(perception::to_message(e, robot_id_, step, ++revision_));
  }
}

}  // namespace tcf::agent
