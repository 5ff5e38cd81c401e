#include "ergolift/perception/mvnx.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "ergolift/input_error.hpp"
#include "ergolift/printable.hpp"
#include "ergolift/scenario/atomic_file.hpp"

namespace ergolift::perception {
namespace {

using tinyxml2::XMLElement;

// "<name>" (built by appending: GCC 12 warns falsely on "<" + std::string).
std::string tag(const char* name) {
  std::string t("<");
  t.append(name).append(">");
  return t;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  // `what` may quote the file (tokens, labels, tinyxml2's own text): one line whatever it is.
  throw InputError(path + ":" + std::to_string(line) + ": " + printable(what, 400));
}

const XMLElement* child(const std::string& path, const XMLElement* e, const char* name) {
  const XMLElement* c = e->FirstChildElement(name);
  if (!c) fail(path, e->GetLineNum(), tag(e->Name()) + " has no " + tag(name));
  return c;
}

std::vector<double> numbers(const std::string& path, const XMLElement* e) {
  std::vector<double> out;
  const char* text = e->GetText();
  if (!text) return out;
  const char* p = text;
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (!*p) break;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p || errno == ERANGE) {
      std::string token(p, std::min<std::size_t>(std::strcspn(p, " \t\r\n"), 32));
      fail(path, e->GetLineNum(), tag(e->Name()) + ": '" + token + "' is not a number");
    }
    out.push_back(v);
    p = end;
  }
  return out;
}

std::vector<double> counted(const std::string& path, const XMLElement* e, std::size_t per, std::size_t n,
                            const std::string& what) {
  std::vector<double> v = numbers(path, e);
  if (v.size() != per * n)
    fail(path, e->GetLineNum(), tag(e->Name()) + " has " + std::to_string(v.size()) +
                                    " values, expected " + std::to_string(per * n) + " (" +
                                    std::to_string(per) + " per " + what + ")");
  return v;
}

std::vector<std::string> labels(const std::string& path, const XMLElement* list, const char* item) {
  std::vector<std::string> out;
  for (const XMLElement* e = list->FirstChildElement(item); e; e = e->NextSiblingElement(item)) {
    const char* label = e->Attribute("label");
    if (!label || !*label) fail(path, e->GetLineNum(), tag(item) + " without a label");
    out.push_back(label);
  }
  return out;
}

}  // namespace

