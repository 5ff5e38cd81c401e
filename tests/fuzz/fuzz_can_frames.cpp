// The drives' master (firmware/core/can/drive_master.hpp) on any frames a bus can carry:
// each 80 bytes of input are one frame (id, length, flags, bus, time, data) received between
// updates and emits. The master must stay within its joints and never fault on a frame.
#include <cstdlib>
#include <cstring>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "fuzz_input.hpp"

namespace {

using Master = ergolift::can::DriveMaster<32, 8>;

const ergolift::can::MasterConfig<32, 8>& config() {
  static const ergolift::can::MasterConfig<32, 8> c = [] {
    const auto drives = ergolift::platform::load_drives_config(ERGOLIFT_PAPER_SCENARIO);
    if (!drives.ok) std::abort();
    ergolift::can::MasterConfig<32, 8> mc;
    std::string error;
    if (!ergolift::platform::make_master_config(drives.config, mc, error)) std::abort();
    return mc;
  }();
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Master master;
  if (master.configure(config()) != ergolift::can::ConfigStatus::ok) std::abort();
  master.request_enable();
  constexpr std::size_t kFrameBytes = 16 + ergolift::can::kFdMaxLength;
  std::int64_t now = 1'000'000;
  Master::BusFrames out;
  for (std::size_t at = 0; at + kFrameBytes <= size; at += kFrameBytes) {
    ergolift::can::Frame f;
    std::memcpy(&f.id, data + at, 4);
    f.id &= 0x1FFFFFFFu;
    f.length = data[at + 4] % (ergolift::can::kFdMaxLength + 1);
    f.flags = data[at + 5];
    f.bus = data[at + 6] % 8;
    f.timestamp_ns = now;
    std::memcpy(f.data.data(), data + at + 16, ergolift::can::kFdMaxLength);
    master.receive(f);
    now += 250'000;
    master.update(now);
    for (std::uint8_t b = 0; b < master.bus_count(); ++b) master.emit(b, out);
  }
  for (std::size_t j = 0; j < master.joint_count(); ++j) (void)master.joint(j);
  return 0;
}
