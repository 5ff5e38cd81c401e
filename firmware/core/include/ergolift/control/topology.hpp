#pragma once
// How the agents of a scenario touch each other: the constexpr contact table that the code
// generator emits into scenario.hpp, and that the coupled dynamics read at compile time.
#include <cstdint>

namespace ergolift::control {

enum class Agent : std::uint8_t { robot = 0, human = 1, object = 2 };
enum class ContactKind : std::uint8_t { foot = 0, grasp = 1 };

struct ContactTopology {
  ContactKind kind;
  Agent agent;        // the agent whose frame touches (robot or human)
  int frame;          // its frame index
  int object_frame;   // grasp: the handle frame on the object; foot: -1
};

}  // namespace ergolift::control
