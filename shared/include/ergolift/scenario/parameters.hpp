#pragma once
// The controller's and the planner's parameters: the scenario's `parameters:` section, and
// the parameters file that the robot computer reads at start (the same keys, at the top
// level), so that an operator changes gains, weights and limits without rebuilding.
// Every key has its default in scenario/defaults.hpp; unknown keys, wrong counts and
// values that are not finite numbers are one-line errors naming the file and the key.
#include <map>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace ergolift::scenario {

// Parameter name -> values.
using ParameterSet = std::map<std::string, std::vector<double>>;

// Every parameter at its default.
const ParameterSet& default_parameters();

// `parameters` with the keys of the YAML map `node` (of file `path`) set, each checked.
void read_parameters(const YAML::Node& node, const std::string& path, const std::string& field,
                     ParameterSet& parameters);

// `base` with the keys of the parameters file at `path` set: a YAML map of parameter
// names, nothing else. Throws InputError.
ParameterSet read_parameters_file(const std::string& path, const ParameterSet& base);

}  // namespace ergolift::scenario
