// Builds the 29-DoF human model from de Leva (1996) and writes it as URDF.
//
// Geometry. The standing stature is the vertical chain
//   ankle height + shank + thigh + lower trunk + middle trunk + upper trunk
//   + (suprasternale to 7th cervical vertebra) + head (VERT-CERV),
// with de Leva's segment lengths, an ankle (lateral malleolus) height of 0.039 of stature
// (Drillis and Contini's segment proportions) and 0.024 of stature from the suprasternale up
// to the 7th cervical vertebra (the value that closes de Leva's male chain at his reference
// stature; the female chain then needs 3 % more). Where the tables give no width, the model
// assumes: hip joint centres 0.10 of stature apart, shoulder joint centres 0.03 of stature
// below the suprasternale and just outside the chest box. All lengths, including those of
// the arms and feet, are the
// table's lengths times H / (that chain for the table's reference subject), so that the
// model's sole-to-vertex height is H exactly.
// Masses, centres of mass along the segment axis and radii of gyration are de Leva's for the
// chosen sex. The shapes (boxes, cylinders, a sphere) are for display and collision only:
// trunk boxes and limb cylinders are sized from the segment mass at 1000 kg/m^3 and the
// segment length; the inertias come from the radii of gyration, not from the shapes. The
// foot's shape is the sole of the person's shoe: the foot plus 15 mm all around.
//
// Kinematics. At zero joint positions the person stands upright, x forward, z up, y to the
// left, arms hanging with the palms facing the thighs; every link frame is then parallel to
// the pelvis frame. Spherical joints are split into revolute joints with massless links
// named <joint group>_f1, _f2. Positive joint angles: flexion (hip, knee, shoulder, elbow,
// wrist, trunk, neck), plantar flexion (ankle_pitch), abduction (hip_roll, shoulder_roll),
// internal rotation (hip_yaw, shoulder_yaw), pronation (forearm_prosup), inversion
// (ankle_roll), bending to the right (lumbar_roll), turning to the left (lumbar_yaw). The
// axes of the right side are mirrored, so both sides share the same limits.
//
// Joint ranges: average adult ranges of motion from the American Academy of Orthopaedic
// Surgeons, "Joint Motion: Method of Measuring and Recording" (1965), rounded; the trunk's
// flexion and extension are split between lumbar_pitch and thorax_pitch. Effort limits are
// round figures of adult maximal voluntary joint torques (not subject-specific); velocity
// limits are round figures of the fastest voluntary joint speeds.

