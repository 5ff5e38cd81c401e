#include "ergolift/perception/recording.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ergolift/input_error.hpp"
#include "ergolift/scenario/atomic_file.hpp"

namespace ergolift::perception {
namespace {

constexpr const char* kMagic = "ergolift-recording";
constexpr int kVersion = 1;
constexpr int kImuFields = 14;   // valid qw qx qy qz wx wy wz ax ay az px py pz
constexpr int kShoeFields = 13;  // valid, front f t, rear f t

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string token;
  while (in >> token) out.push_back(token);
  return out;
}

class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InputError(path + ": cannot open the recording");
  }
  // Next line that is not empty or a comment; false at end of file.
  bool next(std::vector<std::string>& tokens) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      tokens = split(line);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  int line() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_ = 0;
};

double number(const LineReader& r, const std::string& token, const std::string& field) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE)
    r.fail("field '" + field + "': '" + token + "' is not a number");
  return v;
}

int flag(const LineReader& r, const std::string& token, const std::string& field, int max) {
  if (token.size() != 1 || token[0] < '0' || token[0] > '0' + max)
    r.fail("field '" + field + "': '" + token + "' is not a validity flag (0.." +
           std::to_string(max) + ")");
  return token[0] - '0';
}

}  // namespace

Recording read_recording(const std::string& path) {
  LineReader r(path);
  std::vector<std::string> t;
  if (!r.next(t) || t.size() != 2 || t[0] != kMagic)
    r.fail(std::string("expected the first line '") + kMagic + " " + std::to_string(kVersion) + "'");
  if (t[1] != std::to_string(kVersion)) r.fail("unsupported recording version '" + t[1] + "'");

  Recording rec;
  bool data = false;
  while (!data) {
    if (!r.next(t)) r.fail("truncated: the header ends without a 'data' line");
    if (t[0] == "sensor") {
      if (t.size() != 2) r.fail("expected 'sensor FRAME'");
      for (const auto& s : rec.sensor_frames)
        if (s == t[1]) r.fail("sensor '" + t[1] + "' listed twice");
      rec.sensor_frames.push_back(t[1]);
    } else if (t[0] == "shoe") {
      if (t.size() != 4) r.fail("expected 'shoe NAME FRONT_FRAME REAR_FRAME'");
      rec.shoes.push_back({t[1], t[2], t[3]});
    } else if (t[0] == "data") {
      if (t.size() != 1) r.fail("unexpected text after 'data'");
      data = true;
    } else {
      r.fail("unknown header key '" + t[0] + "' (expected sensor, shoe or data)");
    }
  }
  if (rec.sensor_frames.empty() && rec.shoes.empty()) r.fail("the header lists no sensor and no shoe");

  const std::size_t expected = 1 + kImuFields * rec.sensor_frames.size() + kShoeFields * rec.shoes.size();
  bool ended = false;
  while (r.next(t)) {
    if (t.size() == 1 && t[0] == "end") {
      ended = true;
      if (r.next(t)) r.fail("text after 'end'");
      break;
    }
    if (t.size() != expected)
      r.fail("expected " + std::to_string(expected) + " fields (time, " +
             std::to_string(rec.sensor_frames.size()) + " sensors x " + std::to_string(kImuFields) +
             ", " + std::to_string(rec.shoes.size()) + " shoes x " + std::to_string(kShoeFields) +
             "), got " + std::to_string(t.size()));
    RecordingFrame f;
    f.source_line = r.line();
    f.t = number(r, t[0], "t");
    if (!std::isfinite(f.t)) r.fail("field 't': '" + t[0] + "' is not a finite time");
    std::size_t k = 1;
    f.imus.resize(rec.sensor_frames.size());
    for (std::size_t i = 0; i < rec.sensor_frames.size(); ++i) {
      const std::string& n = rec.sensor_frames[i];
      ImuSample& s = f.imus[i];
      const int v = flag(r, t[k++], n + ".valid", 2);
      double x[13];
      static const char* names[13] = {"qw", "qx", "qy", "qz", "wx", "wy", "wz",
                                      "ax", "ay", "az", "px", "py", "pz"};
      for (int j = 0; j < 13; ++j) x[j] = number(r, t[k++], n + "." + names[j]);
      s.valid = v >= 1;
      s.has_position = v == 2;
      s.q_IS = Eigen::Quaterniond(x[0], x[1], x[2], x[3]);
      s.omega_S = {x[4], x[5], x[6]};
      s.acc_S = {x[7], x[8], x[9]};
      s.p_IS = {x[10], x[11], x[12]};
    }
    f.shoes.resize(rec.shoes.size());
    for (std::size_t i = 0; i < rec.shoes.size(); ++i) {
      const std::string& n = rec.shoes[i].name;
      ShoeSample& s = f.shoes[i];
      s.valid = flag(r, t[k++], n + ".valid", 1) == 1;
      for (int j = 0; j < 6; ++j) s.wrench_front[j] = number(r, t[k++], n + ".front[" + std::to_string(j) + "]");
      for (int j = 0; j < 6; ++j) s.wrench_rear[j] = number(r, t[k++], n + ".rear[" + std::to_string(j) + "]");
    }
    rec.frames.push_back(std::move(f));
  }
  if (!ended) r.fail("truncated: the file ends without the 'end' line");
  return rec;
}

void write_recording(const std::string& path, const Recording& rec) {
  {
    std::ostringstream out;
    out << kMagic << " " << kVersion << "\n"
        << "# t, then per sensor: valid qw qx qy qz wx wy wz ax ay az px py pz"
           " (valid: 0 missing, 1 orientation and rates, 2 also position),\n"
        << "# then per shoe: valid, front fx fy fz tx ty tz, rear fx fy fz tx ty tz\n";
    for (const auto& s : rec.sensor_frames) out << "sensor " << s << "\n";
    for (const auto& s : rec.shoes) out << "shoe " << s.name << " " << s.front_frame << " " << s.rear_frame << "\n";
    out << "data\n";
    char buf[64];
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, " %.17g", v);
      out << buf;
    };
    for (const auto& f : rec.frames) {
      if (f.imus.size() != rec.sensor_frames.size() || f.shoes.size() != rec.shoes.size()) {
        throw InputError(path + ": frame at t = " + std::to_string(f.t) +
                         " does not match the sensor and shoe lists");
      }
      std::snprintf(buf, sizeof buf, "%.17g", f.t);
      out << buf;
      for (const auto& s : f.imus) {
        out << " " << (s.valid ? (s.has_position ? 2 : 1) : 0);
        put(s.q_IS.w()); put(s.q_IS.x()); put(s.q_IS.y()); put(s.q_IS.z());
        for (int j = 0; j < 3; ++j) put(s.omega_S[j]);
        for (int j = 0; j < 3; ++j) put(s.acc_S[j]);
        for (int j = 0; j < 3; ++j) put(s.has_position ? s.p_IS[j] : std::nan(""));
      }
      for (const auto& s : f.shoes) {
        out << " " << (s.valid ? 1 : 0);
        for (int j = 0; j < 6; ++j) put(s.wrench_front[j]);
        for (int j = 0; j < 6; ++j) put(s.wrench_rear[j]);
      }
      out << "\n";
    }
    out << "end\n";
    std::string error;
    if (!write_file_atomically(path, out.str(), error)) throw InputError(error);
  }
}

}  // namespace ergolift::perception
