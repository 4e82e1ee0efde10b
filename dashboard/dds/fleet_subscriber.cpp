#include "dashboard/dds/fleet_subscriber.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sample_check.hpp"
#include "common/dds/topic_names.hpp"
#include "dashboard/dds/camera_cdr.hpp"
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
/// Camera frames per UAV between two polls: the writer keeps one, but a frame the
/// recorder does not take before the next one arrives must not be overwritten (the same
/// frames in every run), also when the encoder holds the poll up for a moment and between
/// two polls (50 ms apart at most: main.cpp). A preview is 77 KB.
constexpr int kCameraHistory = 32;
/// Latched topics keep one sample per key for a late joiner, but a recording must not lose
/// the updates of one key between two polls (a task's travelling, active, done within a few
/// steps at thousands of steps per second): identical missions give identical files.
constexpr int kLatchedHistory = 64;
// The statuses writers keep per task, not lost before this reader takes them (qos.hpp).
static_assert(kLatchedHistory <= dds::qos::kTaskStatusHistoryDepth);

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
Message FleetSubscriber::to_raw(const std::string& topic, const T& sample, long long step) {
  Message message = from_dds(sample);
  if (step >= 0) newest_step_ = std::max(newest_step_, step);
  if (raw_) raw_(topic, type_name<T>(), to_cdr(sample), step >= 0 ? step : newest_step_, message);
  return message;
}

