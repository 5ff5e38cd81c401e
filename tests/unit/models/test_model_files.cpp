// The URDFs committed under models/: structure, masses, inertias, heights and frames.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "urdf_checks.hpp"

namespace {

using ergolift::test::expect_inertias;
using ergolift::test::link_poses;
using ergolift::test::to_eigen;
using ergolift::test::total_mass;
using ergolift::test::z_range;
using ergolift::test::zero_pose;

const std::string models_dir = std::string(ERGOLIFT_SOURCE_DIR) + "/models/";
const std::string robot_file = models_dir + "robots/ergolift_humanoid.urdf";
const std::string box_file = models_dir + "objects/box_4kg.urdf";
const std::string human_file = models_dir + "humans/human_m_180cm_75kg.urdf";

urdf::ModelInterfaceSharedPtr load(const std::string& path) {
  auto model = urdf::parseURDFFile(path);
  EXPECT_TRUE(model) << path;
  return model;
}

const std::vector<std::string> robot_joints = [] {
  std::vector<std::string> j{"torso_pitch", "torso_roll", "torso_yaw",
                             "neck_pitch",  "neck_roll",  "neck_yaw"};
  for (const std::string s : {"l_", "r_"}) {
    for (const char* n : {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                          "wrist_prosup", "wrist_pitch", "wrist_yaw", "hip_pitch", "hip_roll",
                          "hip_yaw", "knee", "ankle_pitch", "ankle_roll"}) {
      j.push_back(s + n);
    }
  }
  return j;
}();

const std::vector<std::string> human_joints = [] {
  std::vector<std::string> j{"lumbar_roll", "lumbar_pitch", "lumbar_yaw", "thorax_pitch",
                             "neck_pitch"};
  for (const std::string s : {"l_", "r_"}) {
    for (const char* n : {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                          "forearm_prosup", "wrist_pitch", "hip_pitch", "hip_roll", "hip_yaw",
                          "knee", "ankle_pitch", "ankle_roll"}) {
      j.push_back(s + n);
    }
  }
  return j;
}();

// Every revolute joint is named in `names` and every name is a revolute joint with sane
// limits that contain zero; every other joint is fixed.
void expect_joints(const urdf::ModelInterface& m, const std::vector<std::string>& names) {
  std::set<std::string> revolute;
  for (const auto& [name, j] : m.joints_) {
    if (j->type == urdf::Joint::REVOLUTE) {
      revolute.insert(name);
      ASSERT_TRUE(j->limits) << name;
      EXPECT_LT(j->limits->lower, 0.0 + 1e-12) << name;
      EXPECT_GT(j->limits->upper, 0.0 - 1e-12) << name;
      EXPECT_LT(j->limits->lower, j->limits->upper) << name;
      EXPECT_GT(j->limits->velocity, 0.0) << name;
      EXPECT_GT(j->limits->effort, 0.0) << name;
      EXPECT_LT(j->limits->effort, 1000.0) << name;  // no placeholder efforts
      EXPECT_NEAR(Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).norm(), 1.0, 1e-12) << name;
    } else {
      EXPECT_EQ(j->type, urdf::Joint::FIXED) << name;
    }
  }
  EXPECT_EQ(revolute, std::set<std::string>(names.begin(), names.end()));
  EXPECT_EQ(revolute.size(), names.size());
}

// Frames that must exist: massless links at the end of a fixed joint.
void expect_frames(const urdf::ModelInterface& m, const std::vector<std::string>& frames) {
  for (const auto& f : frames) {
    const auto link = m.getLink(f);
    ASSERT_TRUE(link) << f;
    EXPECT_FALSE(link->inertial) << f;
    ASSERT_TRUE(link->parent_joint) << f;
    EXPECT_EQ(link->parent_joint->type, urdf::Joint::FIXED) << f;
  }
}

