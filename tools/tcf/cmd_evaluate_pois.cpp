// tcf evaluate-pois REPORT [GROUND_TRUTH] [--json]: matches a mission report's POI
// estimates one-to-one to the ground truth (Hungarian algorithm, as the thesis's linear
// sum assignment) and prints found / missed / spurious and the errors. Ground truth is the
// `pois` list of a YAML file; default: the report's scenario_file. POIs under a roof of
// the report's scenario (an obstacle standing above the ground) are counted not visible.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/error.hpp"
#include "common/perception/matching.hpp"
#include "common/perception/poi_report.hpp"
#include "common/scenario/environment_yaml.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_evaluate_pois {
namespace {

struct Options {
  std::string report;
  std::string ground_truth;
  double gate_m = 2.0;
  bool three_d = false;
  bool json = false;
};

// The roofs of the scenario's obstacles: only its obstacles: and map: keys are read, so a
// POI-only YAML (no robots) serves as well, without roofs.
std::vector<tcf::geometry::Polygon> roofs_of(const std::string& scenario_file) {
  const tcf::YamlField root{tcf::parse_yaml_text(tcf::read_text_file(scenario_file), scenario_file),
                            scenario_file, ""};
  if (!root.node.IsMap()) return {};
  return tcf::perception::roof_footprints(tcf::read_environment(root, scenario_file));
}

void run(const Options& o) {
  const tcf::perception::PoiReport report = tcf::perception::read_poi_report(o.report);
  std::string truth_file = o.ground_truth;
  if (truth_file.empty()) {
    if (report.scenario_file.empty()) {
      throw tcf::InputError(o.report + ": no scenario_file; give GROUND_TRUTH");
    }
    truth_file = report.scenario_file;
  }
  const auto truth = tcf::perception::load_ground_truth_pois(truth_file);
  tcf::perception::EvaluationParams params;
  params.gate_m = o.gate_m;
  params.planar = !o.three_d;
  if (!report.scenario_file.empty()) params.roofs = roofs_of(report.scenario_file);
  const auto ev = tcf::perception::evaluate(report.pois, truth, params);
  if (o.json) {
    nlohmann::json out = tcf::perception::evaluation_to_json(ev);
    out["report"] = o.report;
    out["ground_truth"] = truth_file;
    out["gate_m"] = o.gate_m;
    out["metric"] = o.three_d ? "3d" : "2d";
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << fmt::format(
      "{}: {} POIs, {} estimates: {} found, {} missed, {} spurious{}\n", o.report, ev.pois,
      ev.estimates, ev.found, ev.missed, ev.spurious,
      ev.not_visible > 0 ? fmt::format(", {} not visible (under a roof)", ev.not_visible) : "");
  std::cout << fmt::format("error ({}): mean {:.4f} m, median {:.4f} m, max {:.4f} m\n",
                           o.three_d ? "3D" : "2D", ev.mean_error_m, ev.median_error_m,
                           ev.max_error_m);
  std::cout << "  poi  tag  estimate  error_m\n";
  for (const auto& m : ev.matches) {
    const std::string err = m.estimate_index >= 0 ? fmt::format("{:.4f}", m.error_m) : "-";
    std::cout << fmt::format("  {:>3}  {:>3}  {:>8}  {:>7}{}\n", m.poi_id, m.poi_tag_id,
                             m.estimate_index, err, m.found ? "" : "  missed");
  }
}

void setup(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "evaluate-pois", "Match POI estimates of a mission report to ground truth (Hungarian)");
  static Options o;
  sub->add_option("report", o.report, "Mission report JSON with a `pois` list")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("ground_truth", o.ground_truth,
                  "YAML with a `pois` list (default: the report's scenario_file)")
      ->check(CLI::ExistingFile);
  sub->add_option("--gate", o.gate_m, "Matched pairs farther apart (m) count as missed + spurious")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--3d", o.three_d, "3D error (default 2D, as thesis Table 6.4)");
  sub->add_flag("--json", o.json, "Print one JSON object");
  sub->callback([] { run(o); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_evaluate_pois
