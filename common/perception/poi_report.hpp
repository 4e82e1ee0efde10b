#pragma once
// The `pois` part of a mission report (JSON) and ground-truth POIs (YAML): reading,
// writing and validating them. Schema in robot_agent/perception/README.md.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/perception/matching.hpp"
#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::perception {

/// What evaluate-pois reads from a mission report.
struct PoiReport {
  std::string scenario;           ///< scenario name, "" if absent
  std::string scenario_file;      ///< scenario YAML, resolved against the report's folder
  std::vector<PoiEstimate> pois;  ///< the estimates
};

/// Parses a report; throws InputError "origin: key: reason" on bad input.
PoiReport parse_poi_report(const std::string& json_text, const std::string& origin,
                           const std::filesystem::path& base_dir = {});
PoiReport read_poi_report(const std::filesystem::path& path);

/// One estimate as {id, tag_id, position, observations, covariance}.
nlohmann::json estimate_to_json(const PoiEstimate& estimate);
/// The report's `pois` list.
nlohmann::json estimates_to_json(const std::vector<PoiEstimate>& estimates);

/// The summary `evaluate-pois --json` prints (pois, found, missed, not_visible and
/// not_visible_pois (under a roof), spurious, mean_error_m,
/// max_error_m, ..., matches).
nlohmann::json evaluation_to_json(const PoiEvaluation& evaluation);

/// The report's `sensing`: the model the mission ran with ("default", "ideal", "custom") and
/// its values, so a reader knows whether the errors include a realistic sensor.
nlohmann::json sensing_to_json(const SensingModel& sensing);

/// Ground-truth POIs from the `pois:` list of a YAML file (a scenario or a POI file):
/// [{id, tag_id, position: [x, y(, z)], size_m, yaw_rad}]. Other top-level keys are
/// ignored. Throws InputError "file:line: key: reason".
std::vector<Poi> load_ground_truth_pois(const std::filesystem::path& path);
std::vector<Poi> parse_ground_truth_pois(const std::string& yaml_text, const std::string& origin);

}  // namespace tcf::perception
