// The per-sphere records the force stage reads and writes, packed so that one sphere's data
// for the contact kernel is one or two cache lines (and, in the vectorised kernel, four loads
// that transpose into lanes). The kicks write them (core/integration.hpp); Particles stays the
// state of the run, in the user's order and units.
#pragma once

#include <cstdint>
#include <vector>

namespace cascade {

// Where a sphere is, for the contact search of every evaluation.
struct alignas(32) SpherePosition {
    double x, y, z;   // r^{n+1} [m]
    double radius;    // R [m]
};

// What the contact law reads of a sphere at the evaluation of r^{n+1}.
struct alignas(64) SphereKinematics {
    double vx, vy, vz, mass;             // drift velocity v^{n+1/2} [m/s], m [kg]
    double wx, wy, wz, inverse_inertia;  // drift spin ω^{n+1/2} [rad/s], 1/I [1/(kg m²)]
    double kx, ky, kz, radius;           // kick (dt/2) F^n/m of the last evaluation [m/s], R [m]
    double qx, qy, qz, inverse_radius;   // spin kick (dt/2) T^n/I [rad/s], 1/R [1/m]
};

// A force or torque accumulated over the contacts of one evaluation (x, y, z; the fourth
// component is padding so that a record is one 32-byte vector).
struct alignas(32) SphereLoad {
    double x, y, z, unused;
};

struct SphereRecords {
    std::vector<SpherePosition> position;
    std::vector<SphereKinematics> kinematics;
    std::vector<SphereLoad> force;           // gravity and the contacts [N]
    std::vector<SphereLoad> torque;          // the contacts' tangential forces [N m]
    std::vector<SphereLoad> rolling_torque;  // the rolling friction's [N m]
    std::vector<std::uint32_t> live_contacts;  // touching contacts of each sphere (rolling runs)

    void resize(std::size_t n) {
        position.resize(n);
        kinematics.resize(n);
        force.resize(n);
        torque.resize(n);
        rolling_torque.resize(n);
        live_contacts.resize(n);
    }
};

}  // namespace cascade
