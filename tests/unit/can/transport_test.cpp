// The transports: in-memory bus, UDP tunnel on loopback, SocketCAN (skipped where the
// kernel has no PF_CAN).
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/memory_bus.hpp"
#include "ergolift/platform/socketcan.hpp"
#include "ergolift/platform/udp_tunnel.hpp"
#include "ergolift/sim/simulated_drive.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using can::pdo::BusKind;

can::Frame make_frame(std::uint8_t bus, std::uint32_t id, std::uint8_t length, bool fd = false) {
  can::Frame f;
  f.bus = bus;
  f.id = id;
  f.length = length;
  if (fd) f.flags = can::frame_flag::fd | can::frame_flag::bit_rate_switch;
  for (std::uint8_t i = 0; i < length; ++i) f.data[i] = static_cast<std::uint8_t>(id + i);
  return f;
}

TEST(MemoryBus, BroadcastsToEveryOtherEndpointOfTheChannel) {
  platform::MemoryBus bus({BusKind::can, BusKind::canfd});
  auto& a = bus.attach(4);
  auto& b = bus.attach(4);
  auto& c = bus.attach(4);
  EXPECT_EQ(a.send(make_frame(0, 0x181, 8)), can::TransportStatus::ok);
  can::Frame f;
  EXPECT_EQ(a.receive(f), can::TransportStatus::empty);  // not back to the sender
  ASSERT_EQ(b.receive(f), can::TransportStatus::ok);
  EXPECT_EQ(f.id, 0x181u);
  ASSERT_EQ(c.receive(f), can::TransportStatus::ok);
  EXPECT_EQ(f.bus, 0);
  // CAN FD frames only on the CAN FD channel; no such channel 2.
  EXPECT_EQ(a.send(make_frame(0, 0x181, 16, true)), can::TransportStatus::frame_too_long);
  EXPECT_EQ(a.send(make_frame(1, 0x181, 16, true)), can::TransportStatus::ok);
  EXPECT_EQ(a.send(make_frame(1, 0x181, 13, true)), can::TransportStatus::frame_too_long);
  EXPECT_EQ(a.send(make_frame(2, 0x181, 1)), can::TransportStatus::bad_channel);
  // A full receiver loses frames and counts them; the others still get them.
  for (int i = 0; i < 6; ++i) a.send(make_frame(0, 0x100 + i, 1));
  EXPECT_EQ(b.pending(), 4u);
  EXPECT_EQ(b.overruns(), 3u);  // 1 FD + 6 classic into 4 places
  ASSERT_EQ(b.receive(f), can::TransportStatus::ok);
  EXPECT_TRUE(f.is_fd());
  while (c.receive(f) == can::TransportStatus::ok) {
  }
  bus.set_time(42);
  a.send(make_frame(0, 0x1, 0));
  ASSERT_EQ(c.receive(f), can::TransportStatus::ok);
  EXPECT_EQ(f.timestamp_ns, 42);
}