// Soles: at the lowest point of the model, parallel to the root, left sole on the left.
void expect_soles_at_bottom(const urdf::ModelInterface& m) {
  const auto poses = zero_pose(m);
  const auto [lo, hi] = z_range(m);
  for (const char* s : {"l_sole", "r_sole"}) {
    EXPECT_NEAR(poses.at(s).translation().z(), lo, 1e-9) << s;
    EXPECT_TRUE(poses.at(s).linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12)) << s;
  }
  EXPECT_GT(poses.at("l_sole").translation().y(), 0.0);
  EXPECT_LT(poses.at("r_sole").translation().y(), 0.0);
  EXPECT_GT(hi - lo, 1.0);
}

// The foot's collision box contains the rectangle x_range x y_range of each sole frame, on
// its bottom face.
void expect_sole_contains(const urdf::ModelInterface& m, std::pair<double, double> x_range,
                          std::pair<double, double> y_range) {
  for (const std::string s : {"l_", "r_"}) {
    const auto sole = m.getLink(s + "sole");
    ASSERT_TRUE(sole) << s;
    const auto foot = sole->getParent();
    const Eigen::Isometry3d foot_sole =
        to_eigen(sole->parent_joint->parent_to_joint_origin_transform);
    ASSERT_EQ(foot->collision_array.size(), 1u);
    const auto& c = *foot->collision_array.front();
    ASSERT_EQ(c.geometry->type, urdf::Geometry::BOX);
    const auto& b = static_cast<const urdf::Box&>(*c.geometry);
    const Eigen::Vector3d half(b.dim.x / 2, b.dim.y / 2, b.dim.z / 2);
    const Eigen::Isometry3d box_sole = to_eigen(c.origin).inverse() * foot_sole;
    for (const double x : {x_range.first, x_range.second}) {
      for (const double y : {y_range.first, y_range.second}) {
        const Eigen::Vector3d p = box_sole * Eigen::Vector3d(x, y, 0);
        EXPECT_TRUE((p.cwiseAbs() - half).maxCoeff() <= 1e-9) << s << " " << x << " " << y;
        EXPECT_NEAR(p.z(), -half.z(), 1e-9) << s;  // on the bottom face
      }
    }
  }
}

double height(const urdf::ModelInterface& m) {
  const auto [lo, hi] = z_range(m);
  return hi - lo;
}

// Strict XML: no "--" inside a comment (urdfdom accepts it, other parsers do not).
TEST(ModelFiles, CommentsAreWellFormedXml) {
  for (const auto& path : {robot_file, box_file, human_file}) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    ASSERT_FALSE(s.empty()) << path;
    for (size_t open = s.find("<!--"); open != std::string::npos; open = s.find("<!--", open + 4)) {
      const size_t close = s.find("-->", open + 4);
      ASSERT_NE(close, std::string::npos) << path;
      EXPECT_EQ(s.substr(open + 4, close - open - 4).find("--"), std::string::npos) << path;
    }
  }
}

TEST(RobotModel, JointsAndMass) {
  const auto m = load(robot_file);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->getRoot()->name, "root_link");
  expect_joints(*m, robot_joints);
  EXPECT_NEAR(total_mass(*m), 52.0, 3.0);
  expect_inertias(*m);
}

