#pragma once
// bench_fleet --scale: generated fleets of 100 and 1000 robots through scripts/launch.sh,
// one agent process per robot and K agents per process; step rate, start-up (launch to the
// first step), announce time and peak memory per robot (docs/benchmarks/fleet.md).
#include <nlohmann/json.hpp>

namespace tcf::bench {

struct ScaleOptions {
  int rounds = 1;        ///< runs per mission, >= 1
  int domain = 120;      ///< DDS domain of the first run; one per run
  bool thousand = true;  ///< include the 1000-robot mission (minutes)
};

/// Runs the scale missions; one JSON object per mission (medians over the rounds).
nlohmann::json run_scale_missions(const ScaleOptions& options);

}  // namespace tcf::bench
