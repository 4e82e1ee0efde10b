#pragma once
// PoiObserver (the thesis's uav_camera and target_localization nodes, Table 5.3): takes the
// UAV's camera frame of step k from r<i>/camera/image, detects and localises the tags in it
// with the perception library (PoiLocalizer, thesis 4.3), and publishes this robot's
// filtered estimate of every tag it saw on poi/estimates. The camera pose is the robot's
// own pose from the truth composed with its camera's extrinsics (eq. 4.37), with the seeded
// error of an onboard pose estimate (the scenario's sensing model, or the agent's flags).
// The detected corners are undistorted with the camera's calibration. Every raw
// detection of the frame goes out on poi/detections (before the estimates, and before the
// agent answers the step). A malformed frame (size, encoding, stamp) is rejected with a
// logged error.
#include <chrono>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/waitset.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/agent/observation.hpp"
#include "robot_agent/perception/poi_localizer.hpp"
#include "robot_agent/perception/pose_noise.hpp"

namespace tcf::agent {

class PoiObserver {
 public:
  /// `camera` is the robot type's camera; `pois` give the known marker sizes; the localiser
  /// is handed the camera pose with the error of `sensing.pose`, or of `pose_noise` when that
  /// is set (seeded `pose_noise_seed` + robot id).
  PoiObserver(const dds::Participant& participant, int robot_id, const CameraConfig& camera,
              const std::vector<Poi>& pois, const SensingModel& sensing,
              const perception::PoseNoise& pose_noise = {}, std::uint64_t pose_noise_seed = 13);

  /// Waits (at most `timeout`) for the frame of observation.step, processes it and publishes
  /// the estimates of the tags it saw. False when no valid frame came in time. `seen` gets
  /// the frame's raw estimates (for the agent's journal).
  bool process(const Observation& observation, std::chrono::duration<double> timeout,
               std::vector<perception::RawObservation>* seen);
  /// A journaled frame of `observation` replayed: the pose error is drawn as process() drew
  /// it, `seen` (what process() returned then) is kept and published again as process()
  /// did, so that this process's writers hold the whole history (the dead one's went with
  /// it); the coordinator takes a frame's detections once and the newest estimate revision.
  void replay(const Observation& observation, const std::vector<perception::RawObservation>& seen);

  long frames() const { return localizer_.frames(); }
  /// PoiEstimate samples written so far (each carries its number as `revision`).
  int revision() const { return revision_; }

 private:
  bool valid(const tcf_msg_CameraFrame& frame) const;
  /// The camera's body pose as the UAV believes it at `observation` (draws the pose error).
  perception::BodyPose believed_pose(const Observation& observation);
  /// The detections of a frame, then the estimates of its tags.
  void publish_frame(const std::vector<perception::RawObservation>& seen, long long step);
  void publish_detections(const std::vector<perception::RawObservation>& seen, long long step);
  void publish_estimates(const std::vector<int>& tag_ids, long long step);

  int robot_id_;
  CameraConfig camera_;
  perception::PoiLocalizer localizer_;
  perception::PoseErrorProcess pose_error_;
  Rng pose_rng_;
  dds::Topic<tcf_msg_CameraFrame> frame_topic_;
  dds::Reader<tcf_msg_CameraFrame> frame_reader_;
  dds::WaitSet waitset_;
  dds::Topic<tcf_msg_PoiEstimate> estimate_topic_;
  dds::Writer<tcf_msg_PoiEstimate> estimate_writer_;
  dds::Topic<tcf_msg_PoiDetections> detection_topic_;
  dds::Writer<tcf_msg_PoiDetections> detection_writer_;
  int revision_ = 0;
};

}  // namespace tcf::agent
