#pragma once
// Which SocketCAN interface carries which of the scenario's buses, from the robot program's
// command line (`ergolift-rt run --can socketcan[:LIST]`):
//   socketcan                 the interfaces the scenario's drives section names;
//   socketcan:can2,can3       one interface per bus, in the order of the scenario's buses;
//   socketcan:leg=can3,arm=can2   by bus name, every bus once.
#include <string>
#include <string_view>
#include <vector>

#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/socketcan.hpp"

namespace ergolift::platform {

// False and one line naming the bad item.
bool socketcan_channels(std::string_view spec, const std::vector<BusConfig>& buses,
                        std::vector<SocketCanChannel>& channels, std::string& error);

}  // namespace ergolift::platform
