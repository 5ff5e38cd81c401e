#pragma once
// Reading fields of a YAML file so that every error is one line naming the file, the line,
// the field and the value: "<file>:<line>: <field>: <message>". Each parser derives its
// reader from FieldReader<Error> and adds its own field types; fail() throws Error{message}.
#include <yaml-cpp/yaml.h>

#include "ergolift/printable.hpp"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ergolift::yaml {

template <class Error>
class FieldReader {
 public:
  explicit FieldReader(std::string path) : path_(std::move(path)) {}

  [[nodiscard]] const std::string& path() const { return path_; }

  // The file at path() as YAML, or one line: "<file>: cannot open the <what>" or
  // "<file>:<line>: malformed YAML: <reason>".
  [[nodiscard]] YAML::Node load(const std::string& what) const {
    if (!std::filesystem::is_regular_file(path_)) throw Error{path_ + ": cannot open the " + what};
    YAML::Node root;
    try {
      root = YAML::LoadFile(path_);
    } catch (const YAML::Exception& e) {
      std::ostringstream out;
      out << path_ << ":" << e.mark.line + 1 << ": malformed YAML: " << printable(e.msg);
      throw Error{out.str()};
    }
    reject_duplicate_keys(root);
    return root;
  }
  [[nodiscard]] int line(const YAML::Node& node) const { return node.Mark().line + 1; }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    std::ostringstream out;
    out << path_;
    if (node.IsDefined() && node.Mark().line >= 0) out << ":" << node.Mark().line + 1;
    // The field and the message hold the file's own text (keys, values): one line whatever it is.
    out << ": " << printable(field, 200) << ": " << printable(message, 400);
    throw Error{out.str()};
  }

  // A map's key as text; a key that is itself a list or a map is refused.
  [[nodiscard]] std::string key(const YAML::Node& k, const std::string& field) const {
    if (!k.IsScalar()) fail(k, field, "a key must be a plain name, not a list or a map");
    return k.Scalar();
  }

  // Rejects every key of a map that is not in `allowed`.
  void only_keys(const YAML::Node& node, const std::string& field,
                 std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) fail(node, field, "expected a map");
    for (const auto& kv : node) {
      const std::string key = this->key(kv.first, field);
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) fail(kv.first, field, "unknown key '" + key + "'");
    }
  }

  [[nodiscard]] YAML::Node required(const YAML::Node& node, const std::string& field,
                                    const char* key) const {
    YAML::Node child = node[key];
    if (!child.IsDefined() || child.IsNull())
      fail(node, field, std::string("missing required key '") + key + "'");
    return child;
  }

  // A non-empty scalar.
  [[nodiscard]] std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, field, "expected a non-empty string");
    return node.Scalar();
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& field) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
      fail(node, field, "expected a finite number, got '" +
                            (node.IsScalar() ? node.Scalar() : std::string("(not a scalar)")) + "'");
    return value;
  }

  [[nodiscard]] bool boolean(const YAML::Node& node, const std::string& field) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
      fail(node, field, "expected true or false, got '" +
                            (node.IsScalar() ? node.Scalar() : std::string("(not a scalar)")) + "'");
    return value;
  }

  // A number or a list of numbers.
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& node, const std::string& field) const {
    std::vector<double> values;
    if (node.IsScalar()) {
      values.push_back(number(node, field));
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i)
        values.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
    } else {
      fail(node, field, "expected a number or a list of numbers");
    }
    return values;
  }

 private:
  // yaml-cpp keeps both entries of a key written twice and answers lookups with one of them:
  // the other value would be ignored without a word.
  void reject_duplicate_keys(const YAML::Node& node) const {
    if (node.IsSequence())
      for (const auto& item : node) reject_duplicate_keys(item);
    if (!node.IsMap()) return;
    std::vector<std::pair<std::string, int>> seen;
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) {
        for (const auto& [name, line] : seen)
          if (name == kv.first.Scalar())
            fail(kv.first, name, "duplicate key (first at line " + std::to_string(line) + ")");
        seen.emplace_back(kv.first.Scalar(), this->line(kv.first));
      }
      reject_duplicate_keys(kv.second);
    }
  }

  std::string path_;
};

}  // namespace ergolift::yaml
