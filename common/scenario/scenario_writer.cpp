// to_yaml: writes a scenario in the format load_scenario reads. Shortest round-trip number
// formatting, so reading it back gives the same model. Suitability and robot types are
// left to the defaults of the folder the file is read from.
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "common/scenario/scenario_io.hpp"

namespace tcf {
namespace {

std::string point(const Eigen::Vector3d& p) {
  if (p.z() == 0.0) return fmt::format("[{}, {}]", p.x(), p.y());
  return fmt::format("[{}, {}, {}]", p.x(), p.y(), p.z());
}

std::string int_list(const std::vector<int>& values) {
  return fmt::format("[{}]", fmt::join(values, ", "));
}

void write_geometry(std::ostringstream& out, const TaskGeometry& g) {
  if (g.height_m) out << fmt::format(", height_m: {}", *g.height_m);
  if (g.width_m) out << fmt::format(", width_m: {}", *g.width_m);
  if (g.side_m) out << fmt::format(", side_m: {}", *g.side_m);
  if (g.swath_m) out << fmt::format(", swath_m: {}", *g.swath_m);
  if (g.heading_rad) out << fmt::format(", heading_rad: {}", *g.heading_rad);
}

}  // namespace

std::string to_yaml(const Scenario& scenario) {
  std::ostringstream out;
  out << fmt::format("name: {}\n", scenario.name);
  out << fmt::format("min_suitability: {}\n", scenario.min_suitability);
  if (scenario.return_to_start) out << "return_to_start: true\n";
  out << "robots:\n";
  for (const Robot& r : scenario.robots) {
    out << fmt::format("  - {{id: {}, type: {}, start: {}", r.id, to_string(r.type),
                       point(r.start));
    if (r.start_yaw_rad != 0.0) out << fmt::format(", yaw_rad: {}", r.start_yaw_rad);
    if (std::isfinite(r.capacity)) out << fmt::format(", capacity: {}", r.capacity);
    out << "}\n";
  }
  out << "tasks:\n";
  for (const Task& t : scenario.tasks) {
    out << fmt::format("  - {{id: {}, type: {}, location: {}, cost: {}", t.id, to_string(t.type),
                       point(t.location), t.cost);
    if (!t.prerequisites.empty()) out << ", prerequisites: " << int_list(t.prerequisites);
    if (!t.only_robots.empty()) out << ", only_robots: " << int_list(t.only_robots);
    write_geometry(out, t.geometry);
    out << "}\n";
  }
  if (!scenario.pois.empty()) {
    out << "pois:\n";
    for (const Poi& p : scenario.pois) {
      out << fmt::format(
          "  - {{id: {}, tag_id: {}, position: [{}, {}, {}], size_m: {}, "
          "yaw_rad: {}}}\n",
          p.id, p.tag_id, p.position.x(), p.position.y(), p.position.z(), p.size_m, p.yaw_rad);
    }
  }
  return out.str();
}

}  // namespace tcf
