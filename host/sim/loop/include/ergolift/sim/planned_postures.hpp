#pragma once
// A lift through the planner's postures (`ergolift sim --references FILE`) takes of the
// references file (scenario/references.hpp) more than the controller does: the box's pose
// and both agents' base poses and joints at each height, the heights rising evenly (the
// built-in motions travel the postures as evenly spaced nodes of one path), at least two.
#include <string>
#include <string_view>
#include <vector>

#include "ergolift/scenario/references.hpp"

namespace ergolift::sim {

using PlannedPosture = scenario::ReferencePosture;
using PlannedAgent = scenario::AgentReference;

inline std::vector<PlannedPosture> read_planned_postures(const std::string& path,
                                                         const std::vector<std::string_view>& robot_joints,
                                                         const std::vector<std::string_view>& human_joints,
                                                         std::string_view scenario = {}) {
  const scenario::ReferencesRequest request{robot_joints, human_joints, /*poses=*/true, /*min_postures=*/2,
                                            /*even_heights=*/true, scenario};
  return scenario::read_references(path, request).postures;
}

}  // namespace ergolift::sim
