#pragma once
// The experiment file's `rig:` block (docs/experiments.md): where the rig is, its register map,
// and how the control loop runs. Read strictly, with file:line errors, like the rest of the file.
#include <yaml-cpp/yaml.h>

#include "sistr/config/yaml_fields.hpp"
#include "sistr/experiments/experiment.hpp"

namespace sistr::experiments {

using config::YamlFields;

// `rig.register_map`: {command_base, status_base, position_unit_m}, each optional (the
// default map's value); a layout that fails RegisterLayout::Check is an error at the key.
rig::RegisterLayout ReadRegisterMap(const YamlFields& y, const YAML::Node& node);

RigConfig ReadRig(const YamlFields& y, const YAML::Node& node);

}  // namespace sistr::experiments
