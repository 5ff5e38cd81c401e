// The simulation log as an MCAP file with ROS 2 messages (simulation.hpp: log_mcap).
//
// MCAP (https://mcap.dev/spec), unchunked and without a summary section, which the format
// allows and readers scan linearly: magic, Header (profile "ros2"), then per channel a
// Schema (encoding "ros2msg": the .msg text with its dependencies, as rosbag2 writes it)
// and a Channel (message encoding "cdr"), then the Messages in time order, Data End,
// Footer, magic. Messages are CDR, little endian, alignment counted from after the
// 4-byte encapsulation header.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "ergolift/sim/simulation.hpp"

namespace ergolift::sim {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes
constexpr const char* kFrame = "world";

// Little-endian byte buffer.
class Bytes {
 public:
  template <class T>
  void put(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // x86-64 and AArch64 Linux are little endian
    data_.insert(data_.end(), b, b + sizeof(T));
  }
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    data_.insert(data_.end(), c, c + n);
  }
  void string(const std::string& s) {  // MCAP: uint32 length, bytes
    put(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void bytes(const Bytes& b) { raw(b.data_.data(), b.data_.size()); }
  [[nodiscard]] std::size_t size() const { return data_.size(); }
  [[nodiscard]] const std::vector<unsigned char>& data() const { return data_; }

 private:
  std::vector<unsigned char> data_;
};

// CDR body after the encapsulation header.
class Cdr {
 public:
  Cdr() { out_.raw("\x00\x01\x00\x00", 4); }  // CDR_LE
  template <class T>
  void put(T v) {
    align(sizeof(T));
    out_.put(v);
  }
  void string(const std::string& s) {  // CDR: uint32 length with the NUL, bytes, NUL
    put(static_cast<std::uint32_t>(s.size() + 1));
    out_.raw(s.c_str(), s.size() + 1);
  }
  void header(double t) {  // std_msgs/Header
    const auto ns = static_cast<std::int64_t>(t * 1e9 + 0.5);
    put(static_cast<std::int32_t>(ns / 1'000'000'000));
    put(static_cast<std::uint32_t>(ns % 1'000'000'000));
    string(kFrame);
  }
  [[nodiscard]] const Bytes& bytes() const { return out_; }

 private:
  void align(std::size_t n) {
    while ((out_.size() - 4) % n != 0) out_.put(std::uint8_t{0});
  }
  Bytes out_;
};

const char* const kSeparator =
    "\n================================================================================\n";

std::string header_deps() {
  return std::string(kSeparator) + "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" +
         kSeparator + "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";
}

struct Schema {
  const char* name;
  std::string text;
};

const Schema kPointStamped{"geometry_msgs/msg/PointStamped",
                           "std_msgs/Header header\ngeometry_msgs/Point point\n" + header_deps() +
                               kSeparator + "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n"};
const Schema kWrenchStamped{"geometry_msgs/msg/WrenchStamped",
                            "std_msgs/Header header\ngeometry_msgs/Wrench wrench\n" + header_deps() +
                                kSeparator + "MSG: geometry_msgs/Wrench\ngeometry_msgs/Vector3 force\n"
                                             "geometry_msgs/Vector3 torque\n" +
                                kSeparator + "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"};
const Schema kFloat64{"std_msgs/msg/Float64", "float64 data\n"};

class Writer {
 public:
  Writer() {
    out_.raw(kMagic, 8);
    Bytes h;
    h.string("ros2");
    h.string("ergolift sim");
    record(0x01, h);
  }

  // Returns the channel id; the schema is written once.
  std::uint16_t channel(const Schema& schema, const std::string& topic) {
    std::uint16_t schema_id = 0;
    for (std::size_t i = 0; i < schemas_.size(); ++i)
      if (schemas_[i] == &schema) schema_id = static_cast<std::uint16_t>(i + 1);
    if (schema_id == 0) {
      schemas_.push_back(&schema);
      schema_id = static_cast<std::uint16_t>(schemas_.size());
      Bytes s;
      s.put(schema_id);
      s.string(schema.name);
      s.string("ros2msg");
      s.string(schema.text);  // data: uint32 length and bytes, as a string
      record(0x03, s);
    }
    const auto id = static_cast<std::uint16_t>(++channels_);
    Bytes c;
    c.put(id);
    c.put(schema_id);
    c.string(topic);
    c.string("cdr");
    c.put(std::uint32_t{0});  // metadata: empty map
    record(0x04, c);
    sequence_.push_back(0);
    return id;
  }

  void message(std::uint16_t channel, double t, const Cdr& body) {
    const auto ns = static_cast<std::uint64_t>(t * 1e9 + 0.5);
    Bytes m;
    m.put(channel);
    m.put(sequence_[channel - 1]++);
    m.put(ns);  // log time
    m.put(ns);  // publish time
    m.bytes(body.bytes());
    record(0x05, m);
  }

  std::string finish() {
    Bytes data_end;
    data_end.put(std::uint32_t{0});  // data section CRC not computed
    record(0x0F, data_end);
    Bytes footer;
    footer.put(std::uint64_t{0});  // no summary section
    footer.put(std::uint64_t{0});
    footer.put(std::uint32_t{0});
    record(0x02, footer);
    out_.raw(kMagic, 8);
    return {out_.data().begin(), out_.data().end()};
  }

 private:
  void record(std::uint8_t op, const Bytes& content) {
    out_.put(op);
    out_.put(static_cast<std::uint64_t>(content.size()));
    out_.bytes(content);
  }

  Bytes out_;
  std::vector<const Schema*> schemas_;
  std::vector<std::uint32_t> sequence_;
  int channels_ = 0;
};

Cdr point(double t, const double* p) {
  Cdr c;
  c.header(t);
  for (int a = 0; a < 3; ++a) c.put(p[a]);
  return c;
}

Cdr scalar(double v) {
  Cdr c;
  c.put(v);
  return c;
}

}  // namespace

std::string log_mcap(const SimReport& r, const std::vector<SimSample>& log) {
  Writer w;
  const auto box = w.channel(kPointStamped, "/box/position");
  const auto box_des = w.channel(kPointStamped, "/box/position_desired");
  const auto box_err = w.channel(kPointStamped, "/box/position_error");
  const auto box_rot = w.channel(kFloat64, "/box/orientation_error");
  const auto com = w.channel(kPointStamped, "/robot/com");
  const auto com_des = w.channel(kPointStamped, "/robot/com_desired");
  const auto psi = w.channel(kFloat64, "/controller/psi");
  const auto tau = w.channel(kFloat64, "/human/torque_norm");
  const auto tau_alone = w.channel(kFloat64, "/human/torque_norm_alone");
  std::vector<std::uint16_t> wrench;
  for (const auto& name : r.contact_names) wrench.push_back(w.channel(kWrenchStamped, "/contacts/" + name + "/wrench"));
  for (const SimSample& s : log) {
    w.message(box, s.time, point(s.time, s.p_object));
    w.message(box_des, s.time, point(s.time, s.p_object_des));
    w.message(box_err, s.time, point(s.time, s.error));
    w.message(box_rot, s.time, scalar(s.orientation_error));
    w.message(com, s.time, point(s.time, s.robot_com));
    w.message(com_des, s.time, point(s.time, s.robot_com_des));
    w.message(psi, s.time, scalar(s.psi));
    w.message(tau, s.time, scalar(s.human_torque_norm));
    w.message(tau_alone, s.time, scalar(s.human_torque_norm_alone));
    for (std::size_t i = 0; i < wrench.size() && 6 * i + 5 < s.wrenches.size(); ++i) {
      Cdr c;
      c.header(s.time);
      for (int k = 0; k < 6; ++k) c.put(s.wrenches[6 * i + k]);  // force, then torque
      w.message(wrench[i], s.time, c);
    }
  }
  return w.finish();
}

}  // namespace ergolift::sim
