// bench_perception_frame: time of detection + localisation (PoiLocalizer::process) of one
// 640x480 8-bit frame, and of rendering it (CameraRenderer::render). Frames come from the
// offline flights of 16T-3R (Hector downward camera) and the RB5 replica (45 deg tracking
// camera), ideal and with the default sensing model (lens, motion blur, gain,
// noise; the localiser then also undistorts); only frames with a whole tag in view are timed. Both
// wall time and the thread's CPU time are reported (the CPU time is robust to other load on a
// shared machine); OpenCV runs single-threaded here so both measure one core. Prints JSON.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/core/utility.hpp>

#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"
#include "common/perception/camera_model.hpp"
#include "common/perception/poi_report.hpp"
#include "common/scenario/scenario_io.hpp"
#include "robot_agent/perception/camera_library.hpp"
#include "robot_agent/perception/poi_localizer.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "tests/perception/harness/aerial_observation.hpp"

namespace {

using namespace tcf;
using namespace tcf::perception;
using Clock = std::chrono::steady_clock;

double thread_cpu_ms() { return thread_cpu_s() * 1e3; }

struct Case {
  std::string name;
  std::string scenario, pois, camera;  // camera "" = the scenario's robot type camera
  std::vector<std::vector<int>> sequences;
};

nlohmann::json stats_ms(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  auto q = [&](double p) { return ms[std::min(ms.size() - 1, std::size_t(p * ms.size()))]; };
  return {{"n", ms.size()},
          {"mean_ms", mean},
          {"median_ms", q(0.5)},
          {"p95_ms", q(0.95)},
          {"max_ms", ms.back()}};
}

nlohmann::json run_case(const Case& c, int max_frames, int reps, double noise,
                        const SensingModel& sensing) {
  const std::string root = TCF_SOURCE_DIR;
  Scenario scenario = load_scenario(root + "/" + c.scenario);
  const std::vector<Poi> pois = load_ground_truth_pois(root + "/" + c.pois);
  const auto trajectories = fly_sequences(scenario, c.sequences);
  CameraConfig camera = c.camera.empty() ? *scenario.params(scenario.robots[0].type).camera
                                         : load_camera(root + "/configs/cameras.yaml", c.camera);
  camera.distortion = sensing.lens;
  sim::RenderParams rp;
  rp.noise_sigma_gray = noise > 0 ? noise : sensing.image_noise_gray;
  rp.exposure_s = sensing.exposure_s;
  rp.exposure_gain_sigma = sensing.exposure_gain_sigma;
  const sim::CameraRenderer renderer(camera, pois, rp);
  PoiLocalizerParams lp;
  lp.undistort = sensing.undistort;
  if (rp.noise_sigma_gray > 0) lp.detector.quad_sigma = 0.8;  // as the agent does
  PoiLocalizer localizer(camera, lp);
  Rng rng(3);
  std::vector<cv::Mat> frames;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> render_ms, render_cpu_ms;
  for (const auto& traj : trajectories) {
    for (std::size_t k = 0; k < traj.size() && int(frames.size()) < max_frames; k += 5) {
      const Eigen::Isometry3d pose = camera_pose_in_world(traj[k].pose, camera);
      if (renderer.visible_pois(pose).empty()) continue;
      const auto t0 = Clock::now();
      const double c0 = thread_cpu_ms();
      frames.push_back(renderer.render(traj[k].pose, &rng, motion_at(traj, k)));
      render_cpu_ms.push_back(thread_cpu_ms() - c0);
      render_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      poses.push_back(pose);
    }
  }
  if (frames.empty()) throw InputError(c.name + ": no frame with a tag in view");
  std::vector<double> perceive_ms, perceive_cpu_ms;
  long detections = 0;
  for (int r = 0; r < reps; ++r) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const auto t0 = Clock::now();
      const double c0 = thread_cpu_ms();
      detections += static_cast<long>(localizer.process(frames[i], poses[i]).size());
      perceive_cpu_ms.push_back(thread_cpu_ms() - c0);
      perceive_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  }
  return {{"case", c.name},
          {"image", {camera.width_px, camera.height_px}},
          {"noise_sigma_gray", rp.noise_sigma_gray},
          {"sensing", sensing_to_json(sensing)},
          {"frames", frames.size()},
          {"detections_per_frame", double(detections) / double(perceive_ms.size())},
          {"detect_and_localise_wall", stats_ms(perceive_ms)},
          {"detect_and_localise_cpu", stats_ms(perceive_cpu_ms)},
          {"render_wall", stats_ms(render_ms)},
          {"render_cpu", stats_ms(render_cpu_ms)}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Per-frame time of AprilTag detection + POI localisation (640x480 mono8)"};
  int max_frames = 150, reps = 3;
  app.add_option("--frames", max_frames, "frames per case (with a tag in view)");
  app.add_option("--reps", reps, "passes over the frames");
  CLI11_PARSE(app, argc, argv);
  cv::setNumThreads(1);
  const std::vector<Case> cases = {
      {"16T-3R hector_downward",
       "configs/scenarios/16T-3R.yaml",
       "configs/pois/16T-3R.yaml",
       "hector_downward",
       {{6, 7, 8, 3, 2}, {9, 1, 10, 4}, {0, 12, 11, 14, 15, 5, 13}}},
      {"rb5-replica rb5_tracking",
       "configs/pois/rb5-replica-tasks.yaml",
       "configs/pois/rb5-replica.yaml",
       "",
       {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17}}}};
  nlohmann::json out = {{"benchmark", "perception_frame"}, {"cases", nlohmann::json::array()}};
  try {
    for (const Case& c : cases) {
      const SensingModel ideal = SensingModel::ideal();
      for (double noise : {0.0, 8.0}) {
        out["cases"].push_back(run_case(c, max_frames, reps, noise, ideal));
      }
      out["cases"].push_back(run_case(c, max_frames, reps, 0.0, SensingModel{}));
    }
  } catch (const InputError& e) {
    std::cerr << "bench_perception_frame: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
