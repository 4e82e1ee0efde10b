#include "sim/sim_checkpoint.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "common/core/error.hpp"

namespace tcf::sim {
namespace {
constexpr std::uint32_t kVersion = 1;

void put_state(ByteWriter& out, const LockstepState& s) {
  out.put_vector(s.reports);
  out.put_vector(s.done);
  out.put_vector(s.failed);
  out.put_vector(s.newly_done);
  out.put_vector(s.newly_failed);
  out.put(s.plan_id);
  out.put(s.replan_due);
  out.put(s.hold_requested);
  out.put(s.last_hold_request);
  out.put(s.last_hold_step);
  out.put_vector(s.revisions_at_hold);
  out.put(s.holds);
  out.put_vector(s.added_task_ids);
  out.put_vector(s.host_ids);
  out.put(s.finished);
  out.put_string(s.end_reason);
}

LockstepState get_state(ByteReader& in) {
  LockstepState s;
  s.reports = in.get_vector<RobotReport>();
  s.done = in.get_vector<int>();
  s.failed = in.get_vector<int>();
  s.newly_done = in.get_vector<int>();
  s.newly_failed = in.get_vector<int>();
  s.plan_id = in.get<int>();
  s.replan_due = in.get<bool>();
  s.hold_requested = in.get<bool>();
  s.last_hold_request = in.get<long>();
  s.last_hold_step = in.get<long long>();
  s.revisions_at_hold = in.get_vector<int>();
  s.holds = in.get<int>();
  s.added_task_ids = in.get_vector<int>();
  s.host_ids = in.get_vector<int>();
  s.finished = in.get<bool>();
  s.end_reason = in.get_string();
  return s;
}
}  // namespace

SimCheckpoint::SimCheckpoint(const std::filesystem::path& out_dir)
    : base_(out_dir / "sim_checkpoint"), file_(base_), camera_file_(out_dir / "sim_cameras") {}

void SimCheckpoint::save(const World& world, const LockstepState& state, CameraPublisher* cameras,
                         TrajectoryLog& log) {
  log.flush();  // the bytes the checkpoint counts are the kernel's before it names them
  if (cameras != nullptr && cameras->changed()) {
    camera_buffer_.clear();
    cameras->save(camera_buffer_);
    camera_file_.save(camera_buffer_.bytes());
  }
  buffer_.clear();
  buffer_.put(kVersion);
  buffer_.put(world.dt_s());
  buffer_.put(cameras != nullptr);
  buffer_.put(log.bytes());
  world.save(buffer_);
  put_state(buffer_, state);
  buffer_.put(camera_file_.sequence());
  file_.save(buffer_.bytes());
}

std::optional<SimCheckpoint::Loaded> SimCheckpoint::load(World& world, CameraPublisher* cameras) {
  const std::optional<std::string> payload = file_.load();
  const std::string name = base_.string() + ".{0,1}";
  if (!payload && !file_.empty()) {
    // A kill cuts at most one slot short: both broken is another program's doing.
    throw InputError(name + ": neither slot holds a complete checkpoint (another version's?)");
  }
  if (!payload) return std::nullopt;
  try {
    ByteReader in(*payload);
    if (in.get<std::uint32_t>() != kVersion) throw std::runtime_error("another version");
    if (in.get<double>() != world.dt_s()) throw std::runtime_error("another --dt");
    if (in.get<bool>() != (cameras != nullptr)) {
      throw std::runtime_error("cameras on in one run and off in the other (--camera)");
    }
    Loaded loaded;
    loaded.trajectory_bytes = in.get<std::uint64_t>();
    world.restore(in);
    loaded.state = get_state(in);
    if (loaded.state.reports.size() != world.bodies().size() ||
        loaded.state.revisions_at_hold.size() != world.bodies().size()) {
      throw std::runtime_error("another number of robots than the scenario's");
    }
    const auto camera_sequence = in.get<std::uint64_t>();
    if (!in.at_end()) throw std::runtime_error("bytes after the end");
    if (cameras != nullptr) {
      const std::optional<std::string> noise = camera_file_.load(camera_sequence);
      if (!noise) throw std::runtime_error("no camera state of its sequence number in sim_cameras");
      ByteReader camera_in(*noise);
      cameras->restore(camera_in);
    }
    return loaded;
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: the checkpoint does not fit this run: {}", name, e.what()));
  }
}

}  // namespace tcf::sim
