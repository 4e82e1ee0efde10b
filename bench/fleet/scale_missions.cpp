#include "bench/fleet/scale_missions.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "common/core/clock.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::bench {
namespace {

struct Mission {
  std::string label;
  int tasks = 0, robots = 0;
  unsigned seed = 7;
  int agents_per_process = 1;
  int max_steps = 600;
  std::vector<std::string> extra = {};  ///< more launcher options
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Peak resident memory (VmHWM, kB) of a process, 0 when it is gone.
long peak_rss_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = 0;
  while (status >> key) {
    if (key == "VmHWM:") {
      status >> value;
      return value;
    }
    status.ignore(4096, '\n');
  }
  return 0;
}

// Samples the peak memory of every process of the launch in `out` until `stop`.
class MemorySampler {
 public:
  explicit MemorySampler(std::string out) : out_(std::move(out)), thread_([this] { loop(); }) {}
  ~MemorySampler() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::map<std::string, long> peaks_kb() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return peaks_;
  }

 private:
  void loop() {
    while (!stop_) {
      for (const auto& [label, pid] : test::read_pids(out_)) {
        peaks_[label] = std::max(peaks_[label], peak_rss_kb(pid));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
  }
  std::string out_;
  std::atomic<bool> stop_{false};
  std::map<std::string, long> peaks_;
  std::thread thread_;
};

std::string generate(const Mission& m, const std::string& dir) {
  const std::string path = dir + "/scenario.yaml";
  std::ostringstream cmd;
  cmd << test::bin_dir() << "/tcf generate --tasks " << m.tasks << " --robots " << m.robots
      << " --seed " << m.seed << " --out " << path;
  if (std::system(cmd.str().c_str()) != 0) throw std::runtime_error("tcf generate failed");
  return path;
}

nlohmann::json run_one(const Mission& m, int rounds, int& domain) {
  std::vector<double> rate, launcher_s, startup_s, announce_s, agent_mb_per_robot;
  double sim_mb = 0.0, coordinator_mb = 0.0;
  long long steps = 0;
  for (int r = 0; r < rounds; ++r) {
    const std::string dir = test::fresh_dir("bench_scale_" + std::to_string(domain));
    const std::string scenario = generate(m, dir);
    const std::string out = dir + "/out";
    const auto start = std::chrono::steady_clock::now();
    double launcher = 0.0;
    std::map<std::string, long> peaks;
    {
      MemorySampler sampler(out);
      std::vector<std::string> args = {"--camera",
                                       "off",
                                       "--max-steps",
                                       std::to_string(m.max_steps),
                                       "--agents-per-process",
                                       std::to_string(m.agents_per_process)};
      args.insert(args.end(), m.extra.begin(), m.extra.end());
      args.push_back("--no-record");  // step rates without a recording dashboard
      test::run_launcher(scenario, out, domain++, args, 900.0);
      launcher = seconds_since(start);
      peaks = sampler.peaks_kb();
    }
    const nlohmann::json report = test::read_json(out + "/report.json");
    steps = report["steps"];
    const double mission = report["wall_time_s"];
    rate.push_back(report["step_rate_hz"]);
    launcher_s.push_back(launcher);
    startup_s.push_back(launcher - mission);  // launch -> first step, plus the shutdown
    announce_s.push_back(report["announce_wall_s"]);
    long agents_kb = 0;
    for (const auto& [label, kb] : peaks) {
      if (label.rfind('r', 0) == 0) agents_kb += kb;
    }
    agent_mb_per_robot.push_back(agents_kb / 1024.0 / m.robots);
    sim_mb = peaks["sim"] / 1024.0;
    coordinator_mb = peaks["coordinator"] / 1024.0;
  }
  return {{"mission", m.label},
          {"robots", m.robots},
          {"tasks", m.tasks},
          {"agents_per_process", m.agents_per_process},
          {"steps", steps},
          {"step_rate_hz_median", median(rate)},
          {"step_rate_hz_min", *std::min_element(rate.begin(), rate.end())},
          {"launcher_wall_s_median", median(launcher_s)},
          {"startup_s_median", median(startup_s)},
          {"announce_wall_s_median", median(announce_s)},
          {"agent_peak_rss_mb_per_robot", median(agent_mb_per_robot)},
          {"sim_peak_rss_mb", sim_mb},
          {"coordinator_peak_rss_mb", coordinator_mb}};
}

}  // namespace

nlohmann::json run_scale_missions(const ScaleOptions& options) {
  std::vector<Mission> missions = {
      {"100 robots, one process each", 400, 100, 7, 1, 600},
      {"100 robots, 10 processes of 10", 400, 100, 7, 10, 600},
      // The same with a sample per robot and step each way, as before the batched lockstep.
      {"100 robots, 10 processes of 10, per-robot lockstep",
       400,
       100,
       7,
       10,
       600,
       {"--per-robot-lockstep"}},
  };
  if (options.thousand) {
    // GrdTA: the default GrdGenTA needs about 6 s at this size (docs/benchmarks/fleet.md).
    missions.push_back(
        {"1000 robots, 10 processes of 100", 4000, 1000, 11, 100, 300, {"--algorithm", "grdta"}});
  }
  nlohmann::json out = nlohmann::json::array();
  int domain = options.domain;
  for (const Mission& m : missions) out.push_back(run_one(m, options.rounds, domain));
  return out;
}

}  // namespace tcf::bench
