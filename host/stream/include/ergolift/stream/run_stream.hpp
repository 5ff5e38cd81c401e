#pragma once
// `ergolift stream`: estimate the person's state from a recording, an MVNX file or a
// synthetic motion, and publish it over DDS (see human_state_publisher.hpp).
//
//   ergolift stream --input FILE|mvnx:FILE|synthetic [--rate HZ] [--count N]
//                   [--duration S] [--noise] [--seed N] [--dropout START,DURATION]
//                   [--write-recording FILE] [--wait-readers N] [--wait-timeout S] [--loop-only] [--quiet]
//
//   --input         an ergolift recording (host/perception/README.md), an Xsens MVNX file
//                   (mvnx:FILE), or a synthetic motion of the paper's human model
//   --rate HZ       publish at this rate (default: the input's own timing; synthetic: 100)
//   --count N       stop after N published samples (default: the whole input)
//   --duration S    length of the synthetic motion (default 10 s)
//   --noise         synthetic: sensor noise and gyro bias (0.5 deg, 0.02 rad/s, bias 0.01 rad/s,
//                   0.05 m/s^2, 2 N); --seed N its random seed
//   --dropout START,DURATION   synthetic: every sensor and shoe missing over that interval (s)
//   --write-recording FILE     write the input as an ergolift recording and exit (no DDS):
//                   synthetic recordings for the simulator and the tests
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
