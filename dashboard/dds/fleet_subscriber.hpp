#pragma once
// The dashboard's only DDS participant: readers (never writers) on every fleet topic of the
// topic table (common/dds/topic_names.hpp) with the writers' QoS presets, and one
// r<i>/task_sequence reader per robot id it learns of (announce, state, truth, scenario).
// Each received sample is converted (convert.hpp) and handed to a callback; with a raw sink
// each valid sample also goes there as CDR (cdr.hpp), stamped with the sim step it carries
// (every fleet type has one; announcements are step 0), else (a rejected request's reply)
// the newest step of a sample taken so far (in a mission the newest sim/truth step).
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/waitset.hpp"
#include "dashboard/dds/online_samples.hpp"
#include "dashboard/state/messages.hpp"

namespace tcf::dash {

class FleetSubscriber {
 public:
  using Sink = std::function<void(const Message&)>;
  /// (robot id, step, width, height, mono8 pixels row-major): the pixels stay in the received
  /// sample's serialised data, alive while someone holds the pointer (no copy of the frame).
  using CameraSink =
      std::function<void(int, long long, int, int, std::shared_ptr<const std::uint8_t>)>;
  /// (topic, IDL type name, CDR bytes, sim step, the message it converts to).
  using RawSink =
      std::function<void(const std::string&, const char*, std::string, long long, const Message&)>;

  explicit FleetSubscriber(const dds::DdsOptions& options);
  ~FleetSubscriber();

  /// Also reads r<id>/task_sequence (idempotent).
  void watch_robot(int robot_id);

  /// Waits up to `timeout` for data, then takes every available sample, oldest first per
  /// reader, and calls sink for each. Returns how many messages were delivered.
  int poll(std::chrono::duration<double> timeout, const Sink& sink);

  /// sim/truth writers matched (the sim is discovered: a recording then misses no step).
  int truth_writers() const;
  /// Whether the writers of `agents` agent processes (fleet/state, mission/task_status) and
  /// the coordinator's (mission/status) are matched and `robots` robots' announcements have
  /// been taken: a recording that starts the mission only then loses none of their first
  /// samples (launch.sh's start gate). Matching alone is not enough for the latched
  /// announcements: their historical samples come after the match, and on a loaded machine
  /// once came more than the recorder's 200 steps later (filed with a later step).
  bool fleet_matched(int agents, int robots) const;

  /// Also hands every valid sample over as CDR (recordings).
  void set_raw_sink(RawSink raw) { raw_ = std::move(raw); }
  /// Also reads r<id>/camera/preview (the sim's half-size frames, written only while a
  /// reader is matched; the full r<id>/camera/image goes to the agent alone) of every robot
  /// watched from now on (call before watch_robot) and hands each mono8 frame over.
  void set_camera_sink(CameraSink camera) { camera_ = std::move(camera); }

 private:
  /// Takes every frame of a camera reader as serialised CDR and hands the valid ones over.
  void take_frames(const dds::Reader<tcf_msg_CameraFrame>& reader);
  /// Converts the sample, hands it to the raw sink, returns the message.
  template <class T>
  Message to_raw(const std::string& topic, const T& sample, long long step);

  template <class T>
  struct Stream {
    Stream(const dds::Participant& p, const std::string& name, const dds::Qos& qos)
        : topic(p, name), reader(p, topic, qos) {}
    dds::Topic<T> topic;
    dds::Reader<T> reader;
  };

  dds::Participant participant_;
  dds::WaitSet waitset_;
  Stream<tcf_msg_RobotAnnounce> announce_;
  Stream<tcf_msg_RobotState> state_;
  Stream<tcf_msg_RobotPath> path_;
  Stream<tcf_msg_TaskStatus> task_status_;
  Stream<tcf_msg_MissionStatus> mission_status_;
  Stream<tcf_msg_TruthSnapshot> truth_;
  Stream<tcf_msg_PoiEstimate> poi_;
  Stream<ReplanSample> replan_;
  Stream<RequestReplySample> reply_;
  std::map<int, std::unique_ptr<Stream<tcf_msg_TaskSequence>>> sequences_;
  RawSink raw_;
  CameraSink camera_;
  std::map<int, std::unique_ptr<Stream<tcf_msg_CameraFrame>>> cameras_;
  std::set<int> announced_;    // robots whose announcement was taken
  long long newest_step_ = 0;  // newest step of a sample taken (truth's, in a mission)
};

}  // namespace tcf::dash