TEST(RobotModel, KinematicOrderingLikeICub) {
  const auto m = load(robot_file);
  ASSERT_TRUE(m);
  auto parent = [&](const std::string& j) { return m->getJoint(j)->parent_link_name; };
  auto child = [&](const std::string& j) { return m->getJoint(j)->child_link_name; };
  auto expect_chain = [&](const std::string& first_parent, const std::vector<std::string>& js,
                          const std::string& last_child) {
    EXPECT_EQ(parent(js.front()), first_parent) << js.front();
    for (size_t i = 0; i + 1 < js.size(); ++i) {
      EXPECT_EQ(child(js[i]), parent(js[i + 1])) << js[i];
    }
    if (!last_child.empty()) {
      EXPECT_EQ(child(js.back()), last_child) << js.back();
    }
  };
  expect_chain("root_link", {"torso_pitch", "torso_roll", "torso_yaw"}, "chest");
  expect_chain("chest", {"neck_pitch", "neck_roll", "neck_yaw"}, "head");
  for (const std::string s : {"l_", "r_"}) {
    expect_chain("chest",
                 {s + "shoulder_pitch", s + "shoulder_roll", s + "shoulder_yaw", s + "elbow",
                  s + "wrist_prosup", s + "wrist_pitch", s + "wrist_yaw"},
                 "");
    expect_chain("root_link",
                 {s + "hip_pitch", s + "hip_roll", s + "hip_yaw", s + "knee", s + "ankle_pitch",
                  s + "ankle_roll"},
                 s + "foot");
    EXPECT_EQ(m->getLink(s + "sole")->getParent()->name, s + "foot");
    EXPECT_EQ(m->getLink(s + "hand")->getParent()->name, child(s + "wrist_yaw"));
  }
}

TEST(RobotModel, HeightFramesAndFeet) {
  const auto m = load(robot_file);
  ASSERT_TRUE(m);
  EXPECT_NEAR(height(*m), 1.25, 0.03);
  expect_frames(*m, {"l_sole", "r_sole", "l_hand", "r_hand"});
  expect_soles_at_bottom(*m);
  const auto poses = zero_pose(*m);
  // Hands hang at the sides, below the shoulders and above the knees.
  for (const char* h : {"l_hand", "r_hand"}) {
    const double z = poses.at(h).translation().z() - poses.at("l_sole").translation().z();
    EXPECT_GT(z, 0.45) << h;
    EXPECT_LT(z, 0.70) << h;
  }
  EXPECT_GT(poses.at("l_hand").translation().y(), 0.0);
  EXPECT_LT(poses.at("r_hand").translation().y(), 0.0);
  // The foot box contains the controller's centre-of-pressure rectangle of the sole frame
  // (the authors' x in [-0.07, 0.12], y in [-0.045, 0.05], and its mirror image).
  expect_sole_contains(*m, {-0.07, 0.12}, {-0.05, 0.05});
}

// The robot's sign conventions, as iCub's; and it stands balanced at zero.
TEST(RobotModel, SignsLikeICubAndBalancedAtZero) {
  const auto m = load(robot_file);
  ASSERT_TRUE(m);
  const auto zero = zero_pose(*m);
  auto moved = [&](const std::string& joint, double q, const std::string& frame) {
    const auto p = link_poses(*m, {{joint, q}});
    return Eigen::Vector3d(p.at(frame).translation() - zero.at(frame).translation());
  };
  EXPECT_GT(moved("torso_pitch", 0.1, "head").x(), 0.0);  // leaning forward
  for (const auto& [p, s] : {std::pair<std::string, double>{"l_", 1.0}, {"r_", -1.0}}) {
    EXPECT_GT(moved(p + "shoulder_pitch", -0.1, p + "hand").x(), 0.0) << p;  // arm forward
    EXPECT_GT(s * moved(p + "shoulder_roll", 0.1, p + "hand").y(), 0.0) << p;  // abduction
    EXPECT_GT(moved(p + "elbow", 0.1, p + "hand").x(), 0.0) << p;  // flexion
    EXPECT_GT(moved(p + "hip_pitch", 0.1, p + "sole").x(), 0.0) << p;  // flexion
    EXPECT_GT(s * moved(p + "hip_roll", 0.1, p + "sole").y(), 0.0) << p;  // abduction
    EXPECT_LT(moved(p + "knee", -0.1, p + "sole").x(), 0.0) << p;  // flexion is negative
  }
  // The centre of mass lies over the centre-of-pressure rectangles of the two soles.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double mass = 0;
  for (const auto& [name, link] : m->links_) {
    if (!link->inertial) continue;
    const auto& o = link->inertial->origin.position;
    c += link->inertial->mass * (zero.at(name) * Eigen::Vector3d(o.x, o.y, o.z));
    mass += link->inertial->mass;
  }
  c /= mass;
  const Eigen::Vector3d sole = zero.at("l_sole").translation();
  EXPECT_GT(c.x() - sole.x(), -0.07);
  EXPECT_LT(c.x() - sole.x(), 0.12);
  EXPECT_LT(std::abs(c.y()), sole.y());
}

