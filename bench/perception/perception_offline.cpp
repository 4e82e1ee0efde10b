// perception_offline: fly a scenario's aerial tasks offline (no DDS), render every camera
// frame, detect and localise the tags, filter, and evaluate against the ground truth.
// Prints one JSON object with --json; with --report writes a mission-report style file
// that `tcf evaluate-pois` reads.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "common/perception/poi_report.hpp"
#include "robot_agent/perception/camera_library.hpp"
#include "tests/perception/harness/offline_run.hpp"

namespace {

using namespace tcf;
using namespace tcf::perception;

std::vector<std::vector<int>> parse_sequences(const std::string& text) {
  std::vector<std::vector<int>> out;
  std::stringstream robots(text);
  std::string robot;
  while (std::getline(robots, robot, ';')) {
    std::vector<int> seq;
    std::stringstream ids(robot);
    std::string id;
    while (std::getline(ids, id, ',')) {
      try {
        std::size_t used = 0;
        seq.push_back(std::stoi(id, &used));
        if (used != id.size()) throw std::invalid_argument(id);
      } catch (const std::exception&) {
        throw InputError("--sequences: '" + id + "' is not a task id");
      }
    }
    out.push_back(seq);
  }
  return out;
}

RangeMethod parse_method(const std::string& m) {
  if (m == "ground") return RangeMethod::kGroundPlane;
  if (m == "size") return RangeMethod::kTagSize;
  if (m == "pose") return RangeMethod::kTagPose;
  throw InputError("--method: '" + m + "' is not ground, size or pose");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Offline aerial observation of a scenario (render, detect, localise, evaluate)"};
  OfflineRun run;
  std::string scenario, pois, camera_name, sequences, method = "ground", report, cameras_file;
  cameras_file = std::string(TCF_SOURCE_DIR) + "/configs/cameras.yaml";
  int period = 0;
  bool json_out = false, kmeans_detail = false;
  app.add_option("--scenario", scenario, "scenario YAML (robots, tasks)")->required();
  app.add_option("--pois", pois, "ground-truth POI YAML (default: the scenario's pois)");
  app.add_option("--camera", camera_name, "camera name in --cameras for every UAV type");
  app.add_option("--cameras", cameras_file, "cameras file");
  app.add_option("--sequences", sequences,
                 "task ids per robot: '6,7,8;9,1;0,12' (default: "
                 "robot 0 flies all tasks in id order)");
  app.add_option("--method", method, "range method: ground (eq. 4.43), size (4.45), pose");
  app.add_option("--period", period, "camera period in steps (default: the camera's)");
  app.add_option("--noise", run.observation.render.noise_sigma_gray, "image noise sigma (gray)");
  app.add_option("--blur", run.observation.render.blur_sigma_px, "image blur sigma (px)");
  app.add_option("--seed", run.observation.noise_seed, "image noise seed");
  app.add_option("--pose-noise-m", run.observation.pose_noise.position_m,
                 "std dev of the camera position the localiser is given (m)");
  app.add_option("--pose-noise-rad", run.observation.pose_noise.angle_rad,
                 "std dev of its roll, pitch, yaw (rad)");
  std::string sensing = "scenario";
  app.add_option("--sensing", sensing,
                 "sensing model: scenario (the scenario's), default (lens, blur, gain, noise, "
                 "pose error) or ideal")
      ->check(CLI::IsMember({"scenario", "default", "ideal"}))
      ->capture_default_str();
  app.add_option("--gate", run.observation.evaluation.gate_m, "match gate (m)");
  app.add_option("--report", report, "write the estimates as a mission report JSON here");
  bool all_frames = false;
  app.add_flag("--all-frames", all_frames, "also render and process frames with no tag in view");
  app.add_flag("--json", json_out, "print one JSON object");
  app.add_flag("--kmeans-detail", kmeans_detail, "include the k-means per-POI matches");
  try {
    app.parse(argc, argv);
    run.scenario = scenario;
    if (sensing == "default") run.sensing = SensingModel{};
    if (sensing == "ideal") run.sensing = SensingModel::ideal();
    run.observation.skip_empty_frames = !all_frames;
    run.pois = pois;
    if (!camera_name.empty()) run.camera = load_camera(cameras_file, camera_name);
    if (!sequences.empty()) run.sequences = parse_sequences(sequences);
    run.observation.localizer.localization.method = parse_method(method);
    if (run.observation.render.noise_sigma_gray > 0.0) {
      run.observation.localizer.detector.quad_sigma = 0.8;  // the library's advice for noise
    }
    if (run.camera && period > 0) run.camera->period_steps = period;
    const auto t0 = std::chrono::steady_clock::now();
    if (period > 0 && !run.camera) {
      // Period override without a camera override: applied after loading below.
      throw InputError("--period needs --camera");
    }
    const OfflineRunResult r = run_offline(run);
    const double wall_s = tcf::seconds_since(t0);
    nlohmann::json out = {{"scenario", r.scenario.name},
                          {"method", method},
                          {"noise_sigma_gray", run.observation.render.noise_sigma_gray},
                          {"blur_sigma_px", run.observation.render.blur_sigma_px},
                          {"pose_noise_m", run.observation.pose_noise.position_m},
                          {"pose_noise_rad", run.observation.pose_noise.angle_rad},
                          {"sensing", sensing_to_json(run.sensing.value_or(r.scenario.sensing))},
                          {"frames", r.observation.frames},
                          {"skipped_empty_frames", r.observation.skipped_frames},
                          {"raw_observations", r.observation.observations.size()},
                          {"wall_s", wall_s},
                          {"tag_id_grouping", evaluation_to_json(r.observation.evaluation)},
                          {"kmeans", evaluation_to_json(r.observation.kmeans_evaluation)}};
    if (!kmeans_detail) out["kmeans"].erase("matches");
    std::vector<long> steps;
    for (const auto& t : r.trajectories) steps.push_back(static_cast<long>(t.size()));
    out["steps_per_uav"] = steps;
    if (!report.empty()) {
      nlohmann::json rep = {{"scenario", r.scenario.name},
                            {"scenario_file", std::filesystem::absolute(scenario).string()},
                            {"pois", estimates_to_json(r.observation.estimates)}};
      std::ofstream(report) << rep.dump(2) << "\n";
    }
    if (json_out) {
      std::cout << out.dump() << "\n";
    } else {
      const auto& e = r.observation.evaluation;
      std::cout << r.scenario.name << " (" << method << "): " << e.found << "/" << e.pois
                << " found, " << e.spurious << " spurious, mean " << e.mean_error_m << " m, max "
                << e.max_error_m << " m; k-means mean "
                << r.observation.kmeans_evaluation.mean_error_m << " m; " << r.observation.frames
                << " frames in " << wall_s << " s\n";
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "perception_offline: " << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}