Mvnx read_mvnx(const std::string& path) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError err = doc.LoadFile(path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
    throw InputError(path + ": cannot open the MVNX file");
  if (err != tinyxml2::XML_SUCCESS)
    fail(path, doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorName() +
                                       (doc.ErrorStr() ? std::string(" (") + doc.ErrorStr() + ")" : ""));
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "mvnx")
    fail(path, root ? root->GetLineNum() : 1, "the root element is not <mvnx>");
  const XMLElement* subject = child(path, root, "subject");
  Mvnx m;
  if (subject->QueryDoubleAttribute("frameRate", &m.frame_rate) != tinyxml2::XML_SUCCESS || !(m.frame_rate > 0.0))
    fail(path, subject->GetLineNum(), "<subject> needs a positive frameRate");
  m.segments = labels(path, child(path, subject, "segments"), "segment");
  if (m.segments.empty()) fail(path, subject->GetLineNum(), "<segments> lists no segment");
  if (const XMLElement* sensors = subject->FirstChildElement("sensors")) m.sensors = labels(path, sensors, "sensor");
  const XMLElement* frames = child(path, subject, "frames");
  const std::size_t ns = m.segments.size(), nk = m.sensors.size();
  for (const XMLElement* f = frames->FirstChildElement("frame"); f; f = f->NextSiblingElement("frame")) {
    const char* type = f->Attribute("type");
    if (type && std::string(type) != "normal") continue;
    MvnxFrame frame;
    frame.line = f->GetLineNum();
    double time_ms = 0.0;
    if (f->QueryDoubleAttribute("time", &time_ms) != tinyxml2::XML_SUCCESS || !std::isfinite(time_ms))
      fail(path, f->GetLineNum(), "<frame> needs a numeric time (ms)");
    frame.t = 1e-3 * time_ms;
    f->QueryIntAttribute("index", &frame.index);
    const auto q = counted(path, child(path, f, "orientation"), 4, ns, "segment");
    const auto p = counted(path, child(path, f, "position"), 3, ns, "segment");
    for (std::size_t i = 0; i < ns; ++i) {
      frame.segment_orientation.emplace_back(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      frame.segment_position.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    }
    if (const XMLElement* e = f->FirstChildElement("angularVelocity")) {
      const auto w = counted(path, e, 3, ns, "segment");
      for (std::size_t i = 0; i < ns; ++i) frame.segment_angular_velocity.emplace_back(w[3 * i], w[3 * i + 1], w[3 * i + 2]);
    }
    if (const XMLElement* e = f->FirstChildElement("sensorFreeAcceleration")) {
      const auto a = counted(path, e, 3, nk, "sensor");
      for (std::size_t i = 0; i < nk; ++i) frame.sensor_free_acceleration.emplace_back(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
    }
    if (const XMLElement* e = f->FirstChildElement("sensorOrientation")) {
      const auto o = counted(path, e, 4, nk, "sensor");
      for (std::size_t i = 0; i < nk; ++i) frame.sensor_orientation.emplace_back(o[4 * i], o[4 * i + 1], o[4 * i + 2], o[4 * i + 3]);
    }
    m.frames.push_back(std::move(frame));
  }
  if (m.frames.empty()) fail(path, frames->GetLineNum(), "<frames> has no frame of type normal");
  return m;
}

void write_mvnx(const std::string& path, const Mvnx& m) {
  {
    std::ostringstream out;
    char buf[64];
    auto list = [&](const char* tag, auto const& items, auto&& put) {
      if (items.empty()) return;
      out << "      <" << tag << ">";
      bool first = true;
      for (const auto& x : items) {
        put(x, first);
        first = false;
      }
      out << "</" << tag << ">\n";
    };
    auto num = [&](double v, bool& first) {
      std::snprintf(buf, sizeof buf, "%s%.9g", first ? "" : " ", v);
      out << buf;
      first = false;
    };
    auto quat = [&](const Eigen::Quaterniond& q, bool first) {
      num(q.w(), first); num(q.x(), first); num(q.y(), first); num(q.z(), first);
    };
    auto vec = [&](const Eigen::Vector3d& v, bool first) {
      num(v.x(), first); num(v.y(), first); num(v.z(), first);
    };
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<mvnx version=\"4\">\n"
        << "  <subject label=\"synthetic\" frameRate=\"" << m.frame_rate << "\" segmentCount=\""
        << m.segments.size() << "\">\n    <segments>\n";
    for (std::size_t i = 0; i < m.segments.size(); ++i)
      out << "      <segment label=\"" << m.segments[i] << "\" id=\"" << i + 1 << "\"/>\n";
    out << "    </segments>\n    <sensors>\n";
    for (const auto& s : m.sensors) out << "      <sensor label=\"" << s << "\"/>\n";
    out << "    </sensors>\n    <frames segmentCount=\"" << m.segments.size() << "\" sensorCount=\""
        << m.sensors.size() << "\">\n";
    for (const auto& f : m.frames) {
      std::snprintf(buf, sizeof buf, "%.6f", 1e3 * f.t);
      out << "    <frame time=\"" << buf << "\" index=\"" << f.index << "\" type=\"normal\">\n";
      list("orientation", f.segment_orientation, quat);
      list("position", f.segment_position, vec);
      list("angularVelocity", f.segment_angular_velocity, vec);
      list("sensorFreeAcceleration", f.sensor_free_acceleration, vec);
      list("sensorOrientation", f.sensor_orientation, quat);
      out << "    </frame>\n";
    }
    out << "    </frames>\n  </subject>\n</mvnx>\n";
    std::string error;
    if (!write_file_atomically(path, out.str(), error)) throw InputError(error);
  }
}

Recording to_recording(const Mvnx& m, const std::vector<std::pair<std::string, std::string>>& mapping,
                       bool with_positions, const std::string& path) {
  Recording rec;
  std::vector<int> segment, sensor;
  for (const auto& [label, frame] : mapping) {
    int s = -1, k = -1;
    for (std::size_t i = 0; i < m.segments.size(); ++i)
      if (m.segments[i] == label) s = static_cast<int>(i);
    if (s < 0) throw InputError(path + ": segment '" + printable(label) + "' (for frame '" + printable(frame) +
                                "') is not in the file");
    for (std::size_t i = 0; i < m.sensors.size(); ++i)
      if (m.sensors[i] == label) k = static_cast<int>(i);
    segment.push_back(s);
    sensor.push_back(k);
    rec.sensor_frames.push_back(frame);
  }
  const Eigen::Vector3d up_g(0.0, 0.0, 9.81);
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const MvnxFrame& f = m.frames[i];
    RecordingFrame r;
    r.t = f.t;
    r.source_line = f.line;
    for (std::size_t j = 0; j < segment.size(); ++j) {
      const int s = segment[j];
      ImuSample x;
      x.valid = true;
      x.q_IS = f.segment_orientation[s];
      // Checks (unit norm, finite) happen later in check_frame(); keep the raw values.
      const Eigen::Matrix3d R = x.q_IS.coeffs().allFinite() && x.q_IS.norm() > 0.5
                                    ? x.q_IS.normalized().toRotationMatrix()
                                    : Eigen::Matrix3d::Identity();
      Eigen::Vector3d omega_I = Eigen::Vector3d::Zero();
      if (!f.segment_angular_velocity.empty()) {
        omega_I = f.segment_angular_velocity[s];
      } else if (m.frames.size() > 1) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < m.frames.size() ? i + 1 : i;
        const double dt = m.frames[b].t - m.frames[a].t;
        if (dt > 0.0) {
          const Eigen::AngleAxisd d(m.frames[b].segment_orientation[s].normalized() *
                                    m.frames[a].segment_orientation[s].normalized().conjugate());
          omega_I = d.angle() * d.axis() / dt;
        }
      }
      x.omega_S = R.transpose() * omega_I;
      if (sensor[j] >= 0 && !f.sensor_free_acceleration.empty())
        x.acc_S = R.transpose() * (f.sensor_free_acceleration[sensor[j]] + up_g);
      else
        x.acc_S = R.transpose() * up_g;
      x.has_position = with_positions;
      x.p_IS = f.segment_position[s];
      r.imus.push_back(x);
    }
    rec.frames.push_back(std::move(r));
  }
  return rec;
}

}  // namespace ergolift::perception
