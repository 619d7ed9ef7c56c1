// Random sequential insertion: spheres placed one after another at uniformly random positions
// in a box, each rejected and redrawn if it would overlap one already placed (a hash grid of
// cell 2 R_max keeps it linear in N). Used by the cases that pour a bed (settling,
// fluidization); GSL's MT19937 makes a seed give the same positions on any machine.
#pragma once

#include <vector>

#include <gsl/gsl_rng.h>

#include "core/types.hpp"

namespace cascade {

// Centres for spheres of `diameters` (largest first is easiest) in [0, box]; throws InputError
// when the spheres fill more than 0.3 of the box or cannot be placed.
std::vector<Vec3> random_sequential_positions(const std::vector<double>& diameters, const Vec3& box, gsl_rng* rng);

}  // namespace cascade
