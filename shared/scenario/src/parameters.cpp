#include "ergolift/scenario/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include "ergolift/input_error.hpp"
#include "ergolift/scenario/defaults.hpp"
#include "ergolift/yaml/field_reader.hpp"

namespace ergolift::scenario {

const ParameterSet& default_parameters() {
  static const ParameterSet parameters = [] {
    ParameterSet p;
    for (const auto& d : defaults::parameters)
      p.emplace(std::string(d.name), std::vector<double>(d.values, d.values + d.size));
    return p;
  }();
  return parameters;
}

namespace {

bool takes_any_size(const std::string& key) {
  for (const auto& d : defaults::parameters)
    if (d.name == key) return d.any_size;
  return false;
}

}  // namespace

void read_parameters(const YAML::Node& node, const std::string& path, const std::string& field,
                     ParameterSet& parameters) {
  const yaml::FieldReader<InputError> r(path);
  const std::string map_field = field.empty() ? "(top level)" : field;
  if (!node.IsMap()) r.fail(node, map_field, "expected a map");
  for (const auto& kv : node) {
    const std::string key = r.key(kv.first, map_field);
    const auto it = parameters.find(key);
    if (it == parameters.end()) r.fail(kv.first, map_field, "unknown key '" + key + "'");
    const std::string key_field = field.empty() ? key : field + "." + key;
    std::vector<double> value = r.numbers(kv.second, key_field);
    if (!takes_any_size(key) && value.size() != it->second.size())
      r.fail(kv.second, key_field,
             "expected " + std::to_string(it->second.size()) + " values, got " +
                 std::to_string(value.size()));
    it->second = std::move(value);
  }
}

ParameterSet read_parameters_file(const std::string& path, const ParameterSet& base) {
  const yaml::FieldReader<InputError> r(path);
  const YAML::Node root = r.load("parameters file");
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map of parameter names");
  ParameterSet parameters = base;
  read_parameters(root, path, "", parameters);
  return parameters;
}

}  // namespace ergolift::scenario
