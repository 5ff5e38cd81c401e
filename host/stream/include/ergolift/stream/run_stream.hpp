#pragma once
// `ergolift stream`: estimate the person's state from a recording, an MVNX file or a
// synthetic motion, and publish it over DDS (see human_state_publisher.hpp).
//
//   ergolift stream --input FILE|mvnx:FILE|synthetic [--rate HZ] [--count N]
//                   [--duration S] [--wait-readers N] [--wait-timeout S] [--loop-only] [--quiet]
//
//   --input         an ergolift recording (host/perception/README.md), an Xsens MVNX file
//                   (mvnx:FILE), or a synthetic motion of the paper's human model
//   --rate HZ       publish at this rate (default: the input's own timing; synthetic: 100)
//   --count N       stop after N published samples (default: the whole input)
//   --duration S    length of the synthetic motion (default 10 s)
//   --wait-readers N   wait for N readers of rt/ergolift/human_state before publishing
//   --wait-timeout S   how long to wait for them (default 10 s; exit 1 if they do not come)
//   --loop-only     publish only the loop topic, not the ROS 2 topics
//   --quiet         no summary on stderr
// Exit status: 0 done, 1 runtime failure (DDS, readers not found), 2 bad input or arguments.
// Errors are one line on stderr naming the file, line or element and the value.
// DDS: loopback only with host/stream/cyclonedds-loopback.xml unless CYCLONEDDS_URI is set.
namespace ergolift::stream {

int run_stream(int argc, char** argv);

}  // namespace ergolift::stream
