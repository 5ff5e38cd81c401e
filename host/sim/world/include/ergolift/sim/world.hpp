#pragma once
// The simulated world of `ergolift sim`, built from the model IR and the scenario.
//
// What MuJoCo simulates:
//   - the robot: a floating-base multibody (ergolift_mjcf, massless links merged), with one
//     torque motor per IR joint (gear 1, ctrlrange = ±effort limit; the scenario's held
//     joints are already frozen in the IR);
//   - the ground: a plane at z = 0; each robot foot contact gets a box geom whose bottom face
//     is the scenario's sole rectangle in the contact frame (thickness foot_thickness above
//     it). Feet collide with the ground only. Friction (condim 4): sliding = the contact's
//     friction, torsional = its torsional_friction; the plane's friction is set below every
//     foot's so that MuJoCo's max rule picks the foot's. solref/solimp, the cones'
//     shape and impratio: WorldOptions;
//   - the box: a free body without geoms (it is held only through the grasps);
//   - each robot grasp: a soft weld (<equality><weld>) between the hand's MuJoCo body and
//     the box, anchored at the handle frame, holding the hand–box relative pose of the
//     initial state (no initial violation). A grasp with `hold: point` gets the weld's
//     torquescale = WorldOptions::point_hold_torquescale (0: its rotational rows vanish and
//     the hand turns freely about the anchor, as the controller assumes; MuJoCo 2.2.2's
//     connect would take its second anchor from qpos0, which is not the scene's initial
//     state), and its anchor is the hand frame's origin, the point whose acceleration the
//     controller constrains: the scene leaves it up to 15 mm off the handle, and with the
//     anchor at the handle that offset alone let a grasp pull instead of squeeze and a
//     robot foot leave the ground in the lift (host/sim/loop/README.md). With a
//     torquescale of 0.1 the hand's small rotational stiffness, which the controller does
//     not model, put 30 N between the robot's planned and simulated grasp forces within
//     0.5 s of the lift, and the robot tipped;
//   - each human grasp: a mocap body that the loop moves to the person's hand frame, welded
//     to the box the same way. The person is not simulated: their configuration comes from
//     the motion; only their hands act on the box, kinematically, through these welds.
//
// Weld softness. MuJoCo's solref = (time constant τ, damping ratio ζ) sets the reference
// acceleration of a constraint residual r: a_ref = −b ṙ − k r with b = 2/(d_max τ) and
// k = d(r)/(d_max² τ² ζ²), d from solimp. A residual therefore decays like a critically
// damped spring with time constant τ (default 0.01 s, five timesteps); on the 4 kg box this
// is a translational stiffness of about m k ≈ 4 · 1/(0.01²) · 0.95 ≈ 4·10⁴ N/m.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/sim/mujoco_model.hpp"

