#include "common/perception/poi_report.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "common/core/error.hpp"

namespace tcf::perception {
namespace {

using nlohmann::json;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double finite_number(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": must be finite");
  return v;
}

int integer(const json& j, const std::string& where) {
  if (!j.is_number_integer()) throw InputError(where + ": must be an integer");
  // get<int>() of a larger value would silently wrap.
  const bool fits = j.is_number_unsigned() ? j.get<std::uint64_t>() <= 1000000000u
                                           : std::llabs(j.get<std::int64_t>()) <= 1000000000;
  if (!fits) throw InputError(where + ": must be an integer of at most 1e9");
  return static_cast<int>(j.get<std::int64_t>());
}

PoiEstimate parse_estimate(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": must be an object");
  static const std::set<std::string> known = {"id",           "tag_id",     "position",
                                              "observations", "covariance", "robots"};
  for (const auto& [key, value] : j.items()) {
    if (!known.count(key)) throw InputError(where + "." + key + ": unknown key");
  }
  for (const char* key : {"id", "position"}) {
    if (!j.contains(key)) throw InputError(where + ": missing key '" + key + "'");
  }
  PoiEstimate e;
  e.id = integer(j["id"], where + ".id");
  e.tag_id = j.contains("tag_id") ? integer(j["tag_id"], where + ".tag_id") : -1;
  const json& p = j["position"];
  if (!p.is_array() || p.size() < 2 || p.size() > 3) {
    throw InputError(where + ".position: must be [x, y] or [x, y, z]");
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    e.position_m[static_cast<int>(k)] =
        finite_number(p[k], where + ".position[" + std::to_string(k) + "]");
  }
  if (j.contains("observations")) {
    e.observations = integer(j["observations"], where + ".observations");
    if (e.observations < 0) throw InputError(where + ".observations: must be >= 0");
    e.inlier_weight = e.observations;
  }
  if (j.contains("covariance")) {
    const json& c = j["covariance"];
    if (!c.is_array() || c.size() != 3) throw InputError(where + ".covariance: must be 3x3");
    for (int r = 0; r < 3; ++r) {
      if (!c[r].is_array() || c[r].size() != 3) {
        throw InputError(where + ".covariance: must be 3x3");
      }
      for (int k = 0; k < 3; ++k) {
        e.covariance_m2(r, k) = finite_number(c[r][k], where + ".covariance");
      }
    }
  }
  return e;
}

}  // namespace

PoiReport parse_poi_report(const std::string& json_text, const std::string& origin,
                           const std::filesystem::path& base_dir) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw InputError(origin + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw InputError(origin + ": must be a JSON object");
  if (!root.contains("pois")) throw InputError(origin + ": missing key 'pois'");
  if (!root["pois"].is_array()) throw InputError(origin + ": pois: must be a list");
  PoiReport report;
  if (root.contains("scenario") && root["scenario"].is_string()) {
    report.scenario = root["scenario"].get<std::string>();
  }
  if (root.contains("scenario_file")) {
    if (!root["scenario_file"].is_string()) {
      throw InputError(origin + ": scenario_file: must be a string");
    }
    std::filesystem::path file = root["scenario_file"].get<std::string>();
    if (file.is_relative() && !base_dir.empty()) file = base_dir / file;
    report.scenario_file = file.string();
  }
  std::set<int> ids;
  for (std::size_t i = 0; i < root["pois"].size(); ++i) {
    const std::string where = origin + ": pois[" + std::to_string(i) + "]";
    PoiEstimate e = parse_estimate(root["pois"][i], where);
    if (!ids.insert(e.id).second) {
      throw InputError(where + ".id: duplicate id " + std::to_string(e.id));
    }
    report.pois.push_back(e);
  }
  return report;
}

PoiReport read_poi_report(const std::filesystem::path& path) {
  return parse_poi_report(read_text(path), path.string(), path.parent_path());
}

json estimate_to_json(const PoiEstimate& e) {
  json cov = json::array();
  for (int r = 0; r < 3; ++r) {
    cov.push_back({e.covariance_m2(r, 0), e.covariance_m2(r, 1), e.covariance_m2(r, 2)});
  }
  return {{"id", e.id},
          {"tag_id", e.tag_id},
          {"position", {e.position_m.x(), e.position_m.y(), e.position_m.z()}},
          {"observations", e.observations},
          {"covariance", cov}};
}

json estimates_to_json(const std::vector<PoiEstimate>& estimates) {
  json list = json::array();
  for (const auto& e : estimates) list.push_back(estimate_to_json(e));
  return list;
}