TEST(MemoryBus, SendAndReceiveAllocateNothing) {
  platform::MemoryBus bus({BusKind::canfd});
  auto& a = bus.attach(64);
  auto& b = bus.attach(64);
  test::HeapCounter counter;
  can::Frame f;
  for (int i = 0; i < 10000; ++i) {
    a.send(make_frame(0, 0x181, 16, true));
    b.receive(f);
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

TEST(UdpTunnel, CarriesClassicAndFdFramesBetweenTwoEndpointsOnLoopback) {
  std::string error;
  platform::UdpTunnelSettings s;
  s.channels = {BusKind::can, BusKind::canfd};
  auto rt = platform::UdpTunnel::open(s, error);
  ASSERT_TRUE(rt) << error;
  auto sim = platform::UdpTunnel::open(s, error);
  ASSERT_TRUE(sim) << error;
  rt->set_peer_port(sim->local_port());
  sim->set_peer_port(rt->local_port());
  ASSERT_NE(rt->local_port(), 0);

  std::vector<can::Frame> sent;
  for (int i = 0; i < 50; ++i) {
    can::Frame f = make_frame(static_cast<std::uint8_t>(i % 2), 0x180 + i,
                              i % 2 ? 16 : static_cast<std::uint8_t>(i % 9), i % 2 == 1);
    f.timestamp_ns = 1000 + i;
    ASSERT_EQ(rt->send(f), can::TransportStatus::ok) << i;
    sent.push_back(f);
  }
  EXPECT_EQ(rt->send(make_frame(0, 0x181, 16, true)), can::TransportStatus::frame_too_long);
  std::vector<can::Frame> received;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (received.size() < sent.size() && std::chrono::steady_clock::now() < deadline) {
    can::Frame f;
    const auto status = sim->receive(f);
    if (status == can::TransportStatus::ok) received.push_back(f);
    else std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_EQ(received.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_TRUE(can::same_content(received[i], sent[i])) << i;
    EXPECT_EQ(received[i].bus, sent[i].bus);
    EXPECT_GT(received[i].timestamp_ns, 1'000'000'000'000'000'000);  // receiver's clock
  }
  // And back.
  ASSERT_EQ(sim->send(make_frame(1, 0x200, 32, true)), can::TransportStatus::ok);
  can::Frame back;
  while (rt->receive(back) != can::TransportStatus::ok &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  EXPECT_EQ(back.length, 32);
}

TEST(UdpTunnel, MalformedDatagramsAreCountedAndSkipped) {
  std::string error;
  platform::UdpTunnelSettings s;
  s.channels = {BusKind::can};
  auto t = platform::UdpTunnel::open(s, error);
  ASSERT_TRUE(t) << error;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(t->local_port());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const char junk[] = "not a frame";
  ::sendto(fd, junk, sizeof junk, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  std::uint8_t good[platform::UdpTunnel::kHeaderBytes + 64];
  can::Frame wrong_channel = make_frame(3, 0x181, 2);
  std::size_t n = platform::UdpTunnel::encode(wrong_channel, good);
  ::sendto(fd, good, n, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  n = platform::UdpTunnel::encode(make_frame(0, 0x181, 2), good);
  ::sendto(fd, good, n - 1, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);  // truncated
  ::sendto(fd, good, n, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  ::close(fd);
  can::Frame f;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (t->receive(f) != can::TransportStatus::ok && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_EQ(t->malformed(), 3u);
}

TEST(UdpTunnel, OpenReportsBadSettingsInOneLine) {
  std::string error;
  platform::UdpTunnelSettings s;
  s.channels = {BusKind::can};
  s.address = "localhost-ish";
  EXPECT_FALSE(platform::UdpTunnel::open(s, error));
  EXPECT_NE(error.find("localhost-ish"), std::string::npos);
  s.address = "127.0.0.1";
  s.channels.clear();
  EXPECT_FALSE(platform::UdpTunnel::open(s, error));
  EXPECT_NE(error.find("channels"), std::string::npos);
}

// The way ergolift-rt and ergolift sim will meet across processes: a master on one tunnel
// end, simulated drives on the other, the enable sequence and torque through UDP.
TEST(UdpTunnel, MasterEnablesSimulatedDrivesThroughTheTunnel) {
  const auto r = platform::parse_drives_config(R"(
drives:
  buses:
    - {name: arm, interface: can0, kind: can}
    - {name: leg, interface: can1, kind: canfd, data_bitrate: 5000000}
  joints:
    elbow: {bus: arm, node: 3, counts_per_revolution: 4096, gear_ratio: 50, rated_torque: 0.2}
    knee: {bus: leg, node: 4, counts_per_revolution: 4096, gear_ratio: 50, rated_torque: 0.2}
    hip: {bus: leg, node: 5, counts_per_revolution: 4096, gear_ratio: 50, rated_torque: 0.2}
)", "udp.yaml");
  ASSERT_TRUE(r.ok) << r.error;
  std::string error;
  platform::UdpTunnelSettings s;
  s.channels = {BusKind::can, BusKind::canfd};
  auto rt = platform::UdpTunnel::open(s, error);
  ASSERT_TRUE(rt) << error;
  auto sim_end = platform::UdpTunnel::open(s, error);
  ASSERT_TRUE(sim_end) << error;
  rt->set_peer_port(sim_end->local_port());
  sim_end->set_peer_port(rt->local_port());

  can::DriveMaster<8, 2> master;
  can::MasterConfig<8, 2> mc;
  ASSERT_TRUE(platform::make_master_config(r.config, mc, error)) << error;
  ASSERT_EQ(master.configure(mc), can::ConfigStatus::ok);
  sim::SimulatedDriveGroup drives;
  std::uint8_t slot[2] = {0, 0};
  for (const auto& j : r.config.joints) {
    sim::SimulatedDriveSettings d;
    d.node = j.node;
    d.bus = static_cast<std::uint8_t>(j.bus);
    d.kind = r.config.buses[j.bus].kind;
    d.packed_commands = r.config.buses[j.bus].pack_commands;
    d.packed_slot = slot[j.bus]++;
    d.scaling = j.scaling;
    drives.add(d);
  }
  std::vector<can::Frame> out;
  std::int64_t now = 1'000'000'000;
  drives.power_on(now, out);
  master.request_enable();
  can::DriveMaster<8, 2>::BusFrames frames;
  int cycle = 0;
  for (; cycle < 500 && !master.all_enabled(); ++cycle) {
    now += 1'000'000;
    for (const auto& f : out) sim_end->send(f);
    out.clear();
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    can::Frame f;
    while (rt->receive(f) == can::TransportStatus::ok) master.receive(f);
    master.update(now);
    master.set_torque(1, 2.0);
    for (std::uint8_t b = 0; b < 2; ++b) {
      master.emit(b, frames);
      for (can::Frame g : frames) {
        g.bus = b;
        EXPECT_EQ(rt->send(g), can::TransportStatus::ok);
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    while (sim_end->receive(f) == can::TransportStatus::ok) drives.on_frame(f, now, out);
  }
  ASSERT_TRUE(master.all_enabled()) << "after " << cycle << " cycles";
  for (int i = 0; i < 3; ++i) {  // the torque reaches the drive on the following SYNCs
    for (const auto& f : out) sim_end->send(f);
    out.clear();
    for (std::uint8_t b = 0; b < 2; ++b) {
      master.emit(b, frames);
      for (can::Frame g : frames) {
        g.bus = b;
        rt->send(g);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    can::Frame f;
    while (sim_end->receive(f) == can::TransportStatus::ok) drives.on_frame(f, now, out);
  }
  EXPECT_NEAR(drives.drives()[1].commanded_torque(), 2.0,
              r.config.joints[1].scaling.joint_newton_metres_per_permille());
  EXPECT_EQ(rt->malformed() + sim_end->malformed(), 0u);
}

// A real SocketCAN socket: runs where socket(PF_CAN) works and a CAN interface exists.
TEST(SocketCan, OpensTheInterfaceWhereTheKernelHasSocketCan) {
  std::string reason;
  if (!platform::SocketCanTransport::available(reason)) GTEST_SKIP() << reason;
  const char* interface = std::getenv("ERGOLIFT_TEST_CAN_INTERFACE");
  const std::string name = interface != nullptr ? interface : "vcan0";
  std::string error;
  auto t = platform::SocketCanTransport::open({{name, BusKind::canfd}}, error);
  if (!t) GTEST_SKIP() << "SocketCAN works but " << error
                       << " (set ERGOLIFT_TEST_CAN_INTERFACE or create vcan0)";
  auto u = platform::SocketCanTransport::open({{name, BusKind::canfd}}, error);
  ASSERT_TRUE(u) << error;
  ASSERT_EQ(t->send(make_frame(0, 0x181, 16, true)), can::TransportStatus::ok);
  ASSERT_EQ(t->send(make_frame(0, 0x182, 8)), can::TransportStatus::ok);
  can::Frame f;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (u->receive(f) != can::TransportStatus::ok && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_TRUE(f.is_fd());
  EXPECT_GT(f.timestamp_ns, 0);
}

TEST(SocketCan, OpenFailsWithTheInterfaceNamedWhenUnavailable) {
  std::string error;
  auto t = platform::SocketCanTransport::open({{"nosuchcan7", BusKind::can}}, error);
  EXPECT_FALSE(t);
  EXPECT_NE(error.find("nosuchcan7"), std::string::npos) << error;
}

}  // namespace

namespace {

TEST(UdpPorts, ParsesTheCommandLinesFormAndRejectsTheRest) {
  std::uint16_t local = 0, peer = 0;
  EXPECT_TRUE(ergolift::platform::parse_udp_ports("udp:47001:47002", local, peer));
  EXPECT_EQ(local, 47001);
  EXPECT_EQ(peer, 47002);
  for (const char* bad : {"udp:47001", "udp::47002", "udp:0:1", "udp:1:65536", "udp:-1:2", "udp:1:2x",
                          "tcp:1:2", "udp:1:+2", ""})
    EXPECT_FALSE(ergolift::platform::parse_udp_ports(bad, local, peer)) << bad;
}

}  // namespace
