#include "tests/integration/harness.hpp"

#include <fmt/format.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/record/mcap_reader.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf::test {

std::string source_dir() { return TCF_SOURCE_DIR; }
std::string bin_dir() { return TCF_TEST_BIN_DIR; }

std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(TCF_TEST_OUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string dds_env() {
  return "CYCLONEDDS_URI=file://" + source_dir() + "/configs/dds/loopback.xml";
}

std::string scenario_path(const std::string& name) {
  return source_dir() + "/configs/scenarios/" + name + ".yaml";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

int run_launcher(const std::string& scenario, const std::string& out_dir, int domain,
                 const std::vector<std::string>& extra, double timeout_s) {
  std::vector<std::string> argv = {"/bin/bash",
                                   source_dir() + "/scripts/launch.sh",
                                   scenario,
                                   "--out",
                                   out_dir,
                                   "--domain",
                                   std::to_string(domain),
                                   "--bin",
                                   bin_dir(),
                                   "--timeout",
                                   std::to_string(static_cast<int>(timeout_s))};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ProcessGroup group;
  const pid_t launcher = group.start(argv, out_dir + ".launch.log", {dds_env()});
  const std::optional<int> code =
      group.wait(launcher, std::chrono::duration<double>(timeout_s + 20));
  // Whatever happened, every process the launcher started is killed by pid.
  std::ifstream pids(out_dir + "/pids");
  std::string label;
  pid_t pid = 0;
  while (pids >> label >> pid) group.adopt(pid);
  group.kill_all();
  return code ? *code : -1;
}

std::vector<std::string> launcher_argv(const std::string& scenario, const std::string& out,
                                       int domain, const std::vector<std::string>& extra,
                                       int timeout_s) {
  std::vector<std::string> argv = {"/bin/bash",
                                   source_dir() + "/scripts/launch.sh",
                                   scenario_path(scenario),
                                   "--out",
                                   out,
                                   "--domain",
                                   std::to_string(domain),
                                   "--bin",
                                   bin_dir(),
                                   "--timeout",
                                   std::to_string(timeout_s)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::map<std::string, pid_t> read_pids(const std::string& out) {
  std::map<std::string, pid_t> pids;
  std::ifstream in(out + "/pids");
  std::string label;
  pid_t pid = 0;
  while (in >> label >> pid) pids[label] = pid;
  return pids;
}

std::map<std::string, long long> mcap_topic_counts(const std::string& path) {
  const record::McapReader reader(path);
  std::map<std::string, long long> counts;
  reader.for_each_message([&](const record::McapMessage& m) { ++counts[m.channel->topic]; });
  return counts;
}

long long count_lines(const std::string& path) {
  std::ifstream in(path);
  long long n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

bool wait_for_steps(const std::string& out, long long lines, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (count_lines(out + "/trajectory.jsonl") < lines) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

TrajectoryFacts read_trajectory(const std::string& path, const Scenario& scenario) {
  std::map<int, double> body;
  for (const Robot& robot : scenario.robots)
    body[robot.id] = scenario.params(robot.type).body_radius_m;
  TrajectoryFacts facts;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  while (std::getline(in, line)) {
    ++facts.lines;
    const nlohmann::json step = nlohmann::json::parse(line);
    const long long k = step.at("step");
    if (step.contains("end")) facts.end_reason = step["end"];
    const auto& robots = step.at("robots");
    for (std::size_t a = 0; a < robots.size(); ++a) {
      const auto& ra = robots[a];
      if (ra.at("phase") == "active" && ra.at("task").get<int>() >= 0) {
        const int task = ra["task"];
        if (!facts.first_active.contains(task)) {
          facts.first_active[task] = k;
          facts.performer[task] = ra["id"];
        }
      }
      for (std::size_t b = a + 1; b < robots.size(); ++b) {
        const auto& rb = robots[b];
        const double dx = ra["x"].get<double>() - rb["x"].get<double>();
        const double dy = ra["y"].get<double>() - rb["y"].get<double>();
        const double dz = ra["z"].get<double>() - rb["z"].get<double>();
        const double clearance = std::sqrt(dx * dx + dy * dy + dz * dz) -
                                 body.at(ra["id"].get<int>()) - body.at(rb["id"].get<int>());
        if (clearance < facts.min_clearance_m) {
          facts.min_clearance_m = clearance;
          facts.closest =
              fmt::format("r{}-r{} at step {}", ra["id"].get<int>(), rb["id"].get<int>(), k);
        }
      }
    }
    for (const auto& r : robots) {
      for (const int task : r.at("done")) {
        facts.done_step.emplace(task, k);
        // A task done in the step it became performable (e.g. a go-to-goal task whose
        // robot already stood on it) is performed at that step.
        if (!facts.first_active.contains(task) || facts.first_active[task] > k) {
          facts.first_active[task] = k;
          facts.performer[task] = r["id"];
        }
      }
    }
  }
  return facts;
}

std::vector<std::string> prerequisite_violations(const Scenario& scenario,
                                                 const TrajectoryFacts& facts) {
  std::vector<std::string> out;
  for (const Task& task : scenario.tasks) {
    const auto active = facts.first_active.find(task.id);
    if (active == facts.first_active.end()) continue;
    for (const int p : task.prerequisites) {
      const auto done = facts.done_step.find(p);
      const auto performer_p = facts.performer.find(p);
      const bool same_robot = performer_p != facts.performer.end() &&
                              performer_p->second == facts.performer.at(task.id);
      if (done == facts.done_step.end()) {
        out.push_back(fmt::format("task {} performed but prerequisite {} never done", task.id, p));
      } else if (same_robot ? active->second < done->second : active->second <= done->second) {
        out.push_back(
            fmt::format("task {} performed from step {}, its prerequisite {} done at step {}",
                        task.id, active->second, p, done->second));
      }
    }
  }
  return out;
}

std::map<int, int> logged_no_progress_events(const std::string& out) {
  static const std::regex line(R"(r(\d+): sim stopped at step .* (\d+) no-progress events)");
  std::map<int, int> events;
  for (const auto& entry : std::filesystem::directory_iterator(out + "/logs")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("r", 0) != 0 || entry.path().extension() != ".log") continue;
    std::istringstream text(read_text(entry.path().string()));
    std::string row;
    std::smatch m;
    while (std::getline(text, row)) {
      if (std::regex_search(row, m, line)) events[std::stoi(m[1])] = std::stoi(m[2]);
    }
  }
  return events;
}

}  // namespace tcf::test