TEST(BoxModel, MassHandlesAndOrientation) {
  const auto m = load(box_file);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->getRoot()->name, "box");
  EXPECT_NEAR(total_mass(*m), 4.0, 1e-9);
  expect_joints(*m, {});
  expect_inertias(*m);
  const std::vector<std::string> handles{"robot_left_handle", "robot_right_handle",
                                         "human_left_handle", "human_right_handle"};
  expect_frames(*m, handles);
  const auto poses = zero_pose(*m);
  const auto box = m->getLink("box");
  const Eigen::Vector3d com(box->inertial->origin.position.x, box->inertial->origin.position.y,
                            box->inertial->origin.position.z);
  for (const auto& h : handles) {
    const Eigen::Isometry3d p = poses.at(h);
    // z points into the box, y up.
    EXPECT_GT(p.linear().col(2).dot(com - p.translation()), 0.0) << h;
    EXPECT_NEAR(p.linear().col(1).z(), 1.0, 1e-12) << h;
    EXPECT_NEAR(std::abs(p.linear().col(2).y()), 1.0, 1e-12) << h;  // normal to the side face
    // The grasp point lies on the surface of one of the box's shapes.
    bool on_surface = false;
    for (const auto& c : box->collision_array) {
      const auto& b = static_cast<const urdf::Box&>(*c->geometry);
      const Eigen::Vector3d half(b.dim.x / 2, b.dim.y / 2, b.dim.z / 2);
      const Eigen::Vector3d q = (to_eigen(c->origin).inverse() * p.translation()).cwiseAbs();
      on_surface = on_surface || std::abs((q - half).maxCoeff()) < 1e-9;
    }
    EXPECT_TRUE(on_surface) << h;
  }
  // Robot side at -x, human side at +x; each agent's left hand on its left.
  EXPECT_LT(poses.at("robot_left_handle").translation().x(), 0.0);
  EXPECT_LT(poses.at("robot_right_handle").translation().x(), 0.0);
  EXPECT_GT(poses.at("human_left_handle").translation().x(), 0.0);
  EXPECT_GT(poses.at("human_right_handle").translation().x(), 0.0);
  EXPECT_GT(poses.at("robot_left_handle").translation().y(), 0.0);
  EXPECT_LT(poses.at("robot_right_handle").translation().y(), 0.0);
  EXPECT_LT(poses.at("human_left_handle").translation().y(), 0.0);
  EXPECT_GT(poses.at("human_right_handle").translation().y(), 0.0);
  const auto [lo, hi] = z_range(*m);
  EXPECT_NEAR(hi - lo, 0.20, 1e-9);
}

std::vector<std::string> human_frames() {
  std::vector<std::string> f{"pelvis_imu", "middle_trunk_imu", "upper_trunk_imu", "head_imu"};
  for (const std::string s : {"l_", "r_"}) {
    for (const char* n : {"hand", "sole", "upper_arm_imu", "forearm_imu", "hand_imu",
                          "thigh_imu", "shank_imu", "foot_imu", "shoe_front_ft",
                          "shoe_rear_ft"}) {
      f.push_back(s + n);
    }
  }
  return f;
}

