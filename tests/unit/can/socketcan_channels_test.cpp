// socketcan_channels: `--can socketcan[:LIST]` to one interface per scenario bus, in the
// scenario's order; every bad list is one line naming the item.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ergolift/platform/socketcan_channels.hpp"

namespace {

using namespace ergolift;
using can::pdo::BusKind;

std::vector<platform::BusConfig> two_buses() {
  platform::BusConfig arm, leg;
  arm.name = "arm";
  arm.interface = "can0";
  arm.kind = BusKind::can;
  leg.name = "leg";
  leg.interface = "can1";
  leg.kind = BusKind::canfd;
  return {arm, leg};
}

std::vector<std::string> interfaces(const std::string& spec) {
  std::vector<platform::SocketCanChannel> channels;
  std::string error;
  EXPECT_TRUE(platform::socketcan_channels(spec, two_buses(), channels, error)) << error;
  std::vector<std::string> out;
  for (const auto& c : channels) out.push_back(c.interface);
  return out;
}

std::string error_of(const std::string& spec) {
  std::vector<platform::SocketCanChannel> channels;
  std::string error;
  EXPECT_FALSE(platform::socketcan_channels(spec, two_buses(), channels, error)) << spec;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  return error;
}

TEST(SocketCanChannels, TheScenariosInterfacesAListInBusOrderOrAMapByName) {
  EXPECT_EQ(interfaces("socketcan"), (std::vector<std::string>{"can0", "can1"}));
  EXPECT_EQ(interfaces("socketcan:vcan4,vcan5"), (std::vector<std::string>{"vcan4", "vcan5"}));
  EXPECT_EQ(interfaces("socketcan:leg=can7,arm=can6"), (std::vector<std::string>{"can6", "can7"}));
  std::vector<platform::SocketCanChannel> channels;
  std::string error;
  ASSERT_TRUE(platform::socketcan_channels("socketcan", two_buses(), channels, error));
  EXPECT_EQ(channels[0].kind, BusKind::can);  // each bus keeps its kind
  EXPECT_EQ(channels[1].kind, BusKind::canfd);
}

TEST(SocketCanChannels, BadListsAreOneLineNamingTheItem) {
  EXPECT_NE(error_of("socketcan:can0").find("1 interfaces for the scenario's 2 buses"), std::string::npos);
  EXPECT_NE(error_of("socketcan:can0,can1,can2").find("3 interfaces"), std::string::npos);
  EXPECT_NE(error_of("socketcan:arm=can0,wrist=can1").find("no bus named 'wrist'"), std::string::npos);
  EXPECT_NE(error_of("socketcan:arm=can0,arm=can1").find("bus 'arm' given twice"), std::string::npos);
  EXPECT_NE(error_of("socketcan:arm=can0").find("bus 'leg' has no interface"), std::string::npos);
  EXPECT_NE(error_of("socketcan:arm=can0,can1").find("use BUS=IFACE for every bus or for none"), std::string::npos);
  EXPECT_NE(error_of("socketcan:can0,can0").find("interface 'can0' carries two buses"), std::string::npos);
  EXPECT_NE(error_of("socketcan:can0,").find("'' is not an interface name"), std::string::npos);
  EXPECT_NE(error_of("socketcan:can0,averyveryverylongname").find("is not an interface name"), std::string::npos);
  EXPECT_NE(error_of("socketcanx").find("expected socketcan"), std::string::npos);
}

}  // namespace
