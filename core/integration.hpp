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
//
// The kicks are compensated (TwoSum): velocity + velocity_residual is the exact sum of the
// applied impulses, which is what the ledger's kinetic energy sees. Each kick also writes the
// records the force stage reads (core/sphere_records.hpp) and the kick (dt/2) F/m it applied,
// which the next evaluation needs twice: v^n = v^{n+1/2} - (dt/2) F^n/m to book the last forces
// at, and v^{n+1} ≈ v^{n+1/2} + (dt/2) F^n/m for the damping.
#pragma once

#include <cmath>
#include <vector>

#include "core/particles.hpp"
#include "core/sphere_records.hpp"
#include "core/walls.hpp"

namespace cascade {

struct FluidForces;  // core/gas_coupling.hpp

// The work of the per-sphere forces of the last evaluation over their two half kicks,
// dt Σ F_i·v_i^n, booked by the first half kick of the next step (it has v^n in hand) [J].
struct SphereForceWork {
    Energy gravity = 0;            // F_i = m_i g
    Energy drag = 0;               // the drag of `fluid`
    Energy pressure_gradient = 0;  // the pressure-gradient force of `fluid`
};

struct KickSettings {
    double dt = 0;                        // [s]
    Vec3 gravity = Vec3::Zero();          // [m/s²]
    const FluidForces* fluid = nullptr;   // the last evaluation's fluid forces (coupled runs)
    bool vectorised = false;              // AVX2 (core/integration_avx2.cpp); the same bits either way
};

// The first half kick of a step with the last evaluation's F^n, T^n (kept in the records as
// kicks), the drift of spheres and walls, and the records for the evaluation at r^{n+1}: its
// accumulators start at m g and zero torque. Returns whether some sphere has moved more than
// √limit2 from `reference` (the positions of the last neighbour rebuild; null: none).
bool first_half_kick_and_drift(Particles& particles, SphereRecords& records, std::vector<Wall>& walls,
                               const KickSettings& settings, const Vec3* reference, double limit2,
                               SphereForceWork& booked);

// What the second half kick found, for Simulation::check: the first sphere (lowest index) with a
// non-finite position, velocity or spin, whose centre is outside [low, high], or that moves more
// than half its radius in one step (-1: none).
struct KickGuards {
    Vec3 low = Vec3::Constant(-HUGE_VAL), high = Vec3::Constant(HUGE_VAL);  // the domain [m]
    long non_finite = -1, outside = -1, too_fast = -1;
};

// After an evaluation: the totals F = gravity + contacts (+ fluid), T = contacts + rolling into
// the particles, and their kicks (dt/2) F/m, (dt/2) T/I into the records; with `kick`, the
// second half kick v^{n+1} = v^{n+1/2} + (dt/2) F^{n+1}/m is applied and `guards` filled.
void finish_evaluation(Particles& particles, SphereRecords& records, const KickSettings& settings, bool kick,
                       KickGuards& guards);

// Records for an evaluation at the particles' present state (the first of a run, and after a
// checkpoint is read): drift velocities v, kicks from the stored totals, accumulators reset.
void write_records(const Particles& particles, SphereRecords& records, double dt, const Vec3& gravity);

// The positions in the records again (after the periodic wrap moved some spheres).
void write_positions(const Particles& particles, SphereRecords& records);

}  // namespace cascade
