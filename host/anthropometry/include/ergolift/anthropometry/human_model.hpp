#pragma once
// A 29-DoF human model of simple shapes scaled from de Leva's (1996) tables, written as URDF.

#include <string>

#include "ergolift/anthropometry/de_leva.hpp"

namespace ergolift::anthropometry {

struct HumanParameters {
  double height_m = 1.80;  // sole to the top of the head, standing
  double mass_kg = 75.4;
  Sex sex = Sex::male;
};

// Plausible ranges accepted by human_urdf().
inline constexpr double min_height_m = 1.2;
inline constexpr double max_height_m = 2.2;
inline constexpr double min_mass_kg = 30.0;
inline constexpr double max_mass_kg = 200.0;

// The URDF text of the model. Deterministic: the same parameters give the same bytes.
// Segment masses are written in whole milligrams and add up to mass_kg rounded to 1 mg.
// Preconditions: parameters within the ranges above.
std::string human_urdf(const HumanParameters& parameters);

}  // namespace ergolift::anthropometry