TEST(HumanModel, CommittedSubjectModel) {
  const auto m = load(human_file);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->getRoot()->name, "pelvis");
  expect_joints(*m, human_joints);
  EXPECT_NEAR(total_mass(*m), 75.4, 1e-9);
  EXPECT_NEAR(height(*m), 1.80, 1e-8);  // lengths are written with 9 digits
  expect_inertias(*m);
  expect_frames(*m, human_frames());
  expect_soles_at_bottom(*m);
  const auto poses = zero_pose(*m);
  for (const std::string s : {"l_", "r_"}) {
    const Eigen::Vector3d sole = poses.at(s + "sole").translation();
    const Eigen::Vector3d front = poses.at(s + "shoe_front_ft").translation();
    const Eigen::Vector3d rear = poses.at(s + "shoe_rear_ft").translation();
    EXPECT_NEAR(front.z(), sole.z(), 1e-12);
    EXPECT_NEAR(rear.z(), sole.z(), 1e-12);
    EXPECT_GT(front.x(), sole.x());
    EXPECT_LT(rear.x(), sole.x());
  }
  // The shoe contains the centre-of-pressure rectangle of the paper scenario's person.
  expect_sole_contains(*m, {-0.10, 0.14}, {-0.045, 0.045});
}

// The documented sign conventions of the human model: a small positive angle of each joint
// moves the segment the anatomical way, on both sides.
TEST(HumanModel, PositiveAnglesAreAnatomical) {
  const auto m = load(human_file);
  ASSERT_TRUE(m);
  const auto zero = zero_pose(*m);
  auto moved = [&](const std::string& joint, const std::string& frame) {
    const auto p = link_poses(*m, {{joint, 0.1}});
    return Eigen::Vector3d(p.at(frame).translation() - zero.at(frame).translation());
  };
  auto normal = [&](const std::string& joint, const std::string& frame) {
    return Eigen::Vector3d(link_poses(*m, {{joint, 0.1}}).at(frame).linear().col(2));
  };
  EXPECT_GT(moved("lumbar_pitch", "head").x(), 0.0);  // flexion: forward
  EXPECT_GT(moved("thorax_pitch", "head").x(), 0.0);
  EXPECT_LT(moved("lumbar_roll", "head").y(), 0.0);   // bending right
  EXPECT_GT(moved("neck_pitch", "head_imu").z(), -1.0);
  EXPECT_LT(moved("neck_pitch", "head_imu").z(), 0.0);  // forehead goes down
  EXPECT_GT(moved("lumbar_yaw", "upper_trunk_imu").y(), 0.0);  // turning left
  for (const auto& [p, s] : {std::pair<std::string, double>{"l_", 1.0}, {"r_", -1.0}}) {
    EXPECT_GT(moved(p + "shoulder_pitch", p + "hand").x(), 0.0) << p;  // flexion: forward
    EXPECT_GT(s * moved(p + "shoulder_roll", p + "hand").y(), 0.0) << p;  // abduction
    EXPECT_GT(moved(p + "elbow", p + "hand").x(), 0.0) << p;
    EXPECT_GT(moved(p + "hip_pitch", p + "sole").x(), 0.0) << p;  // flexion: forward
    EXPECT_GT(s * moved(p + "hip_roll", p + "sole").y(), 0.0) << p;  // abduction
    EXPECT_LT(moved(p + "knee", p + "sole").x(), 0.0) << p;  // flexion: backward
    EXPECT_LT(moved(p + "ankle_pitch", p + "shoe_front_ft").z(), 0.0) << p;  // toes down
    // Inversion: the sole faces the other foot, so its z axis (up) tilts outwards.
    EXPECT_GT(s * normal(p + "ankle_roll", p + "sole").y(), 0.0) << p;
    // Internal rotation: the toes turn towards the other foot.
    EXPECT_LT(s * moved(p + "hip_yaw", p + "shoe_front_ft").y(), 0.0) << p;
    // Pronation with the arm hanging: the palm turns backwards.
    EXPECT_LT(link_poses(*m, {{p + "forearm_prosup", 0.1}}).at(p + "hand").translation().x() -
                  link_poses(*m, {{p + "forearm_prosup", 0.1}}).at(p + "forearm").translation().x(),
              0.0)
        << p;
    // Wrist flexion: the fingers move towards the palm (towards the body).
    EXPECT_LT(s * moved(p + "wrist_pitch", p + "hand").y(), 0.0) << p;
  }
}

}  // namespace
