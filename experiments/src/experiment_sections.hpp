#pragma once
// The sections of an experiment file, each read by its own function (experiment_loader.cpp
// reads the top level, the rig and the sweep path).
#include "sistr/config/yaml_fields.hpp"
#include "sistr/experiments/experiment.hpp"

namespace sistr::experiments {

using config::YamlFields;

// The whole experiment from its parsed top level (LoadExperiment reads the file first; a
// campaign passes each run's node, the base file's with the sweep's values set in it).
Experiment ReadExperiment(const YamlFields& y, const YAML::Node& root);

recording::SensorInfo ReadSensor(const YamlFields& y, const YAML::Node& node);
SensorLink ReadSensorLink(const YamlFields& y, const YAML::Node& node);
ObscurantConfig ReadObscurant(const YamlFields& y, const YAML::Node& node);
SweepPath ReadSweep(const YamlFields& y, const YAML::Node& node);
// Fills e.flight, e.flight_options and e.geodetic_origin; `at` is the key path in messages
// ("flight", or "path.waypoints[2].fly" for a flight step of a sweep).
void ReadFlight(const YamlFields& y, const YAML::Node& node, const std::string& at, Experiment& e);
void ReadMapping(const YamlFields& y, const YAML::Node& node, const std::string& at,
                 rig::WorkspaceMapping& mapping);

}  // namespace sistr::experiments