#include "ergolift/anthropometry/human_model.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace ergolift::anthropometry {
namespace {

constexpr double density_kg_m3 = 1000.0;
constexpr double ankle_height_fraction = 0.039;   // of stature
constexpr double neck_gap_fraction = 0.024;       // suprasternale to C7, of stature
constexpr double shoulder_drop_fraction = 0.030;  // shoulder joint centre below suprasternale
constexpr double hip_half_width_fraction = 0.050; // half the distance of the hip joint centres
constexpr double trunk_depth_ratio = 0.65;        // depth / width of the trunk boxes
constexpr double heel_to_ankle_fraction = 0.22;   // of foot length
constexpr double foot_width_ratio = 0.38;         // of foot length
constexpr double shoe_margin_m = 0.015;           // the shoe's sole beyond the foot, each side
constexpr double hand_width_ratio = 0.95;         // of the wrist to 3rd metacarpale length

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

enum class ShapeKind { box, cylinder, sphere };

struct Shape {
  ShapeKind kind;
  Vec3 size;  // box: x y z; cylinder: radius, length (along z of the link); sphere: radius
  Vec3 centre;
};

struct Link {
  std::string name;
  bool has_inertia = false;
  long long mass_mg = 0;
  Vec3 com;
  Vec3 inertia;  // principal moments about the centre of mass, link axes
  std::vector<Shape> shapes;
  const char* material = "skin";
};

struct Joint {
  std::string name;
  bool revolute = true;
  std::string parent, child;
  Vec3 xyz;
  Vec3 axis;
  double lower = 0, upper = 0, effort = 0, velocity = 0;
};

std::string num(double v) {
  if (std::fabs(v) < 1e-15) v = 0.0;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string vec(const Vec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

std::string mass_text(long long mg) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld.%06lld", mg / 1000000, mg % 1000000);
  return buf;
}

double deg(double d) { return d * std::numbers::pi / 180.0; }

class Builder {
 public:
  explicit Builder(const HumanParameters& p) : p_(p), t_(de_leva_table(p.sex)) {
    const double chain_mm = ankle_height_fraction * t_.stature_mm + t_.shank.length_mm +
                            t_.thigh.length_mm + t_.lower_trunk.length_mm +
                            t_.middle_trunk.length_mm + t_.upper_trunk.length_mm +
                            neck_gap_fraction * t_.stature_mm + t_.head.length_mm;
    k_ = p.height_m / chain_mm;
    total_mg_ = std::llround(p.mass_kg * 1e6);
  }

  std::string urdf() {
    build();
    return write();
  }

 private:
  double len(const SegmentRow& r) const { return k_ * r.length_mm; }
  double of_stature(double fraction) const { return k_ * fraction * t_.stature_mm; }
  long long mg(const SegmentRow& r) const {
    return std::llround(r.mass_fraction * static_cast<double>(total_mg_));
  }
  static double kg(long long m) { return static_cast<double>(m) / 1e6; }

  // Principal moments m (r l)^2; `axes` maps the table's (sagittal, transverse,
  // longitudinal) radii to the link's x, y, z axes.
  Vec3 inertia(const SegmentRow& r, long long m, double l, std::array<int, 3> axes) const {
    const std::array<double, 3> radii{r.r_sagittal, r.r_transverse, r.r_longitudinal};
    const double mk = kg(m);
    auto moment = [&](int i) { return mk * (radii[i] * l) * (radii[i] * l); };
    return {moment(axes[0]), moment(axes[1]), moment(axes[2])};
  }

  static constexpr std::array<int, 3> upright{0, 1, 2};    // x: sagittal, y: transverse
  static constexpr std::array<int, 3> palm_in{1, 0, 2};    // forearm and hand, palms inward
  static constexpr std::array<int, 3> foot_axes{2, 1, 0};  // x along the foot

  void massless(const std::string& name) {
    links_.push_back(Link{name, false, 0, {}, {}, {}, "skin"});
  }

  Link& segment(const std::string& name, long long m, Vec3 com, Vec3 inertia) {
    Link l{name, true, m, com, inertia, {}, "skin"};
    links_.push_back(l);
    return links_.back();
  }

  void revolute(const std::string& name, const std::string& parent, const std::string& child,
                Vec3 xyz, Vec3 axis, double lower_deg, double upper_deg, double effort,
                double velocity) {
    joints_.push_back({name, true, parent, child, xyz, axis, deg(lower_deg), deg(upper_deg),
                       effort, velocity});
  }

  void fixed(const std::string& parent, const std::string& frame, Vec3 xyz) {
    massless(frame);
    joints_.push_back({frame + "_fixed_joint", false, parent, frame, xyz, {}, 0, 0, 0, 0});
  }

  // Every segment but the pelvis rounded to 1 mg; the pelvis takes the rest, so that the
  // written masses add up to the body mass.
  long long pelvis_mg() const {
    return total_mg_ - (mg(t_.head) + mg(t_.upper_trunk) + mg(t_.middle_trunk) +
                        2 * (mg(t_.upper_arm) + mg(t_.forearm) + mg(t_.hand) + mg(t_.thigh) +
                             mg(t_.shank) + mg(t_.foot)));
  }
  // The trunk's segments are boxes of depth trunk_depth_ratio × width, the limbs cylinders,
  // of the body's density.
  static double box_width(long long m, double l) {
    return std::sqrt(kg(m) / (density_kg_m3 * l * trunk_depth_ratio));
  }
  static double cylinder_radius(long long m, double l) {
    return std::sqrt(kg(m) / (density_kg_m3 * std::numbers::pi * l));
  }

  void build() {
    const double w_ut = build_trunk_and_head();
    build_arms(w_ut);
    build_legs();
  }

  // Pelvis, lumbar and thorax joints, the trunk's segments and the head; returns the upper
  // trunk's width, which places the shoulders.
  double build_trunk_and_head() {
    const SegmentRow& H = t_.head;
    const SegmentRow& UT = t_.upper_trunk;
    const SegmentRow& MT = t_.middle_trunk;
    const SegmentRow& LT = t_.lower_trunk;
    const long long m_head = mg(H), m_ut = mg(UT), m_mt = mg(MT), m_pelvis = pelvis_mg();
    const double l_head = len(H), l_ut = len(UT), l_mt = len(MT), l_lt = len(LT);
    const double neck_gap = of_stature(neck_gap_fraction);

    const double w_lt = box_width(m_pelvis, l_lt), w_mt = box_width(m_mt, l_mt),
                 w_ut = box_width(m_ut, l_ut);
    Link& pelvis = segment("pelvis", m_pelvis, {0, 0, l_lt * (1 - LT.com_fraction)},
                           inertia(LT, m_pelvis, l_lt, upright));
    pelvis.shapes.push_back(
        {ShapeKind::box, {trunk_depth_ratio * w_lt, w_lt, l_lt}, {0, 0, l_lt / 2}});

    revolute("lumbar_roll", "pelvis", "lumbar_f1", {0, 0, l_lt}, {1, 0, 0}, -25, 25, 150, 5);
    massless("lumbar_f1");
    revolute("lumbar_pitch", "lumbar_f1", "lumbar_f2", {}, {0, 1, 0}, -25, 60, 200, 5);
    massless("lumbar_f2");
    revolute("lumbar_yaw", "lumbar_f2", "middle_trunk", {}, {0, 0, 1}, -30, 30, 80, 5);
    Link& mt = segment("middle_trunk", m_mt, {0, 0, l_mt * (1 - MT.com_fraction)},
                       inertia(MT, m_mt, l_mt, upright));
    mt.shapes.push_back(
        {ShapeKind::box, {trunk_depth_ratio * w_mt, w_mt, l_mt}, {0, 0, l_mt / 2}});

    revolute("thorax_pitch", "middle_trunk", "upper_trunk", {0, 0, l_mt}, {0, 1, 0}, -15, 25,
             150, 5);
    Link& ut = segment("upper_trunk", m_ut, {0, 0, l_ut * (1 - UT.com_fraction)},
                       inertia(UT, m_ut, l_ut, upright));
    ut.shapes.push_back(
        {ShapeKind::box, {trunk_depth_ratio * w_ut, w_ut, l_ut}, {0, 0, l_ut / 2}});

    revolute("neck_pitch", "upper_trunk", "head", {0, 0, l_ut + neck_gap}, {0, 1, 0}, -45, 45,
             40, 5);
    const double r_skull = k_ * 0.5 * t_.head_vertex_gonion_mm;
    const double r_neck = 0.4 * r_skull;
    Link& head = segment("head", m_head, {0, 0, l_head * (1 - H.com_fraction)},
                         inertia(H, m_head, l_head, upright));
    head.shapes.push_back({ShapeKind::sphere, {r_skull, 0, 0}, {0, 0, l_head - r_skull}});
    const double neck_top = l_head - 2 * r_skull + 0.25 * r_skull;
    head.shapes.push_back({ShapeKind::cylinder,
                           {r_neck, neck_top + neck_gap, 0},
                           {0, 0, (neck_top - neck_gap) / 2}});

    // Fixed frames of the trunk and head: inertial sensor sites on the skin.
    fixed("pelvis", "pelvis_imu", {-trunk_depth_ratio * w_lt / 2, 0, l_lt / 2});
    fixed("middle_trunk", "middle_trunk_imu", {-trunk_depth_ratio * w_mt / 2, 0, l_mt / 2});
    fixed("upper_trunk", "upper_trunk_imu", {trunk_depth_ratio * w_ut / 2, 0, l_ut / 2});
    fixed("head", "head_imu", {r_skull, 0, l_head - r_skull});

    return w_ut;
  }

  // Shoulders (three joints), elbow, forearm pronation-supination and wrist, each side.
  void build_arms(double w_ut) {
    const SegmentRow& UA = t_.upper_arm;
    const SegmentRow& FA = t_.forearm;
    const SegmentRow& HA = t_.hand;
    const long long m_ua = mg(UA), m_fa = mg(FA), m_ha = mg(HA);
    const double l_ua = len(UA), l_fa = len(FA), l_ha = len(HA), l_ut = len(t_.upper_trunk);

    const double r_ua = cylinder_radius(m_ua, l_ua), r_fa = cylinder_radius(m_fa, l_fa);
    const double hand_length = 2 * l_ha;  // wrist to finger tips
    const double hand_width = hand_width_ratio * l_ha;
    const double hand_thickness = kg(m_ha) / (density_kg_m3 * hand_length * hand_width);
    const double shoulder_y = w_ut / 2 + r_ua;
    const double shoulder_z = l_ut - of_stature(shoulder_drop_fraction);
    for (const double s : {1.0, -1.0}) {
      const std::string p = s > 0 ? "l_" : "r_";
      revolute(p + "shoulder_pitch", "upper_trunk", p + "shoulder_f1", {0, s * shoulder_y,
               shoulder_z}, {0, -1, 0}, -60, 180, 100, 10);
      massless(p + "shoulder_f1");
      revolute(p + "shoulder_roll", p + "shoulder_f1", p + "shoulder_f2", {}, {s, 0, 0}, -30,
               180, 90, 10);
      massless(p + "shoulder_f2");
      revolute(p + "shoulder_yaw", p + "shoulder_f2", p + "upper_arm", {}, {0, 0, -s}, -90, 70,
               50, 10);
      Link& ua = segment(p + "upper_arm", m_ua, {0, 0, -l_ua * UA.com_fraction},
                         inertia(UA, m_ua, l_ua, upright));
      ua.shapes.push_back({ShapeKind::cylinder, {r_ua, l_ua, 0}, {0, 0, -l_ua / 2}});
      revolute(p + "elbow", p + "upper_arm", p + "elbow_f1", {0, 0, -l_ua}, {0, -1, 0}, -5,
               150, 80, 10);
      massless(p + "elbow_f1");
      revolute(p + "forearm_prosup", p + "elbow_f1", p + "forearm", {}, {0, 0, -s}, -80, 80,
               15, 15);
      Link& fa = segment(p + "forearm", m_fa, {0, 0, -l_fa * FA.com_fraction},
                         inertia(FA, m_fa, l_fa, palm_in));
      fa.shapes.push_back({ShapeKind::cylinder, {r_fa, l_fa, 0}, {0, 0, -l_fa / 2}});
      revolute(p + "wrist_pitch", p + "forearm", p + "hand_segment", {0, 0, -l_fa},
               {-s, 0, 0}, -70, 80, 20, 15);
      Link& ha = segment(p + "hand_segment", m_ha, {0, 0, -l_ha * HA.com_fraction},
                         inertia(HA, m_ha, l_ha, palm_in));
      ha.shapes.push_back({ShapeKind::box,
                           {hand_width, hand_thickness, hand_length},
                           {0, 0, -hand_length / 2}});
      // Palm centre: on the palm face (towards the body at zero), midway from the wrist
      // joint centre to the 3rd metacarpale.
      fixed(p + "hand_segment", p + "hand", {0, -s * hand_thickness / 2, -l_ha / 2});
      fixed(p + "upper_arm", p + "upper_arm_imu", {0, s * r_ua, -0.5 * l_ua});
      fixed(p + "forearm", p + "forearm_imu", {0, s * r_fa, -0.75 * l_fa});
      fixed(p + "hand_segment", p + "hand_imu", {0, s * hand_thickness / 2, -l_ha / 2});
    }

  }

  // Hips (three joints), knee and ankle (two), the shoe's sole and its sensors, each side.
  void build_legs() {
    const SegmentRow& TH = t_.thigh;
    const SegmentRow& SH = t_.shank;
    const SegmentRow& FO = t_.foot;
    const long long m_th = mg(TH), m_sh = mg(SH), m_fo = mg(FO);
    const double l_th = len(TH), l_sh = len(SH), l_fo = len(FO);
    const double h_ankle = of_stature(ankle_height_fraction);

    const double hip_y = of_stature(hip_half_width_fraction);
    const double r_th = std::fmin(cylinder_radius(m_th, l_th), 0.95 * hip_y);
    const double r_sh = cylinder_radius(m_sh, l_sh);
    const double foot_width = foot_width_ratio * l_fo;
    const double heel_x = -heel_to_ankle_fraction * l_fo;
    const double sole_x = heel_x + l_fo / 2;
    for (const double s : {1.0, -1.0}) {
      const std::string p = s > 0 ? "l_" : "r_";
      revolute(p + "hip_pitch", "pelvis", p + "hip_f1", {0, s * hip_y, 0}, {0, -1, 0}, -30, 120,
               250, 10);
      massless(p + "hip_f1");
      revolute(p + "hip_roll", p + "hip_f1", p + "hip_f2", {}, {s, 0, 0}, -30, 45, 150, 10);
      massless(p + "hip_f2");
      revolute(p + "hip_yaw", p + "hip_f2", p + "thigh", {}, {0, 0, -s}, -45, 45, 60, 10);
      Link& th = segment(p + "thigh", m_th, {0, 0, -l_th * TH.com_fraction},
                         inertia(TH, m_th, l_th, upright));
      th.shapes.push_back({ShapeKind::cylinder, {r_th, l_th, 0}, {0, 0, -l_th / 2}});
      revolute(p + "knee", p + "thigh", p + "shank", {0, 0, -l_th}, {0, 1, 0}, -5, 135, 250,
               12);
      Link& sh = segment(p + "shank", m_sh, {0, 0, -l_sh * SH.com_fraction},
                         inertia(SH, m_sh, l_sh, upright));
      sh.shapes.push_back({ShapeKind::cylinder, {r_sh, l_sh, 0}, {0, 0, -l_sh / 2}});
      revolute(p + "ankle_pitch", p + "shank", p + "ankle_f1", {0, 0, -l_sh}, {0, 1, 0}, -20,
               50, 200, 10);
      massless(p + "ankle_f1");
      revolute(p + "ankle_roll", p + "ankle_f1", p + "foot", {}, {-s, 0, 0}, -20, 35, 60, 10);
      Link& fo = segment(p + "foot", m_fo, {heel_x + l_fo * FO.com_fraction, 0, -h_ankle / 2},
                         inertia(FO, m_fo, l_fo, foot_axes));
      // The contact shape is the shoe's sole: the foot plus a margin all around.
      fo.shapes.push_back({ShapeKind::box,
                           {l_fo + 2 * shoe_margin_m, foot_width + 2 * shoe_margin_m, h_ankle},
                           {sole_x, 0, -h_ankle / 2}});
      // Sole: centre of the bottom face of the shoe box. Shoe force-torque sensors under the
      // forefoot (72 % of the foot length from the heel) and the heel (18 %).
      fixed(p + "foot", p + "sole", {sole_x, 0, -h_ankle});
      fixed(p + "foot", p + "shoe_front_ft", {heel_x + 0.72 * l_fo, 0, -h_ankle});
      fixed(p + "foot", p + "shoe_rear_ft", {heel_x + 0.18 * l_fo, 0, -h_ankle});
      fixed(p + "thigh", p + "thigh_imu", {0, s * r_th, -0.5 * l_th});
      fixed(p + "shank", p + "shank_imu", {r_sh, 0, -0.4 * l_sh});
      fixed(p + "foot", p + "foot_imu", {heel_x + 0.45 * l_fo, 0, 0});
    }
  }

  std::string write() const {
    std::string o;
    const char* sex = p_.sex == Sex::female ? "female" : "male";
    o += "<?xml version=\"1.0\"?>\n";
    // No double hyphen may appear inside an XML comment: the options are spelled out.
    o += "<!-- Human model written by ergolift-human for height " + num(p_.height_m) +
         " m, mass " + num(p_.mass_kg) + " kg, sex " + sex + ".\n";
    o += "     29 revolute joints; segments of boxes, cylinders and a sphere; total mass " +
         mass_text(total_mg_) + " kg; height " + num(p_.height_m) + " m (sole to vertex).\n";
    o += "     Segment masses, lengths, centres of mass and radii of gyration: P. de Leva,\n"
         "     \"Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters\",\n"
         "     J. Biomech. 29(9):1223-1230, 1996 (Table 4, " +
         std::string(sex) + " subjects), scaled to the stature.\n";
    o += "     Joint ranges: AAOS, \"Joint Motion: Method of Measuring and Recording\", 1965.\n"
         "     Zero joint positions: upright, x forward, z up, y left, arms hanging, palms\n"
         "     facing the thighs. SI units, radians. -->\n";
    o += "<robot name=\"human\">\n";
    o += "  <material name=\"skin\"><color rgba=\"0.85 0.68 0.55 1\"/></material>\n";
    for (const Link& l : links_) {
      if (!l.has_inertia) {
        o += "  <link name=\"" + l.name + "\"/>\n";
        continue;
      }
      o += "  <link name=\"" + l.name + "\">\n";
      o += "    <inertial>\n";
      o += "      <origin xyz=\"" + vec(l.com) + "\" rpy=\"0 0 0\"/>\n";
      o += "      <mass value=\"" + mass_text(l.mass_mg) + "\"/>\n";
      o += "      <inertia ixx=\"" + num(l.inertia.x) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" +
           num(l.inertia.y) + "\" iyz=\"0\" izz=\"" + num(l.inertia.z) + "\"/>\n";
      o += "    </inertial>\n";
      for (const char* tag : {"visual", "collision"}) {
        for (const Shape& s : l.shapes) {
          o += std::string("    <") + tag + ">\n";
          o += "      <origin xyz=\"" + vec(s.centre) + "\" rpy=\"0 0 0\"/>\n";
          switch (s.kind) {
            case ShapeKind::box:
              o += "      <geometry><box size=\"" + vec(s.size) + "\"/></geometry>\n";
              break;
            case ShapeKind::cylinder:
              o += "      <geometry><cylinder radius=\"" + num(s.size.x) + "\" length=\"" +
                   num(s.size.y) + "\"/></geometry>\n";
              break;
            case ShapeKind::sphere:
              o += "      <geometry><sphere radius=\"" + num(s.size.x) + "\"/></geometry>\n";
              break;
          }
          if (std::string(tag) == "visual") o += "      <material name=\"skin\"/>\n";
          o += std::string("    </") + tag + ">\n";
        }
      }
      o += "  </link>\n";
    }
    for (const Joint& j : joints_) {
      o += "  <joint name=\"" + j.name + "\" type=\"" + (j.revolute ? "revolute" : "fixed") +
           "\">\n";
      o += "    <origin xyz=\"" + vec(j.xyz) + "\" rpy=\"0 0 0\"/>\n";
      o += "    <parent link=\"" + j.parent + "\"/>\n";
      o += "    <child link=\"" + j.child + "\"/>\n";
      if (j.revolute) {
        o += "    <axis xyz=\"" + vec(j.axis) + "\"/>\n";
        o += "    <limit lower=\"" + num(j.lower) + "\" upper=\"" + num(j.upper) +
             "\" velocity=\"" + num(j.velocity) + "\" effort=\"" + num(j.effort) + "\"/>\n";
      }
      o += "  </joint>\n";
    }
    o += "</robot>\n";
    return o;
  }

  HumanParameters p_;
  const DeLevaTable& t_;
  double k_ = 0;  // metres of model per millimetre of the table
  long long total_mg_ = 0;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
};

}  // namespace

std::string human_urdf(const HumanParameters& parameters) {
  return Builder(parameters).urdf();
}

}  // namespace ergolift::anthropometry
