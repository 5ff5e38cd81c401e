#include "ergolift/platform/socketcan_channels.hpp"

#include <net/if.h>

namespace ergolift::platform {
namespace {

std::vector<std::string_view> split(std::string_view list) {
  std::vector<std::string_view> items;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= list.size(); ++i) {
    if (i == list.size() || list[i] == ',') {
      items.push_back(list.substr(start, i - start));
      start = i + 1;
    }
  }
  return items;
}

bool valid_interface(std::string_view name) { return !name.empty() && name.size() < IFNAMSIZ; }

}  // namespace

bool socketcan_channels(std::string_view spec, const std::vector<BusConfig>& buses,
                        std::vector<SocketCanChannel>& channels, std::string& error) {
  channels.clear();
  const std::string where = "--can " + std::string(spec) + ": ";
  if (spec.rfind("socketcan", 0) != 0 || (spec.size() > 9 && spec[9] != ':')) {
    error = where + "expected socketcan, socketcan:IFACE,... or socketcan:BUS=IFACE,...";
    return false;
  }
  for (const BusConfig& b : buses) channels.push_back({b.interface, b.kind});
  if (spec.size() <= 10) return true;  // the scenario's interfaces
  const std::vector<std::string_view> items = split(spec.substr(10));
  const bool by_name = items.front().find('=') != std::string_view::npos;
  if (!by_name && items.size() != buses.size()) {
    error = where + std::to_string(items.size()) + " interfaces for the scenario's " +
            std::to_string(buses.size()) + " buses";
    return false;
  }
  std::vector<bool> named(buses.size(), false);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::size_t eq = items[i].find('=');
    if ((eq != std::string_view::npos) != by_name) {
      error = where + "'" + std::string(items[i]) + "': use BUS=IFACE for every bus or for none";
      return false;
    }
    std::size_t bus = i;
    std::string_view iface = items[i];
    if (by_name) {
      const std::string_view name = items[i].substr(0, eq);
      iface = items[i].substr(eq + 1);
      bus = buses.size();
      for (std::size_t b = 0; b < buses.size(); ++b)
        if (buses[b].name == name) bus = b;
      if (bus == buses.size()) {
        error = where + "no bus named '" + std::string(name) + "' in the scenario";
        return false;
      }
      if (named[bus]) {
        error = where + "bus '" + std::string(name) + "' given twice";
        return false;
      }
      named[bus] = true;
    }
    if (!valid_interface(iface)) {
      error = where + "'" + std::string(iface) + "' is not an interface name (1 to " + std::to_string(IFNAMSIZ - 1) +
              " characters)";
      return false;
    }
    channels[bus].interface = std::string(iface);
  }
  for (std::size_t b = 0; b < buses.size(); ++b)
    if (by_name && !named[b]) {
      error = where + "bus '" + buses[b].name + "' has no interface";
      return false;
    }
  for (std::size_t a = 0; a < channels.size(); ++a)
    for (std::size_t b = a + 1; b < channels.size(); ++b)
      if (channels[a].interface == channels[b].interface) {
        error = where + "interface '" + channels[a].interface + "' carries two buses";
        return false;
      }
  return true;
}

}  // namespace ergolift::platform
