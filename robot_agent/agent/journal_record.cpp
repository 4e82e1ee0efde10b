#include "robot_agent/agent/journal_record.hpp"

#include <fmt/format.h>

#include <cstring>
#include <stdexcept>

namespace tcf::agent {
namespace {
// Bounds of what a record may hold, so that a corrupt count fails instead of allocating.
constexpr std::uint64_t kMaxItems = 1u << 20;

void put_vec3(ByteWriter& out, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) out.put(v[k]);
}
Eigen::Vector3d get_vec3(ByteReader& in) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = in.get<double>();
  return v;
}
void put_optional(ByteWriter& out, const std::optional<double>& value) {
  out.put<std::uint8_t>(value ? 1 : 0);
  if (value) out.put(*value);
}
bool get_bool(ByteReader& in, const char* what) {
  const auto b = in.get<std::uint8_t>();
  if (b > 1) throw std::runtime_error(fmt::format("{}: {} is not a flag", what, b));
  return b == 1;
}
std::optional<double> get_optional(ByteReader& in) {
  if (!get_bool(in, "optional value")) return std::nullopt;
  return in.get<double>();
}
std::uint64_t get_count(ByteReader& in, const char* what) {
  const auto n = in.get<std::uint64_t>();
  if (n > kMaxItems) throw std::runtime_error(fmt::format("{}: count {} too large", what, n));
  return n;
}
template <typename Ints>
void put_ints(ByteWriter& out, const Ints& values) {
  out.put<std::uint64_t>(values.size());
  for (const int v : values) out.put<std::int32_t>(v);
}
std::vector<int> get_ints(ByteReader& in, const char* what) {
  std::vector<int> values(get_count(in, what));
  for (int& v : values) v = in.get<std::int32_t>();
  return values;
}

void put_task(ByteWriter& out, const Task& task) {
  out.put<std::int32_t>(task.id);
  out.put<std::int32_t>(static_cast<int>(task.type));
  put_vec3(out, task.location);
  out.put(task.cost);
  put_ints(out, task.prerequisites);
  const TaskGeometry& g = task.geometry;
  put_optional(out, g.height_m);
  put_optional(out, g.width_m);
  put_optional(out, g.side_m);
  put_optional(out, g.heading_rad);
  put_optional(out, g.swath_m);
  put_ints(out, task.only_robots);
}
Task get_task(ByteReader& in) {
  Task task;
  task.id = in.get<std::int32_t>();
  const int type = in.get<std::int32_t>();
  if (type < 0 || type >= kTaskTypeCount) {
    throw std::runtime_error(fmt::format("task {}: type {} unknown", task.id, type));
  }
  task.type = static_cast<TaskType>(type);
  task.location = get_vec3(in);
  task.cost = in.get<double>();
  task.prerequisites = get_ints(in, "prerequisites");
  TaskGeometry& g = task.geometry;
  g.height_m = get_optional(in);
  g.width_m = get_optional(in);
  g.side_m = get_optional(in);
  g.heading_rad = get_optional(in);
  g.swath_m = get_optional(in);
  task.only_robots = get_ints(in, "only_robots");
  return task;
}

}  // namespace

void put_sequence(ByteWriter& out, const TaskSequence& s) {
  out.put<std::int32_t>(s.plan_id);
  out.put(s.planned_usage_m);
  out.put<std::uint8_t>(s.return_to_start ? 1 : 0);
  out.put<std::uint64_t>(s.tasks.size());
  for (const Task& task : s.tasks) put_task(out, task);
  put_ints(out, s.wait_before_travel);
}
TaskSequence get_sequence(ByteReader& in) {
  TaskSequence s;
  s.plan_id = in.get<std::int32_t>();
  s.planned_usage_m = in.get<double>();
  s.return_to_start = get_bool(in, "return_to_start");
  s.tasks.resize(get_count(in, "tasks"));
  for (Task& task : s.tasks) task = get_task(in);
  for (const int id : get_ints(in, "wait_before_travel")) {
    // Written from a set: ascending, no repeats.
    if (!s.wait_before_travel.empty() && id <= *s.wait_before_travel.rbegin()) {
      throw std::runtime_error(fmt::format("wait_before_travel: {} out of order", id));
    }
    s.wait_before_travel.insert(id);
  }
  return s;
}

void put_seen(ByteWriter& out, const perception::RawObservation& o) {
  out.put<std::int32_t>(o.tag_id);
  put_vec3(out, o.position_m);
  put_vec3(out, o.camera_m);
  out.put(o.range_m);
  out.put<std::int64_t>(o.step);
  out.put<std::int32_t>(o.robot_id);
}
perception::RawObservation get_seen(ByteReader& in) {
  perception::RawObservation o;
  o.tag_id = in.get<std::int32_t>();
  o.position_m = get_vec3(in);
  o.camera_m = get_vec3(in);
  o.range_m = in.get<double>();
  o.step = static_cast<long>(in.get<std::int64_t>());
  o.robot_id = in.get<std::int32_t>();
  return o;
}

std::uint32_t NeighbourTable::add(const Neighbour& n) {
  const bool direct = n.id >= 0 && n.id < kDirectIds;
  if (direct && static_cast<std::size_t>(n.id) >= place_of_.size()) {
    place_of_.resize(static_cast<std::size_t>(n.id) + 1, 0);
  }
  std::uint32_t* first = direct ? &place_of_[static_cast<std::size_t>(n.id)] : nullptr;
  if (first && *first > 0 && same_bits(entries_[*first - 1], n)) return *first - 1;
  if (!first || *first > 0) {  // another entry of this id, or an id beyond the direct ones
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      if (same_bits(entries_[i], n)) return static_cast<std::uint32_t>(i);
    }
  }
  const auto place = static_cast<std::uint32_t>(entries_.size());
  entries_.push_back(n);
  if (first && *first == 0) *first = place + 1;
  return place;
}

void NeighbourTable::clear() {
  for (const Neighbour& n : entries_) {
    if (n.id >= 0 && n.id < kDirectIds) place_of_[static_cast<std::size_t>(n.id)] = 0;
  }
  entries_.clear();
}

}  // namespace tcf::agent