json evaluation_to_json(const PoiEvaluation& ev) {
  json matches = json::array();
  for (const PoiMatch& m : ev.matches) {
    matches.push_back({{"poi_id", m.poi_id},
                       {"tag_id", m.poi_tag_id},
                       {"found", m.found},
                       {"estimate_index", m.estimate_index},
                       {"estimate_tag_id", m.estimate_tag_id},
                       {"error_m", m.estimate_index >= 0 ? json(m.error_m) : json(nullptr)}});
  }
  return {{"pois", ev.pois},
          {"estimates", ev.estimates},
          {"found", ev.found},
          {"missed", ev.missed},
          {"not_visible", ev.not_visible},
          {"not_visible_pois", ev.not_visible_ids},
          {"spurious", ev.spurious},
          {"tag_id_mismatches", ev.tag_id_mismatches},
          {"mean_error_m", ev.mean_error_m},
          {"median_error_m", ev.median_error_m},
          {"max_error_m", ev.max_error_m},
          {"matches", matches}};
}

std::vector<Poi> parse_ground_truth_pois(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  auto at = [&](const YAML::Node& n, const std::string& key, const std::string& reason) {
    return InputError(origin + ":" + std::to_string(n.Mark().line + 1) + ": " + key + ": " +
                      reason);
  };
  if (!root.IsMap() || !root["pois"]) throw InputError(origin + ": missing key 'pois'");
  const YAML::Node list = root["pois"];
  if (!list.IsSequence() || list.size() == 0) throw at(list, "pois", "must be a non-empty list");
  auto number = [&](const YAML::Node& n, const std::string& key) {
    double v = 0.0;
    try {
      if (!n.IsScalar()) throw at(n, key, "must be a number");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw at(n, key, "must be a number");
    }
    if (!std::isfinite(v)) throw at(n, key, "must be finite");
    return v;
  };
  auto integer_of = [&](const YAML::Node& n, const std::string& key) {
    try {
      if (n.IsScalar()) return n.as<int>();
    } catch (const YAML::Exception&) {
    }
    throw at(n, key, "must be an integer");
  };
  std::vector<Poi> pois;
  std::set<int> ids, tags;
  static const std::set<std::string> known = {"id", "tag_id", "position", "size_m", "yaw_rad"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string where = "pois[" + std::to_string(i) + "]";
    if (!n.IsMap()) throw at(n, where, "must be a mapping");
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) throw at(kv.first, where, "expected a key name");
      const auto key = kv.first.Scalar();
      if (!known.count(key)) throw at(kv.first, where + "." + key, "unknown key");
    }
    for (const char* key : {"id", "tag_id", "position"}) {
      if (!n[key]) throw at(n, where, std::string("missing key '") + key + "'");
    }
    Poi p;
    p.id = integer_of(n["id"], where + ".id");
    p.tag_id = integer_of(n["tag_id"], where + ".tag_id");
    if (p.tag_id < 0 || p.tag_id > 586)
      throw at(n["tag_id"], where + ".tag_id", "not in tag36h11 (0..586)");
    const YAML::Node pos = n["position"];
    if (!pos.IsSequence() || pos.size() < 2 || pos.size() > 3) {
      throw at(pos, where + ".position", "must be [x, y] or [x, y, z]");
    }
    for (std::size_t k = 0; k < pos.size(); ++k) {
      p.position[static_cast<int>(k)] = number(pos[k], where + ".position");
    }
    if (n["size_m"]) {
      p.size_m = number(n["size_m"], where + ".size_m");
      if (!(p.size_m > 0.0)) throw at(n["size_m"], where + ".size_m", "must be > 0");
    }
    if (n["yaw_rad"]) p.yaw_rad = number(n["yaw_rad"], where + ".yaw_rad");
    if (!ids.insert(p.id).second) {
      throw at(n["id"], where + ".id", "duplicate id " + std::to_string(p.id));
    }
    if (!tags.insert(p.tag_id).second) {
      throw at(n["tag_id"], where + ".tag_id", "duplicate tag_id " + std::to_string(p.tag_id));
    }
    pois.push_back(p);
  }
  return pois;
}

std::vector<Poi> load_ground_truth_pois(const std::filesystem::path& path) {
  return parse_ground_truth_pois(read_text(path), path.string());
}

nlohmann::json sensing_to_json(const SensingModel& s) {
  const PoseErrorModel& p = s.pose;
  return {{"model", s.model},
          {"pose",
           {{"position_white_m", p.position_white_m},
            {"attitude_white_rad", p.attitude_white_rad},
            {"position_bias_m", p.position_bias_m},
            {"attitude_bias_rad", p.attitude_bias_rad},
            {"bias_time_s", p.bias_time_s}}},
          {"lens", {{"k1", s.lens[0]}, {"k2", s.lens[1]}, {"p1", s.lens[2]}, {"p2", s.lens[3]}}},
          {"exposure_s", s.exposure_s},
          {"image_noise_gray", s.image_noise_gray},
          {"exposure_gain_sigma", s.exposure_gain_sigma},
          {"undistort", s.undistort}};
}

}  // namespace tcf::perception
