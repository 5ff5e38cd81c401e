#include "ergolift/codegen/summary.hpp"

#include "ergolift/contract/qp_sizes.hpp"

#include <filesystem>
#include <iomanip>

#include "ergolift/codegen/emitter.hpp"

namespace ergolift::codegen {

void print_summary(std::ostream& out, const scenario::Scenario& scenario,
                   const std::vector<ModelIR>& models) {
  const auto flags = out.flags();
  out << "scenario " << scenario.name << " ("
      << std::filesystem::path(scenario.path).filename().string() << ")\n";
  int nv = 0, n_torques = 0;
  double mass = 0.0;
  for (const auto& ir : models) {
    int massless = 0;
    for (const auto& b : ir.bodies) massless += b.inertia.mass == 0.0 ? 1 : 0;
    out << "  " << std::left << std::setw(7) << ir.name << std::right << " "
        << std::filesystem::path(ir.urdf_path).filename().string() << "\n"
        << "          base " << ir.base_link << (ir.floating_base ? " (floating)" : " (fixed)")
        << ", driven joints " << ir.n_joints() << ", held joints " << ir.held_joints.size()
        << ", nv " << ir.nv() << ", bodies " << ir.bodies.size() << " (" << massless
        << " massless), frames " << ir.frames.size() << ", mass " << std::fixed
        << std::setprecision(3) << ir.total_mass() << " kg\n";
    out.flags(flags);
    nv += ir.nv();
    mass += ir.total_mass();
    if (ir.name != "object") n_torques += ir.n_joints();
  }
  out << "  coupled: nv " << nv << ", torques " << n_torques << ", mass " << std::fixed
      << std::setprecision(3) << mass << " kg\n";
  out.flags(flags);
  out << "  contacts " << scenario.contacts.size() << ":\n";
  for (const auto& c : scenario.contacts) {
    out << "    " << std::left << std::setw(22) << c.name << std::right << " "
        << (c.kind == control::ContactKind::foot ? "foot " : "grasp") << " " << c.agent << "/" << c.frame
        << " -> "
        << (c.kind == control::ContactKind::foot ? std::string("ground")
                                        : c.other_agent + "/" + c.other_frame)
        << "  mu " << c.friction << ", min normal " << c.min_normal_force << " N\n";
  }
  const control::QpSizes qp = control::qp_sizes(static_cast<int>(scenario.contacts.size()));
  out << "  QP: " << qp.variables << " variables (contact wrenches), " << qp.equalities
      << " equalities (force tasks), " << qp.inequalities << " inequalities (contact cones)\n";
}

}  // namespace ergolift::codegen
