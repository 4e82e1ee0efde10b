#pragma once
// The fleet-scale part of bench_allocation (fleet_sizes.cpp): reading, problem set-up and
// GrdTA on generated missions of the given (tasks, robots) sizes.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

namespace tcf::bench {

/// One JSON object per size, each stage timed over `rounds` runs; allocate false: reading only.
nlohmann::json fleet_sizes(const std::vector<std::pair<int, int>>& sizes, int rounds,
                           std::uint64_t seed, bool allocate = true);

}  // namespace tcf::bench
