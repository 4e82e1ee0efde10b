#include "dashboard/dds/fleet_subscriber.hpp"

#include <algorithm>
#include <string_view>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sample_check.hpp"
#include "common/dds/topic_names.hpp"
#include "dashboard/dds/cdr.hpp"
#include "dashboard/dds/convert.hpp"

namespace tcf::dash {
namespace {

/// A preset with a deeper reader history: the sim can run thousands of steps a second, and
/// the dashboard wants every snapshot it can get for the trails (history depth is not part
/// of QoS matching, so the writer's preset still matches).
dds::Qos with_history(dds::Qos qos, int depth) {
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

constexpr int kTruthHistory = 4096;  ///< snapshots buffered between two polls
constexpr int kStateHistory = 256;   ///< robot states per robot between two polls

/// False (with one logged line) when `m` is malformed: the sample is then dropped, so that
/// no NaN, unknown enum value or negative robot id reaches the views or a topic name.
template <class T>
bool valid(const T& m, std::string_view topic) {
  const auto reason = dds::check_sample(m);
  if (reason) log::error("dashboard rejected {}: {}", topic, *reason);
  return !reason;
}

}  // namespace

template <class T>
void FleetSubscriber::to_raw(const std::string& topic, const T& sample, long long step) {
  if (raw_) raw_(topic, type_name<T>(), to_cdr(sample), step >= 0 ? step : truth_step_);
}

FleetSubscriber::FleetSubscriber(const dds::DdsOptions& options)
    : participant_(options, "dashboard"),
      waitset_(participant_),
      announce_(participant_, topics::kAnnounce, dds::qos::latched()),
      state_(participant_, topics::kState, with_history(dds::qos::state(), kStateHistory)),
      path_(participant_, topics::kPath, dds::qos::latched()),
      task_status_(participant_, topics::kTaskStatus, dds::qos::latched()),
      mission_status_(participant_, topics::kMissionStatus, dds::qos::latched()),
      truth_(participant_, topics::kTruth, with_history(dds::qos::lockstep(), kTruthHistory)),
      poi_(participant_, topics::kPoiEstimates, dds::qos::latched()),
      replan_(participant_, topics::kReplan, dds::qos::latched()),
      reply_(participant_, topics::kTaskRequestReply, dds::qos::latched()) {
  waitset_.attach(announce_.reader.data_available());
  waitset_.attach(state_.reader.data_available());
  waitset_.attach(path_.reader.data_available());
  waitset_.attach(task_status_.reader.data_available());
  waitset_.attach(mission_status_.reader.data_available());
  waitset_.attach(truth_.reader.data_available());
  waitset_.attach(poi_.reader.data_available());
  waitset_.attach(replan_.reader.data_available());
  waitset_.attach(reply_.reader.data_available());
}

FleetSubscriber::~FleetSubscriber() = default;

int FleetSubscriber::truth_writers() const {
  dds_subscription_matched_status_t status{};
  if (dds_get_subscription_matched_status(truth_.reader.get(), &status) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(status.current_count);
}

void FleetSubscriber::watch_robot(int robot_id) {
  if (sequences_.count(robot_id) != 0) return;
  auto stream = std::make_unique<Stream<tcf_msg_TaskSequence>>(
      participant_, topics::task_sequence(robot_id), dds::qos::latched());
  waitset_.attach(stream->reader.data_available());
  sequences_[robot_id] = std::move(stream);
  if (camera_) {
    auto camera = std::make_unique<Stream<tcf_msg_CameraFrame>>(
        participant_, topics::camera_image(robot_id), dds::qos::lockstep());
    waitset_.attach(camera->reader.data_available());
    cameras_[robot_id] = std::move(camera);
  }
}

int FleetSubscriber::poll(std::chrono::duration<double> timeout, const Sink& sink) {
  waitset_.wait(timeout);
  int delivered = 0;
  auto deliver = [&](const Message& m) {
    ++delivered;
    sink(m);
  };
  // Announcements first: they name the robots whose sequences to read.
  announce_.reader.take_each([&](const tcf_msg_RobotAnnounce& m) {
    if (!valid(m, topics::kAnnounce)) return;
    to_raw(topics::kAnnounce, m, -1);
    watch_robot(m.robot_id);
    deliver(from_dds(m));
  });
  mission_status_.reader.take_each([&](const tcf_msg_MissionStatus& m) {
    if (!valid(m, topics::kMissionStatus)) return;
    to_raw(topics::kMissionStatus, m, -1);
    deliver(from_dds(m));
  });
  for (auto& [id, stream] : sequences_) {
    stream->reader.take_each([&](const tcf_msg_TaskSequence& m) {
      if (!valid(m, stream->reader.topic_name())) return;
      to_raw(stream->reader.topic_name(), m, -1);
      deliver(from_dds(m));
    });
  }
  truth_.reader.take_each([&](const tcf_msg_TruthSnapshot& m) {
    if (!valid(m, topics::kTruth)) return;
    truth_step_ = std::max(truth_step_, static_cast<long long>(m.step));
    to_raw(topics::kTruth, m, m.step);
    TruthMsg truth = from_dds(m);
    for (const RobotTruthMsg& r : truth.robots) watch_robot(r.robot_id);
    deliver(truth);
  });
  state_.reader.take_each([&](const tcf_msg_RobotState& m) {
    if (!valid(m, topics::kState)) return;
    to_raw(topics::kState, m, m.step);
    watch_robot(m.robot_id);
    deliver(from_dds(m));
  });
  path_.reader.take_each([&](const tcf_msg_RobotPath& m) {
    if (!valid(m, topics::kPath)) return;
    to_raw(topics::kPath, m, m.step);
    watch_robot(m.robot_id);
    deliver(from_dds(m));
  });
  // Re-plans after the sequences they explain, before the statuses (a cancelled state
  // then finds its re-plan).
  replan_.reader.take_each([&](const ReplanSample& m) {
    if (!valid(m, topics::kReplan)) return;
    to_raw(topics::kReplan, m, m.step);
    deliver(from_dds(m));
  });
  reply_.reader.take_each([&](const RequestReplySample& m) {
    if (!valid(m, topics::kTaskRequestReply)) return;
    to_raw(topics::kTaskRequestReply, m, m.step);
    deliver(from_dds(m));
  });
  task_status_.reader.take_each([&](const tcf_msg_TaskStatus& m) {
    if (!valid(m, topics::kTaskStatus)) return;
    to_raw(topics::kTaskStatus, m, -1);  // re-sent on re-plans: its steps are old
    deliver(from_dds(m));
  });
  poi_.reader.take_each([&](const tcf_msg_PoiEstimate& m) {
    if (!valid(m, topics::kPoiEstimates)) return;
    to_raw(topics::kPoiEstimates, m, m.step);
    deliver(from_dds(m));
  });
  for (auto& [id, stream] : cameras_) {
    stream->reader.take_each([&](const tcf_msg_CameraFrame& f) {
      const bool mono8 = f.encoding != nullptr && std::string_view(f.encoding) == "mono8";
      if (!mono8 || f.width <= 0 || f.height <= 0 ||
          f.pixels._length != static_cast<std::uint32_t>(f.width) * f.height) {
        log::error("dashboard rejected {}: not a mono8 frame", stream->reader.topic_name());
        return;
      }
      camera_(f.robot_id, f.step, f.width, f.height, f.pixels._buffer);
    });
  }
  return delivered;
}

}  // namespace tcf::dash
