#pragma once
// The scripted requests of a scenario: `events:` (add, cancel, fail at a lockstep step) and
// `poi_tasks:` (the template of the tasks made from localised POIs).
#include "common/scenario/scenario.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {

/// Reads and checks both keys of `root` into `scenario`, whose robots, tasks and POIs are
/// already valid. Events end up sorted by step (stable); the first violation throws
/// InputError "file:line: key: reason".
void read_scenario_requests(const YamlField& root, Scenario& scenario);

}  // namespace tcf