namespace ergolift::sim {

struct WorldOptions {
  double timestep = 0.001;                          // s
  double foot_thickness = 0.02;                     // m, foot box height above the sole
  std::array<double, 2> foot_solref{0.005, 1.0};    // s, damping ratio
  std::array<double, 5> foot_solimp{0.9, 0.95, 0.001, 0.5, 2.0};
  std::array<double, 2> weld_solref{0.01, 1.0};     // s, damping ratio: robot grasps
  std::array<double, 2> human_weld_solref{0.01, 1.0};  // the person's grasps (their arms'
                                                      // compliance: a larger time constant
                                                      // is a softer grip)
  std::array<double, 5> weld_solimp{0.9, 0.95, 0.001, 0.5, 2.0};
  double point_hold_torquescale = 0.0;  // rotational weight of a point hold's weld
  double initial_penetration = 1e-6;    // m, the robot's soles below the ground at the start
  // Friction. MuJoCo's soft contacts let a sole under a tangential load creep; with its
  // default pyramidal cones the robot's feet crept about 7 mm per squat of the long run and
  // after 126 s of cycles its arms had opened until it fell. Elliptic cones with friction
  // rows `impratio` times stiffer than the normal's: 0.6 mm over six cycles (34 mm before).
  bool elliptic_cones = true;
  double impratio = 10.0;
};

// The state the world starts from (the robot at rest, the box, the person's hand poses).
struct WorldInitialState {
  Eigen::Vector3d p_robot = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_robot = Eigen::Matrix3d::Identity();
  Eigen::VectorXd s_robot;                          // per IR joint of the robot
  Eigen::Vector3d p_object = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_object = Eigen::Matrix3d::Identity();
  std::vector<Eigen::Isometry3d> X_I_human_hand;    // per human grasp, in scenario order
};

// One grasp of the scenario as simulated.
struct GraspWeld {
  std::string contact;      // scenario contact name
  int contact_index = -1;   // in the scenario's contact list
  bool robot = true;        // robot hand (else the person's, through a mocap body)
  int equality = -1;        // MuJoCo equality id
  int hand_body = -1;       // MuJoCo body (the robot's hand body or the mocap body)
  int mocap = -1;           // mocap index (human grasps)
  int handle_site = -1;     // the handle frame's site on the box
  Eigen::Vector3d normal_O = Eigen::Vector3d::UnitZ();  // into the box, handle frame
};

// The ground's push on one robot foot, from MuJoCo's contacts.
struct FootContact {
  std::string contact;
  int contact_index = -1;
  int geom = -1;
  double normal_force = 0.0;                            // N, sum over contact points
  Eigen::Vector3d force = Eigen::Vector3d::Zero();      // world, on the foot
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();        // world (valid if normal_force > 0)
  std::array<Eigen::Vector2d, 4> corners;               // sole rectangle corners, world xy
};

class World {
 public:
  // irs: the scenario's IRs (codegen::build_scenario_ir); throws std::runtime_error or
  // std::invalid_argument naming what is wrong.
  World(const scenario::Scenario& scenario, const std::vector<codegen::ModelIR>& irs,
        const WorldInitialState& initial, const WorldOptions& options = {});

  const std::string& xml() const { return xml_; }
  const mjModel* model() const { return m_.get(); }
  mjData* data() { return d_.get(); }
  double time() const { return d_->time; }

  // Robot joint torques (per IR joint), written to the motors (MuJoCo clamps to ctrlrange).
  void set_robot_torques(const Eigen::Ref<const Eigen::VectorXd>& tau);
  // The person's hand poses, per human grasp (moves the mocap bodies).
  void set_human_hands(const std::vector<Eigen::Isometry3d>& X_I_hand);
  void step();  // one mj_step; the measurements below refer to the state it started from

  // Robot and box state: pose and mixed velocity [ṗ_IB; ω_IB (inertial); ṡ].
  void robot_state(Eigen::Vector3d& p_IB, Eigen::Matrix3d& R_IB, Eigen::VectorXd& s,
                   Eigen::VectorXd& nu) const;
  void object_state(Eigen::Vector3d& p_IB, Eigen::Matrix3d& R_IB, Eigen::VectorXd& nu) const;
  Eigen::Vector3d robot_com() const;
  double robot_root_height() const;

  const std::vector<GraspWeld>& grasps() const { return grasps_; }
  // The wrench [f; n] that grasp g's weld applied to the box in the last step, at the handle
  // frame origin, inertial axes.
  Eigen::Matrix<double, 6, 1> grasp_wrench_on_object(int g) const;
  Eigen::Vector3d handle_position(int g) const;
  Eigen::Matrix3d handle_rotation(int g) const;
  // The ground's push on each robot foot in the last step.
  std::vector<FootContact> robot_feet() const;
  const Eigen::VectorXd& effort_limits() const { return effort_; }

  // Faults the world can suffer (`ergolift sim --inject`): a person's hand letting go of
  // its handle (its weld off: grasp g of grasps()), and the box heavier than the
  // controller's model (its mass and inertia scaled to `mass` kg).
  void release_grasp(int g);
  void set_object_mass(double mass);
  double object_mass() const;

 private:
  std::string xml_;
  MjModelPtr m_;
  MjDataPtr d_;
  MujocoAgentIndex robot_, object_;
  Eigen::VectorXd effort_;
  std::vector<int> actuator_;  // per robot IR joint
  std::vector<GraspWeld> grasps_;
  std::vector<FootContact> feet_;
  std::vector<std::array<double, 4>> sole_;  // x0 x1 y0 y1 per foot
};

}  // namespace ergolift::sim
