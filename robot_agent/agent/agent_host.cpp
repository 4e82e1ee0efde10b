#include "robot_agent/agent/agent_host.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <functional>
#include <thread>

#include "common/core/clock.hpp"
#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"
#include "common/dds/arrival_gate.hpp"
#include "common/dds/host_check.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"

namespace tcf::agent {
namespace {
int parse_id(std::string_view text, const std::string& flag, const std::string& whole) {
  int value = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < 0) {
    throw InputError(
        fmt::format("{}: '{}': '{}' is not a robot id (a whole number >= 0)", flag, whole, text));
  }
  return value;
}
}  // namespace

std::vector<int> parse_robot_ids(const std::string& text, const std::string& flag) {
  constexpr int kMaxIds = 100000;
  std::vector<int> ids;
  std::string_view rest(text);
  if (rest.empty()) throw InputError(flag + ": empty list of robot ids");
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    const std::size_t dash = item.find('-');
    const int first = parse_id(item.substr(0, dash), flag, text);
    const int last =
        dash == std::string_view::npos ? first : parse_id(item.substr(dash + 1), flag, text);
    if (last < first) {
      throw InputError(fmt::format("{}: '{}': range {} is empty", flag, text, item));
    }
    if (last - first >= kMaxIds || ids.size() + (last - first) >= kMaxIds) {
      throw InputError(fmt::format("{}: '{}': more than {} robots", flag, text, kMaxIds));
    }
    for (int id = first; id <= last; ++id) ids.push_back(id);
  }
  // Ascending without repeats is strictly increasing: no sorted copy needed.
  if (std::adjacent_find(ids.begin(), ids.end(), std::greater_equal<>()) != ids.end()) {
    throw InputError(fmt::format("{}: '{}': ids must ascend without repeats", flag, text));
  }
  return ids;
}

struct AgentHost::Batched {
  Batched(const dds::Participant& participant, int host_id)
      : host_id(host_id),
        hello_topic(participant, topics::kAgentHosts),
        hello_writer(participant, hello_topic, dds::qos::latched()),
        truth_topic(participant, topics::host_truth(host_id)),
        truth_reader(participant, truth_topic, dds::qos::lockstep()),
        command_topic(participant, topics::kHostCmdVel),
        command_writer(participant, command_topic, dds::qos::lockstep()) {}
  int host_id;
  dds::Topic<tcf_msg_AgentHostHello> hello_topic;
  dds::Writer<tcf_msg_AgentHostHello> hello_writer;
  dds::Topic<tcf_msg_HostTruth> truth_topic;
  dds::Reader<tcf_msg_HostTruth> truth_reader;
  dds::Topic<tcf_msg_HostCommands> command_topic;
  dds::Writer<tcf_msg_HostCommands> command_writer;
  std::vector<tcf_msg_VelocityCommand> commands;  // of one batch, reused
};

AgentHost::AgentHost(const dds::Participant& participant, const Scenario& scenario,
                     const std::vector<int>& robot_ids, const AgentConfig& config,
                     bool batch_lockstep, std::unique_ptr<AgentJournal> journal)
    : participant_(participant), robot_ids_(robot_ids), journal_(std::move(journal)) {
  // The batches pair entries with agents by ascending id (parse_robot_ids gives them so).
  if (std::adjacent_find(robot_ids.begin(), robot_ids.end(), std::greater_equal<>()) !=
      robot_ids.end()) {
    throw InputError("robot ids of an agent process must ascend without repeats");
  }
  // The host's endpoints first: discovery announces them before the agents' many, so the
  // sim tends to have the hello before the mission starts.
  if (batch_lockstep && robot_ids.size() > 1) {
    batched_ = std::make_unique<Batched>(participant, robot_ids.front());
  }
  agents_.reserve(robot_ids.size());
  for (const int id : robot_ids) {
    AgentConfig own = config;
    own.robot_id = id;
    agents_.push_back(std::make_unique<RobotAgent>(participant, scenario, own));
  }
  if (journal_) {
    for (const auto& agent : agents_) agent->set_journal(journal_.get());
  }
}

void AgentHost::replay_journal() {
  if (!journal_ || journal_->record_count() == 0) return;
  const auto start = std::chrono::steady_clock::now();
  // Frame by frame, each record to its robot's agent (the agents are independent: each
  // sees its own records in the order written, as if it replayed alone).
  journal_->replay([&](const JournalRecord& record) {
    const auto it = std::lower_bound(robot_ids_.begin(), robot_ids_.end(), record.robot_id);
    if (it == robot_ids_.end() || *it != record.robot_id) {  // the codec names only these
      throw InputError(fmt::format("{}: a record of robot {}, not one of this process",
                                   journal_->path(), record.robot_id));
    }
    agents_[static_cast<std::size_t>(it - robot_ids_.begin())]->replay(record);
  });
  for (const auto& agent : agents_) agent->finish_replay(!batched_);
  log::info("replayed {} journaled robot steps of {} robots from {} in {:.3f} s (read in {:.3f} s)",
            journal_->record_count(), agents_.size(), journal_->path(), seconds_since(start),
            journal_->read_s());
  journal_->forget_records();
}

void AgentHost::resend_batch() {
  long long step = -1;
  for (const auto& agent : agents_) step = std::max(step, agent->last_step());
  if (step < 0) return;
  // The agents that answered the last batch (one whose robot was lost before stopped earlier).
  Batched& b = *batched_;
  b.commands.clear();
  for (const auto& agent : agents_) {
    if (agent->last_step() == step) b.commands.push_back(agent->last_command());
  }
  tcf_msg_HostCommands answers{};
  answers.host_id = b.host_id;
  dds::borrow(answers.commands, b.commands);
  b.command_writer.write(answers);
}

