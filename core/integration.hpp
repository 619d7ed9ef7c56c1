// Integration stage: kick-drift-kick (velocity Verlet) for translation and rotation of spheres.
//
//   v^{n+1/2} = v^n + (dt/2m) F^n,        ω^{n+1/2} = ω^n + (dt/2I) T^n
//   r^{n+1}   = r^n + dt v^{n+1/2}         (walls: point += dt V_wall)
//   F^{n+1}, T^{n+1} evaluated at r^{n+1} with v^{n+1/2}, ω^{n+1/2}
//   v^{n+1}   = v^{n+1/2} + (dt/2m) F^{n+1}, likewise ω
//
// Spheres need no orientation: the Table 1 law depends only on positions, velocities, spins
// and the tangential history. Symplectic for the conservative part (Hairer, Lubich & Wanner,
// Geometric Numerical Integration, 2nd ed., §I.3), second order.
#pragma once

#include <vector>

#include "core/particles.hpp"
#include "core/walls.hpp"

namespace cascade {

// v += h F/m, ω += h T/I with the stored totals.
void half_kick(Particles& particles, double half_dt);

// r += dt v for the particles, point += dt V for the walls.
void drift(Particles& particles, std::vector<Wall>& walls, double dt);

}  // namespace cascade