FleetSubscriber::FleetSubscriber(const dds::DdsOptions& options)
    : participant_(options, "dashboard"),
      waitset_(participant_),
      announce_(participant_, topics::kAnnounce,
                with_history(dds::qos::latched(), kLatchedHistory)),
      state_(participant_, topics::kState, with_history(dds::qos::state(), kStateHistory)),
      path_(participant_, topics::kPath, with_history(dds::qos::latched(), kLatchedHistory)),
      task_status_(participant_, topics::kTaskStatus,
                   with_history(dds::qos::latched(), kLatchedHistory)),
      mission_status_(participant_, topics::kMissionStatus,
                      with_history(dds::qos::latched(), kLatchedHistory)),
      truth_(participant_, topics::kTruth, with_history(dds::qos::lockstep(), kTruthHistory)),
      poi_(participant_, topics::kPoiEstimates, with_history(dds::qos::latched(), kLatchedHistory)),
      replan_(participant_, topics::kReplan, with_history(dds::qos::latched(), kLatchedHistory)),
      reply_(participant_, topics::kTaskRequestReply,
             with_history(dds::qos::latched(), kLatchedHistory)) {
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

namespace {
int matched_writers(dds_entity_t reader) {
  dds_subscription_matched_status_t status{};
  if (dds_get_subscription_matched_status(reader, &status) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(status.current_count);
}
}  // namespace

bool FleetSubscriber::fleet_matched(int agents, int robots) const {
  // The coordinator writes task statuses too (cancels): agents + 1 writers.
  return static_cast<int>(announced_.size()) >= robots &&
         matched_writers(state_.reader.get()) >= agents &&
         matched_writers(task_status_.reader.get()) >= agents + 1 &&
         matched_writers(mission_status_.reader.get()) >= 1;
}

void FleetSubscriber::watch_robot(int robot_id) {
  if (sequences_.count(robot_id) != 0) return;
  auto stream = std::make_unique<Stream<tcf_msg_TaskSequence>>(
      participant_, topics::task_sequence(robot_id),
      with_history(dds::qos::latched(), kLatchedHistory));
  waitset_.attach(stream->reader.data_available());
  sequences_[robot_id] = std::move(stream);
  if (camera_) {
    auto camera = std::make_unique<Stream<tcf_msg_CameraFrame>>(
        participant_, topics::camera_preview(robot_id),
        with_history(dds::qos::lockstep(), kCameraHistory));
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
    const Message message = to_raw(topics::kAnnounce, m, 0);  // before the first step
    watch_robot(m.robot_id);
    announced_.insert(m.robot_id);
    deliver(message);
  });
  mission_status_.reader.take_each([&](const tcf_msg_MissionStatus& m) {
    if (!valid(m, topics::kMissionStatus)) return;
    deliver(to_raw(topics::kMissionStatus, m, m.step));
  });
  for (auto& [id, stream] : sequences_) {
    stream->reader.take_each([&](const tcf_msg_TaskSequence& m) {
      if (!valid(m, stream->reader.topic_name())) return;
      deliver(to_raw(stream->reader.topic_name(), m, m.step));
    });
  }
  truth_.reader.take_each([&](const tcf_msg_TruthSnapshot& m) {
    if (!valid(m, topics::kTruth)) return;
    const Message message = to_raw(topics::kTruth, m, m.step);
    for (const RobotTruthMsg& r : std::get<TruthMsg>(message).robots) watch_robot(r.robot_id);
    deliver(message);
  });
  state_.reader.take_each([&](const tcf_msg_RobotState& m) {
    if (!valid(m, topics::kState)) return;
    const Message message = to_raw(topics::kState, m, m.step);
    watch_robot(m.robot_id);
    deliver(message);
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
    deliver(to_raw(topics::kReplan, m, m.step));
  });
  reply_.reader.take_each([&](const RequestReplySample& m) {
    if (!valid(m, topics::kTaskRequestReply)) return;
    deliver(to_raw(topics::kTaskRequestReply, m, m.step));
  });
  task_status_.reader.take_each([&](const tcf_msg_TaskStatus& m) {
    if (!valid(m, topics::kTaskStatus)) return;
    deliver(to_raw(topics::kTaskStatus, m, m.step));
  });
  poi_.reader.take_each([&](const tcf_msg_PoiEstimate& m) {
    if (!valid(m, topics::kPoiEstimates)) return;
    deliver(to_raw(topics::kPoiEstimates, m, m.step));
  });
  for (auto& [id, stream] : cameras_) take_frames(stream->reader);
  return delivered;
}

void FleetSubscriber::take_frames(const dds::Reader<tcf_msg_CameraFrame>& reader) {
  constexpr std::uint32_t kBatch = 8;
  for (;;) {
    std::array<ddsi_serdata*, kBatch> data{};
    std::array<dds_sample_info_t, kBatch> infos{};
    const dds_return_t n = dds_takecdr(reader.get(), data.data(), kBatch, infos.data(), 0);
    if (n < 0) {
      log::error("dashboard: dds_takecdr {}: {}", reader.topic_name(), dds_strretcode(n));
      return;
    }
    // Each serdata is ours to release (also if a sink throws); a frame's pixels keep their
    // own reference.
    std::array<std::shared_ptr<ddsi_serdata>, kBatch> held_all;
    for (dds_return_t i = 0; i < n; ++i) {
      held_all[i].reset(data[i], [](ddsi_serdata* d) { ddsi_serdata_unref(d); });
    }
    for (dds_return_t i = 0; i < n; ++i) {
      const std::shared_ptr<ddsi_serdata>& held = held_all[i];
      if (!infos[i].valid_data) continue;
      const std::uint32_t size = ddsi_serdata_size(held.get());
      ddsrt_iovec_t ref{};
      ddsi_serdata* mapped = ddsi_serdata_to_ser_ref(held.get(), 0, size, &ref);
      const std::shared_ptr<const void> bytes(
          ref.iov_base, [mapped, ref](const void*) { ddsi_serdata_to_ser_unref(mapped, &ref); });
      const std::string_view cdr(static_cast<const char*>(ref.iov_base), ref.iov_len);
      auto frame = camera_frame_in_place(cdr, bytes);
      if (!frame) frame = camera_frame_decoded(cdr);
      if (!frame || !is_mono8_frame(*frame)) {
        log::error("dashboard rejected {}: not a mono8 frame", reader.topic_name());
        continue;
      }
      camera_(frame->robot_id, frame->step, frame->width, frame->height, std::move(frame->pixels));
    }
    if (n < static_cast<dds_return_t>(kBatch)) return;
  }
}

}  // namespace tcf::dash
