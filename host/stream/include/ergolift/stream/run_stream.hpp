#pragma once
// `ergolift stream`: estimate the person's state from a recording, an MVNX file, a
// synthetic motion or the live suit over DDS, and publish it over DDS (see
// human_state_publisher.hpp).
//
//   ergolift stream --input FILE|mvnx:FILE|synthetic|dds [--rate HZ] [--count N]
//                   [--duration S] [--noise] [--seed N] [--dropout START,DURATION]
//                   [--write-recording FILE] [--wait-readers N] [--wait-timeout S]
//                   [--idle-timeout S] [--loop-only] [--quiet]
//
//   --input         an ergolift recording (host/perception/README.md), an Xsens MVNX file
//                   (mvnx:FILE), a synthetic motion of the paper's human model, or dds: the
//                   suit's and the shoes' ROS 2 messages as they arrive (suit_subscriber.hpp;
//                   rt/suit/<sensor_frame>/imu, rt/shoes/<ft_frame>/wrench), each frame
//                   estimated and published as soon as it is complete
//   --rate HZ       publish at this rate (default: the input's own timing; synthetic: 100);
//                   dds: the suit's rate (default 100), for how long a frame waits for a
//                   late sample (3 periods) and the state's deadline QoS
//   --count N       stop after N published samples (default: the whole input; dds: no limit)
//   --duration S    length of the synthetic motion (default 10 s); not with dds
//   --noise         synthetic: sensor noise and gyro bias (0.5 deg, 0.02 rad/s, bias 0.01 rad/s,
//                   0.05 m/s^2, 2 N); --seed N its random seed
//   --dropout START,DURATION   synthetic: every sensor and shoe missing over that interval (s)
//   --write-recording FILE     write the input as an ergolift recording and exit (no DDS):
//                   synthetic recordings for the simulator and the tests; not with dds
//   --wait-readers N   wait for N readers of rt/ergolift/human_state before publishing
//   --wait-timeout S   how long to wait for them (default 10 s; exit 1 if they do not come);
//                   dds: also how long to wait for the suit's first frame (exit 1 if none)
//   --idle-timeout S   dds: stop (exit 0) after S s without a suit frame once frames have
//                   come (default 2 s)
//   --loop-only     publish only the loop topic, not the ROS 2 topics
//   --quiet         no summary on stderr
// With dds, SIGINT and SIGTERM end the run normally (summary, exit 0).
// Exit status: 0 done, 1 runtime failure (DDS, readers or suit not found), 2 bad input or
// arguments. Errors are one line on stderr naming the file, line or element and the value.
// DDS: loopback only with host/stream/cyclonedds-loopback.xml unless CYCLONEDDS_URI is set.
namespace ergolift::stream {

int run_stream(int argc, char** argv);

}  // namespace ergolift::stream
