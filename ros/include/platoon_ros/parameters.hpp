#pragma once
// The nodes' private parameters as platoon's scenario keys, and small helpers the nodes share.

#include <ros/node_handle.h>

#include <cstddef>
#include <string>
#include <vector>

#include "platoon/io/formats/scenario.hpp"

namespace platoon::rosmsg {

/// The scenario of ~scenario (default: the shipped paper.yaml) with every other private parameter
/// applied as an override: ~set (a list of "key=value", as platoon-sim --set), and each remaining
/// parameter by name, '/' as '.' (~tracker/quad_decimate is tracker.quad_decimate). `own` names
/// the node's parameters that are not scenario keys; `extra` overrides come last (the node's own
/// choices, e.g. the simulator's "sensor=image"). Without ~scenario, `default_scenario` is read.
/// @throws ConfigError naming the key.
Scenario loadScenarioFromParameters(const ::ros::NodeHandle& pnh, const std::vector<std::string>& own,
                                    const std::string& default_scenario, const std::vector<std::string>& extra = {});

/// The overrides alone (what loadScenarioFromParameters applies), sorted by key.
std::vector<std::string> parameterOverrides(const ::ros::NodeHandle& pnh, const std::vector<std::string>& own);

/// ~index, else N of the node's robotN namespace. @throws ConfigError if neither gives a number >= 1.
std::size_t vehicleIndex(const ::ros::NodeHandle& pnh);

/// The p-th percentile (0..100, nearest rank) of values; 0 when empty. Reorders values.
double percentile(std::vector<double>& values, double p);

}  // namespace platoon::rosmsg
