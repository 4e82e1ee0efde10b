// bench_sensing_sweep: the localisation error against each source of the sensing model
// (common/scenario/sensing.hpp). Flies the offline 16T-3R and RB5 replica missions
// (tests/perception/harness, as perception_offline) once per row: ideal, the default model, each
// source of it alone, and sweeps of the pose bias, the exposure and the lens with and without
// undistortion. Prints JSON, or with --markdown the table of docs/benchmarks/perception.md.
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/error.hpp"
#include "common/perception/poi_report.hpp"
#include "robot_agent/perception/camera_library.hpp"
#include "tests/perception/harness/offline_run.hpp"

namespace {

using namespace tcf;
using namespace tcf::perception;

struct Row {
  std::string name;
  SensingModel sensing;
};

/// The ideal model with `change` applied: one source alone.
SensingModel only(const std::function<void(SensingModel&)>& change) {
  SensingModel s = SensingModel::ideal();
  change(s);
  s.model = "custom";
  return s;
}

std::vector<Row> rows() {
  const SensingModel d;
  std::vector<Row> out = {{"ideal", SensingModel::ideal()}, {"default (all on)", d}};
  out.push_back({"default, no undistortion", [] {
                   SensingModel s;
                   s.undistort = false;
                   return s;
                 }()});
  out.push_back({"pose error only (default)", only([&](SensingModel& s) { s.pose = d.pose; })});
  for (double bias : {0.01, 0.05, 0.1, 0.17}) {
    out.push_back({"pose bias " + std::to_string(bias).substr(0, 4) + " m/axis only",
                   only([&](SensingModel& s) {
                     s.pose = d.pose;
                     s.pose.position_bias_m = bias;
                   })});
  }
  out.push_back({"pose white 0.05 m, 0.02 rad only (old flags)", only([](SensingModel& s) {
                   s.pose.position_white_m = 0.05;
                   s.pose.attitude_white_rad = 0.02;
                 })});
  out.push_back({"attitude bias 0.02 rad only",
                 only([&](SensingModel& s) { s.pose.attitude_bias_rad = 0.02; })});
  for (double exposure : {0.008, 0.02, 0.04}) {
    out.push_back({"blur, exposure " + std::to_string(int(exposure * 1000)) + " ms only",
                   only([&](SensingModel& s) { s.exposure_s = exposure; })});
  }
  out.push_back({"lens only, undistorted", only([&](SensingModel& s) { s.lens = d.lens; })});
  out.push_back({"lens only, not undistorted", only([&](SensingModel& s) {
                   s.lens = d.lens;
                   s.undistort = false;
                 })});
  out.push_back({"noise 3 + gain 0.1 only", only([&](SensingModel& s) {
                   s.image_noise_gray = d.image_noise_gray;
                   s.exposure_gain_sigma = d.exposure_gain_sigma;
                 })});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Localisation error against each source of the scenario's sensing model"};
  bool markdown = false;
  std::string only_row;
  app.add_flag("--markdown", markdown, "print the markdown table instead of JSON");
  app.add_option("--row", only_row, "run only the rows whose name contains this");
  CLI11_PARSE(app, argc, argv);
  const std::string root = TCF_SOURCE_DIR;
  OfflineRun s16;
  s16.scenario = root + "/configs/scenarios/16T-3R.yaml";
  s16.pois = root + "/configs/pois/16T-3R.yaml";
  s16.camera = load_camera(root + "/configs/cameras.yaml", "hector_downward");
  s16.sequences = {{6, 7, 8, 3, 2}, {9, 1, 10, 4}, {0, 12, 11, 14, 15, 5, 13}};
  OfflineRun rb5;
  rb5.scenario = root + "/configs/pois/rb5-replica-tasks.yaml";
  nlohmann::json out = {{"benchmark", "sensing_sweep"}, {"rows", nlohmann::json::array()}};
  if (markdown) {
    std::cout << "| sensing | 16T-3R found | spurious | mean (m) | max (m) | RB5 found | "
                 "spurious | mean (m) | max (m) |\n|---|---|---|---|---|---|---|---|---|\n";
  }
  try {
    for (const Row& row : rows()) {
      if (!only_row.empty() && row.name.find(only_row) == std::string::npos) continue;
      nlohmann::json entry = {{"row", row.name}, {"sensing", sensing_to_json(row.sensing)}};
      std::string line = "| " + row.name;
      for (OfflineRun* run : {&s16, &rb5}) {
        run->sensing = row.sensing;
        const PoiEvaluation e = run_offline(*run).observation.evaluation;
        entry[run == &s16 ? "16T-3R" : "rb5-replica"] = {{"found", e.found},
                                                         {"pois", e.pois},
                                                         {"spurious", e.spurious},
                                                         {"mean_error_m", e.mean_error_m},
                                                         {"max_error_m", e.max_error_m}};
        char cells[160];
        std::snprintf(cells, sizeof cells, " | %d/%d | %d | %.4f | %.4f", e.found, e.pois,
                      e.spurious, e.mean_error_m, e.max_error_m);
        line += cells;
      }
      if (markdown) std::cout << line << " |\n" << std::flush;
      out["rows"].push_back(entry);
    }
  } catch (const InputError& e) {
    std::cerr << "bench_sensing_sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!markdown) std::cout << out.dump(2) << "\n";
  return 0;
}
