#include "ergolift/codegen/urdf_text_check.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

#include "ergolift/input_error.hpp"
#include "ergolift/printable.hpp"

namespace ergolift::codegen {
namespace {

struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;  // numbers in the value
};

// The URDF specification's numeric attributes (wiki.ros.org/urdf/XML), with their counts.
constexpr NumericAttribute kNumeric[] = {
    {"origin", "xyz", 3},          {"origin", "rpy", 3},
    {"mass", "value", 1},          {"inertia", "ixx", 1},
    {"inertia", "ixy", 1},         {"inertia", "ixz", 1},
    {"inertia", "iyy", 1},         {"inertia", "iyz", 1},
    {"inertia", "izz", 1},         {"axis", "xyz", 3},
    {"limit", "lower", 1},         {"limit", "upper", 1},
    {"limit", "effort", 1},        {"limit", "velocity", 1},
    {"dynamics", "damping", 1},    {"dynamics", "friction", 1},
    {"safety_controller", "soft_lower_limit", 1},
    {"safety_controller", "soft_upper_limit", 1},
    {"safety_controller", "k_position", 1},
    {"safety_controller", "k_velocity", 1},
    {"calibration", "rising", 1},  {"calibration", "falling", 1},
    {"mimic", "multiplier", 1},    {"mimic", "offset", 1},
    {"box", "size", 3},            {"cylinder", "radius", 1},
    {"cylinder", "length", 1},     {"sphere", "radius", 1},
    {"mesh", "scale", 3},          {"color", "rgba", 4},
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Why `value` is not `count` finite decimal numbers, or "" when it is.
std::string numbers_problem(std::string_view value, int count) {
  int found = 0;
  std::size_t i = 0;
  while (true) {
    while (i < value.size() && is_space(value[i])) ++i;
    if (i == value.size()) break;
    std::size_t end = i;
    while (end < value.size() && !is_space(value[end])) ++end;
    std::string_view token = value.substr(i, end - i);
    const std::string_view unsigned_token = token.front() == '+' ? token.substr(1) : token;
    double x = 0.0;
    const auto [ptr, ec] = std::from_chars(unsigned_token.data(),
                                           unsigned_token.data() + unsigned_token.size(), x);
    // from_chars also takes "inf" and "nan", never a "0x" prefix or a decimal comma.
    if (ec == std::errc::result_out_of_range) return "'" + std::string(token) + "' is out of range";
    if (unsigned_token.empty() || ec != std::errc() ||
        ptr != unsigned_token.data() + unsigned_token.size())
      return "'" + std::string(token) + "' is not a number";
    if (!std::isfinite(x)) return "'" + std::string(token) + "' is not finite";
    ++found;
    i = end;
  }
  if (found != count)
    return "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") +
           ", found " + std::to_string(found);
  return "";
}

// The nearest enclosing link or joint, for the message.
std::string owner(const tinyxml2::XMLElement* e) {
  for (; e; e = e->Parent() ? e->Parent()->ToElement() : nullptr) {
    const char* tag = e->Name();
    if ((std::strcmp(tag, "link") == 0 || std::strcmp(tag, "joint") == 0 ||
         std::strcmp(tag, "material") == 0) &&
        e->Attribute("name"))
      return std::string(" in ") + tag + " '" + e->Attribute("name") + "'";
  }
  return "";
}

// The attributes that hold names: of the element itself, and of the links a joint connects.
constexpr const char* kNameAttributes[] = {"name", "link"};

void check_names(const std::string& path, const tinyxml2::XMLElement* e) {
  for (const char* attribute : kNameAttributes) {
    const char* value = e->Attribute(attribute);
    if (!value) continue;
    for (const char* c = value; *c; ++c)
      if (static_cast<unsigned char>(*c) <= 0x20 || *c == 0x7F)
        throw InputError(path + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + " " + attribute +
                         "=\"" + printable(value) + "\">: a name holds white space or a control character");
  }
}

void check_element(const std::string& path, const tinyxml2::XMLElement* e) {
  check_names(path, e);
  for (const auto& n : kNumeric) {
    if (std::strcmp(e->Name(), n.element) != 0) continue;
    const char* value = e->Attribute(n.attribute);
    if (!value) continue;  // urdfdom applies the specification's defaults
    const std::string why = numbers_problem(value, n.count);
    if (!why.empty())
      throw InputError(path + ":" + std::to_string(e->GetLineNum()) + ": <" + n.element + " " +
                       n.attribute + "=\"" + printable(value) + "\">" + owner(e) + ": " + printable(why));
  }
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) check_element(path, c);
}

}  // namespace

void check_urdf_text(const std::string& path, const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": not a valid URDF: not well-formed XML (" +
                     doc.ErrorName() + ")");
  if (const tinyxml2::XMLElement* root = doc.RootElement()) check_element(path, root);
}

}  // namespace ergolift::codegen
