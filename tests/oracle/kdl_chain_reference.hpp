#pragma once
// Orocos KDL on a serial chain, behind an interface without Eigen types.
//
// Debian's liborocos-kdl is built for generic x86-64 (Eigen aligns to 16 bytes) while this
// project builds with -march=native (Eigen aligns to up to 64 bytes), so Eigen objects
// cannot cross between the two. This part is built as its own shared library, for generic
// x86-64, with hidden symbols; only plain arrays cross the interface.
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ergolift::oracle {

struct KdlSegmentSpec {
  std::string name;
  bool revolute = true;                 // else prismatic
  std::array<double, 3> joint_origin{};  // in the parent segment's tip frame
  std::array<double, 3> joint_axis{};    // in the parent segment's tip frame
  std::array<double, 16> X_tip{};        // tip pose at q = 0 in the parent's tip, row-major
  double mass = 0.0;
  std::array<double, 3> p_BC{};          // centre of mass in the tip frame
  std::array<double, 6> I_C{};           // about the CoM, tip axes: xx yy zz xy xz yz
};

struct KdlResults {
  std::vector<double> M;             // n × n, row-major (ChainDynParam::JntToMass)
  std::vector<double> coriolis;      // C(q, q̇) q̇ (ChainDynParam::JntToCoriolis)
  std::vector<double> gravity;       // ChainDynParam::JntToGravity
  std::vector<double> J;             // 6 × n row-major, [v; ω] of the tip, base axes
  std::array<double, 16> X_tip{};    // tip pose in the base, row-major
};

class __attribute__((visibility("default"))) KdlChainReference {
 public:
  // segments: one per joint, then a fixed tip segment at X_tip_fixed (row-major 4×4).
  KdlChainReference(const std::vector<KdlSegmentSpec>& segments,
                    const std::array<double, 16>& X_tip_fixed,
                    const std::array<double, 3>& gravity);
  ~KdlChainReference();
  KdlResults compute(const std::vector<double>& q, const std::vector<double>& qdot) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ergolift::oracle
