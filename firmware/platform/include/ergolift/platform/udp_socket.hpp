#pragma once
// A non-blocking UDP socket bound to a local port and sending to one peer: the carrier of
// the UDP tunnel's CAN frames and of the lockstep messages between `ergolift sim` and
// `ergolift-rt` (firmware/rt). Opening is setup (it allocates and reports errors as text);
// send, receive and wait never allocate and never throw.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace ergolift::platform {

// "udp:LOCAL_PORT:PEER_PORT" (the command lines' form) -> the two ports; false when the
// text is not of that form or a port is not 1 to 65535.
bool parse_udp_ports(const std::string& text, std::uint16_t& local, std::uint16_t& peer);

class UdpSocket {
 public:
  // nullptr and a one-line `error` when the address is not IPv4 or the port cannot be bound.
  // `local_port` 0: the OS chooses (see local_port()).
  static std::unique_ptr<UdpSocket> open(const std::string& address, std::uint16_t local_port,
                                         std::uint16_t peer_port, std::string& error);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  enum class Result : std::uint8_t { ok, empty, would_block, io_error };
  // One datagram to the peer.
  Result send(const void* data, std::size_t size) noexcept;
  // The next datagram from the peer into `data` (`size` set to its length; longer ones are
  // truncated and then reported with their true length, so that callers can reject them).
  // Datagrams from any other address or port are dropped and counted (foreign()): only the
  // configured peer reaches the loop. With peer port 0 (not yet known) every sender does.
  Result receive(void* data, std::size_t capacity, std::size_t& size) noexcept;
  // Waits until a datagram is waiting or `timeout_ms` passed; true when one is waiting.
  bool wait_readable(int timeout_ms) noexcept;

  [[nodiscard]] std::uint16_t local_port() const noexcept { return local_port_; }
  void set_peer_port(std::uint16_t port) noexcept { peer_port_ = port; }
  [[nodiscard]] int last_errno() const noexcept { return last_errno_; }
  [[nodiscard]] std::uint64_t foreign() const noexcept { return foreign_; }

 private:
  UdpSocket() = default;
  int fd_ = -1;
  std::uint32_t peer_address_ = 0;  // network order
  std::uint16_t peer_port_ = 0;
  std::uint16_t local_port_ = 0;
  int last_errno_ = 0;
  std::uint64_t foreign_ = 0;
};

}  // namespace ergolift::platform
