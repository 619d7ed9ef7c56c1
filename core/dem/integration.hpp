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
// The kicks are compensated (TwoSum): velocity + residual is the exact sum of the applied
// impulses, which is what the ledger's kinetic energy sees. They work on the sphere records
// (core/dem/sphere_records.hpp), the state of the run, and keep the kick (dt/2) F/m they apply, which
// the next evaluation needs twice: v^n = v^{n+1/2} - (dt/2) F^n/m to book the last forces at, and
// v^{n+1} ≈ v^{n+1/2} + (dt/2) F^n/m for the damping.
#pragma once

#include <cmath>
#include <vector>

#include "core/compensated_sum.hpp"
#include "core/dem/particles.hpp"
#include "core/dem/sphere_records.hpp"
#include "core/dem/walls.hpp"

namespace cascade {

struct FluidForces;  // core/gas/gas_coupling.hpp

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
    bool vectorised = false;              // AVX2 (core/dem/integration_avx2.cpp); the same bits either way
};

// Running sums of the first half kick over ranges of spheres (in increasing order).
struct KickSums {
    CompensatedSum gravity, drag, pressure_gradient;  // Σ F_i·v_i^n
    bool moved = false;  // some sphere moved more than √limit2 from its reference position
    SphereForceWork work(double dt) const {
        return {dt * gravity.value(), dt * drag.value(), dt * pressure_gradient.value()};
    }
};

// The first half kick of a step with the last evaluation's F^n, T^n (kept in the records as
// kicks) and the drift, for spheres [begin, end); and the records for the evaluation at r^{n+1}:
// its accumulators start at m g and zero torque. `reference`: the positions of the last neighbour
// rebuild (null: no test).
void first_half_kick_and_drift(SphereRecords& records, const KickSettings& settings, std::size_t begin,
                               std::size_t end, const Vec3* reference, double limit2, KickSums& sums);
// Walls move with their prescribed velocities: point += dt V.
void drift_walls(std::vector<Wall>& walls, double dt);

// What the second half kick found, for Simulation::check: the first sphere (lowest index) with a
// non-finite position, velocity or spin, whose centre is outside [low, high], or that moves more
// than half its radius in one step (-1: none).
struct KickGuards {
    Vec3 low = Vec3::Constant(-HUGE_VAL), high = Vec3::Constant(HUGE_VAL);  // the domain [m]
    long non_finite = -1, outside = -1, too_fast = -1;
    void reset() { non_finite = outside = too_fast = -1; }
};

// The next step's drift, tested ahead by the second half kick: it computes r^{n+2} = r^{n+1} +
// dt v^{n+3/2} with the operations the next first half kick will make, so the neighbour list
// knows before that step whether it must be rebuilt (and the step can be streamed when not).
struct NextDrift {
    const Vec3* reference = nullptr;  // the positions of the last rebuild
    double limit2 = 0;
    bool moved = false;
};

// After an evaluation, for spheres [begin, end): the totals F = gravity + contacts (+ fluid),
// T = contacts + rolling, and their kicks (dt/2) F/m, (dt/2) T/I; with `kick`, the second half
// kick v^{n+1} = v^{n+1/2} + (dt/2) F^{n+1}/m, the guards and (with `next`) the next drift's test.
void finish_evaluation(SphereRecords& records, const KickSettings& settings, bool kick, std::size_t begin,
                       std::size_t end, KickGuards& guards, NextDrift* next);

// The records of the particles' state (the start of a run, a checkpoint read): positions,
// velocities and spins with their residuals, the totals F, T and their kicks (zero before the
// first evaluation), the accumulators reset for an evaluation.
void write_records(const Particles& particles, SphereRecords& records, double dt, const Vec3& gravity);

// The particles' state from the records: positions, velocities, spins, their residuals, and the
// last evaluation's totals (Simulation::particles).
void read_records(const SphereRecords& records, Particles& particles);

// One sphere's state as read_records gives it, read from its records alone: for an observer that
// follows a few spheres every step without copying all of them (Simulation::sphere).
struct SphereState {
    Vec3 position;          // [m]
    Vec3 velocity;          // [m/s]
    Vec3 angular_velocity;  // [rad/s]
    Vec3 force;             // total of the last evaluation [N]
    Vec3 torque;            // total of the last evaluation [N m]
    double mass;            // [kg]
};
SphereState read_record(const SphereRecords& records, std::size_t i);

}  // namespace cascade
