#pragma once
// The scenario's `sensing:` block (common/scenario/sensing.hpp): read, checked against the
// scenario's cameras, and written back.
#include <string>

#include "common/scenario/scenario.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {

/// Reads root's `sensing:` (absent: the default model). Accepts `sensing: default`,
/// `sensing: ideal`, or a map of `model:` (the base, default or ideal) and the values that
/// differ from it. Throws InputError "file:line: sensing.key: reason".
SensingModel read_sensing(const YamlField& root);

/// Gives every UAV camera of the scenario the sensing model's lens calibration; fails naming
/// `sensing.lens` when the lens cannot be inverted over a camera's image (the radial
/// polynomial folds back before the image corner). `root` (may be null: a CSV scenario)
/// names the line.
void apply_sensing(Scenario& scenario, const YamlField* root);

/// One line `sensing: ...` that read_sensing reads back to an equal model.
std::string sensing_to_yaml(const SensingModel& sensing);

}  // namespace tcf
