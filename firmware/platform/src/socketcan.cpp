#include "ergolift/platform/socketcan.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ergolift::platform {
namespace {

static_assert(can::error_class::bus_off == CAN_ERR_BUSOFF);
static_assert(can::error_class::restarted == CAN_ERR_RESTARTED);
static_assert(can::error_class::controller == CAN_ERR_CRTL);
static_assert(can::controller_error::rx_passive == CAN_ERR_CRTL_RX_PASSIVE);
static_assert(can::controller_error::tx_passive == CAN_ERR_CRTL_TX_PASSIVE);
static_assert(can::controller_error::active == CAN_ERR_CRTL_ACTIVE);

std::string errno_text(const char* call) { return std::string(call) + ": " + std::strerror(errno); }

}  // namespace

bool SocketCanTransport::available(std::string& reason) {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    reason = "SocketCAN unavailable: socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: " +
             std::string(std::strerror(errno));
    return false;
  }
  ::close(fd);
  return true;
}

std::unique_ptr<SocketCanTransport> SocketCanTransport::open(
    const std::vector<SocketCanChannel>& channels, std::string& error) {
  std::unique_ptr<SocketCanTransport> t(new SocketCanTransport());
  for (const auto& c : channels) {
    const std::string where = "socketcan " + c.interface + ": ";
    const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
      error = where + errno_text("socket(PF_CAN, SOCK_RAW, CAN_RAW)");
      return nullptr;
    }
    t->sockets_.push_back({fd, c.kind});
    if (c.interface.empty() || c.interface.size() >= IFNAMSIZ) {
      error = where + "interface name must have 1 to " + std::to_string(IFNAMSIZ - 1) + " characters";
      return nullptr;
    }
    ifreq request{};
    std::memcpy(request.ifr_name, c.interface.c_str(), c.interface.size() + 1);
    if (::ioctl(fd, SIOCGIFINDEX, &request) != 0) {
      error = where + errno_text("ioctl(SIOCGIFINDEX)");
      return nullptr;
    }
    if (c.kind == can::pdo::BusKind::canfd) {
      const int on = 1;
      if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
        error = where + errno_text("setsockopt(CAN_RAW_FD_FRAMES)");
        return nullptr;
      }
    }
    const can_err_mask_t errors = CAN_ERR_MASK;
    if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) != 0) {
      error = where + errno_text("setsockopt(CAN_RAW_ERR_FILTER)");
      return nullptr;
    }
    const int on = 1;
    if (::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) != 0) {
      error = where + errno_text("setsockopt(SO_TIMESTAMPNS)");
      return nullptr;
    }
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = request.ifr_ifindex;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      error = where + errno_text("bind");
      return nullptr;
    }
  }
  return t;
}

SocketCanTransport::~SocketCanTransport() {
  for (const auto& s : sockets_)
    if (s.fd >= 0) ::close(s.fd);
}

can::TransportStatus SocketCanTransport::send(const can::Frame& frame) noexcept {
  if (frame.bus >= sockets_.size()) return can::TransportStatus::bad_channel;
  const Socket& s = sockets_[frame.bus];
  if (!fits_channel(frame, s.kind) || frame.is_error()) return can::TransportStatus::frame_too_long;
  canfd_frame raw{};
  raw.can_id = frame.id & (frame.is_extended() ? CAN_EFF_MASK : CAN_SFF_MASK);
  if (frame.is_extended()) raw.can_id |= CAN_EFF_FLAG;
  if (frame.is_remote()) raw.can_id |= CAN_RTR_FLAG;
  raw.len = frame.length;
  std::memcpy(raw.data, frame.data.data(), frame.length);
  std::size_t size = CAN_MTU;
  if (frame.is_fd()) {
    size = CANFD_MTU;
    if ((frame.flags & can::frame_flag::bit_rate_switch) != 0) raw.flags |= CANFD_BRS;
    if ((frame.flags & can::frame_flag::error_state) != 0) raw.flags |= CANFD_ESI;
  }
  const ssize_t n = ::write(s.fd, &raw, size);
  if (n == static_cast<ssize_t>(size)) return can::TransportStatus::ok;
  last_errno_ = errno;
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)
    return can::TransportStatus::would_block;
  return can::TransportStatus::io_error;
}

can::TransportStatus SocketCanTransport::receive(can::Frame& frame) noexcept {
  const std::size_t count = sockets_.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t channel = (next_ + k) % count;
    canfd_frame raw{};
    iovec io{&raw, sizeof raw};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    msghdr message{};
    message.msg_iov = &io;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(sockets_[channel].fd, &message, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) continue;
      last_errno_ = errno;
      return can::TransportStatus::io_error;
    }
    if (n != static_cast<ssize_t>(CAN_MTU) && n != static_cast<ssize_t>(CANFD_MTU)) continue;
    frame = can::Frame{};
    frame.bus = static_cast<std::uint8_t>(channel);
    if ((raw.can_id & CAN_ERR_FLAG) != 0) {
      frame.flags |= can::frame_flag::error;
      frame.id = raw.can_id & CAN_ERR_MASK;
    } else if ((raw.can_id & CAN_EFF_FLAG) != 0) {
      frame.flags |= can::frame_flag::extended;
      frame.id = raw.can_id & CAN_EFF_MASK;
    } else {
      frame.id = raw.can_id & CAN_SFF_MASK;
    }
    if ((raw.can_id & CAN_RTR_FLAG) != 0) frame.flags |= can::frame_flag::remote;
    if (n == static_cast<ssize_t>(CANFD_MTU)) {
      frame.flags |= can::frame_flag::fd;
      if ((raw.flags & CANFD_BRS) != 0) frame.flags |= can::frame_flag::bit_rate_switch;
      if ((raw.flags & CANFD_ESI) != 0) frame.flags |= can::frame_flag::error_state;
    }
    frame.length = raw.len > (frame.is_fd() ? CANFD_MAX_DLEN : CAN_MAX_DLEN)
                       ? static_cast<std::uint8_t>(frame.is_fd() ? CANFD_MAX_DLEN : CAN_MAX_DLEN)
                       : raw.len;
    std::memcpy(frame.data.data(), raw.data, frame.length);
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec ts{};
        std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
        frame.timestamp_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
      }
    }
    next_ = (channel + 1) % count;
    return can::TransportStatus::ok;
  }
  return can::TransportStatus::empty;
}

}  // namespace ergolift::platform
