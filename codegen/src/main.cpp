// ergolift-codegen SCENARIO -o DIR [--name NAME] [--controller] [--depfile FILE] [--summary]
//
// Reads a scenario and its URDFs, builds the model IR of every agent and writes the
// fixed-size kernels under DIR/ergolift/gen/NAME/. Writes nothing when any input is
// wrong, and rewrites only files whose content changed.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "ergolift/codegen/emitter.hpp"
#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/scenario/atomic_file.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/codegen/summary.hpp"

namespace fs = std::filesystem;
using namespace ergolift::codegen;

namespace {

constexpr const char* kUsage =
    "usage: ergolift-codegen SCENARIO -o DIR [--name NAME] [--controller] [--depfile FILE] "
    "[--summary]";

struct Options {
  std::string scenario, out, name, depfile;
  bool summary = false;
  bool controller = false;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& target) {
      if (i + 1 >= argc) {
        std::cerr << "ergolift-codegen: option " << a << " needs a value\n";
        return false;
      }
      target = argv[++i];
      return true;
    };
    if (a == "-o" || a == "--out") {
      if (!value(o.out)) return false;
    } else if (a == "--name") {
      if (!value(o.name)) return false;
    } else if (a == "--depfile") {
      if (!value(o.depfile)) return false;
    } else if (a == "--controller") {
      o.controller = true;
    } else if (a == "--summary") {
      o.summary = true;
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage << "\n";
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "ergolift-codegen: unknown option '" << a << "'\n";
      return false;
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      std::cerr << "ergolift-codegen: unexpected argument '" << a << "'\n";
      return false;
    }
  }
  if (o.scenario.empty() || o.out.empty()) {
    std::cerr << kUsage << "\n";
    return false;
  }
  return true;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Writes a file whose content changed (so that regeneration rebuilds nothing else), through
// a temporary file and a rename, so a reader never sees half a file.
void write_if_changed(const fs::path& path, const std::string& content) {
  if (fs::exists(path) && read_file(path) == content) return;
  fs::create_directories(path.parent_path());
  std::string error;
  if (!ergolift::write_file_atomically(path.string(), content, error)) throw std::runtime_error(error);
}

std::string escape_make(const std::string& path) {
  std::string s;
  for (char c : path) {
    if (c == ' ' || c == '#') s += '\\';
    if (c == '$') s += '$';
    s += c;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return 2;
  try {
    const ergolift::scenario::Scenario scenario = ergolift::scenario::load_scenario(o.scenario);
    const std::string name = o.name.empty() ? scenario.name : identifier(o.name);
    const std::vector<ModelIR> models = build_scenario_ir(scenario);
    GeneratedFiles files = emit_scenario(scenario, models, name);
    if (o.controller) files.merge(emit_controller(scenario, name));
    for (const auto& [relative, content] : files) write_if_changed(fs::path(o.out) / relative, content);
    if (!o.depfile.empty()) {
      std::string deps = escape_make(
          fs::absolute(fs::path(o.out) / ("ergolift/gen/" + name + "/scenario.hpp")).string()) + ":";
      deps += " " + escape_make(fs::absolute(o.scenario).string());
      for (const auto& a : scenario.agents) deps += " " + escape_make(fs::absolute(a.urdf).string());
      write_if_changed(o.depfile, deps + "\n");
    }
    if (o.summary) {
      print_summary(std::cout, scenario, models);
      std::cout << "  kernels: " << files.size() << " headers in "
                << (fs::path(o.out) / ("ergolift/gen/" + name)).string() << "\n";
    }
  } catch (const ergolift::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