AgentHost::~AgentHost() = default;

void AgentHost::answer_batches(std::vector<std::pair<std::size_t, AgentStatus>>* ended) {
  Batched& b = *batched_;
  b.truth_reader.take_each([&](const tcf_msg_HostTruth& msg) {
    if (auto reason = dds::check_host_truth(msg, b.host_id, robot_ids_)) {
      log::error("rejected {}: {}", b.truth_reader.topic_name(), *reason);
      return;
    }
    b.commands.clear();
    std::size_t i = 0;
    for (const tcf_msg_LocalTruth& truth : dds::view(msg.robots)) {
      i = dds::position_from(robot_ids_, i, truth.robot_id);
      if (i == robot_ids_.size()) break;  // cannot happen after the check
      if (!agents_[i]) continue;          // it ended already
      const AgentStatus status =
          agents_[i]->answer_batched(truth, b.truth_reader.topic_name(), &b.commands);
      if (status != AgentStatus::kRunning) ended->emplace_back(i, status);
    }
    if (b.commands.empty()) return;
    if (journal_) journal_->flush();  // journaled before the answers leave
    tcf_msg_HostCommands answers{};
    answers.host_id = b.host_id;
    dds::borrow(answers.commands, b.commands);
    b.command_writer.write(answers);
  });
}

void AgentHost::say_hello() {
  // Before the announces, so that the sim usually knows the host before step 0; whatever
  // steps it sends before, come on the robots' own topics, which the agents keep.
  std::vector<int32_t> ids(robot_ids_.begin(), robot_ids_.end());
  tcf_msg_AgentHostHello hello{};
  hello.host_id = batched_->host_id;
  dds::borrow(hello.robot_ids, ids);
  batched_->hello_writer.write(hello);
  // Announcing starts the mission: give the sim's reader a moment to match the hello first
  // (bounded: a sim started later still gets it, transient-local, from its next step).
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (batched_->hello_writer.matched_readers() == 0 &&
         std::chrono::steady_clock::now() < until && !dds::stop_requested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void AgentHost::log_journal_cost(std::chrono::steady_clock::time_point start,
                                 double start_cpu_s) const {
  if (!journal_) return;
  const AgentJournal::Cost& c = journal_->cost();
  const double wall_s = seconds_since(start);
  const double cpu_s = process_cpu_s() - start_cpu_s;
  const double n = std::max(1L, c.writes);
  log::info(
      "journal: {} writes, {} bytes, {:.1f} us each (encode {:.1f} us, write {:.1f} us, {:.1f} "
      "us CPU), {:.2f} % of the process's wall time, {:.2f} % of its CPU time",
      c.writes, journal_->size_bytes(), 1e6 * (c.encode_s + c.write_s) / n, 1e6 * c.encode_s / n,
      1e6 * c.write_s / n, 1e6 * c.write_cpu_s / n,
      wall_s > 0 ? 100.0 * (c.encode_s + c.write_s) / wall_s : 0.0,
      cpu_s > 0 ? 100.0 * (c.encode_s + c.write_cpu_s) / cpu_s : 0.0);
}

int AgentHost::run() {
  const auto start = std::chrono::steady_clock::now();
  const double start_cpu_s = process_cpu_s();
  // The process wakes once every agent's truth of a step has come, not once per robot
  // (ArrivalGate); the sweep below still polls each agent at least every second.
  dds::ArrivalGate truth_arrived(participant_);
  dds::WaitSet waitset(participant_);
  const int batch_index = static_cast<int>(agents_.size());  // arrival index of the batches
  replay_journal();
  if (batched_) {
    say_hello();
    resend_batch();
    // A batch is every robot's truth at once, as much as all their own readers' samples.
    truth_arrived.watch(batched_->truth_reader.get(), batch_index, agents_.size());
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    agents_[i]->announce();
    truth_arrived.watch(agents_[i]->truth_reader(), static_cast<int>(i));
  }
  waitset.attach(truth_arrived.condition());
  std::size_t active = agents_.size();
  int exit_code = 0;
  std::vector<int> arrived;
  std::vector<std::pair<std::size_t, AgentStatus>> ended;
  auto settle = [&](std::size_t i, AgentStatus status) {
    if (status == AgentStatus::kRunning) return;
    if (status == AgentStatus::kFailed) exit_code = 1;
    // It leaves the fleet now: its writers go, so the coordinator sees its liveliness end.
    truth_arrived.unwatch(agents_[i]->truth_reader());
    agents_[i].reset();
    --active;
  };
  auto poll = [&](std::size_t i) {
    if (agents_[i]) settle(i, agents_[i]->poll());
  };
  // Every agent is polled at least this often, for its idle timeout.
  constexpr std::chrono::duration<double> kSweep(1.0);
  auto next_sweep = std::chrono::steady_clock::now();
  while (active > 0) {
    if (dds::stop_requested()) {
      log::info("stopped by a signal");
      log_journal_cost(start, start_cpu_s);
      return 0;
    }
    if (batched_) {
      ended.clear();
      answer_batches(&ended);
      for (const auto& [i, status] : ended) settle(i, status);
    }
    if (std::chrono::steady_clock::now() >= next_sweep) {
      for (std::size_t i = 0; i < agents_.size(); ++i) poll(i);
      next_sweep = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(kSweep);
    } else {
      for (const int i : arrived) {
        if (i != batch_index) poll(static_cast<std::size_t>(i));
      }
    }
    if (active == 0) break;
    // Each agent polled has taken all its truth: every live one now waits for one more
    // (its own, or its entry of a batch).
    truth_arrived.arm(active);
    waitset.wait(kSweep);
    truth_arrived.drain(&arrived);
  }
  log_journal_cost(start, start_cpu_s);
  return exit_code;
}

}  // namespace tcf::agent
