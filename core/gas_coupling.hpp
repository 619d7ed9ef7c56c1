// Coupling stage between the particles and the gas (model.md §3): porosity from the particles,
// the gas velocity, porosity and pressure gradient at each particle, the Di Felice drag and the
// pressure-gradient force on it, and their reaction deposited back on the gas faces with the
// same cloud-in-cell weights (core/gas_grid.hpp), so that the momentum the particles receive is
// exactly what the gas loses (test gas/coupling_conserves_momentum).
#pragma once

#include <vector>

#include "core/gas_state.hpp"
#include "core/particles.hpp"

namespace cascade {

// The fluid forces on each particle at one DEM evaluation [N].
struct FluidForces {
    std::vector<Vec3> drag;
    std::vector<Vec3> pressure_gradient;
    std::vector<Vec3> gas_velocity;  // u at the particle [m/s]
    std::vector<double> porosity;    // ε at the particle [-]
};

// Porosity at the cell centres and at the faces: 1 - (particle volume deposited with the node
// set's weights) / (the node's share of the box), for every node set, not below `minimum`
// (GasSettings::minimum_porosity). Boundary faces take the porosity of the cell they bound.
void update_porosity(GasState& gas, const Particles& particles, double minimum);

// Forces on every particle moving with `particle_velocity`, from the gas as it is now.
void compute_fluid_forces(const GasState& gas, const GasSettings& settings, const Particles& particles,
                          const std::vector<Vec3>& particle_velocity, FluidForces& forces);

// Add the impulse of `forces` over `duration` [s] to the gas's per-face accumulators (where it
// goes to the walls for a component without interior faces).
void deposit_reaction(GasState& gas, const Particles& particles, const FluidForces& forces, double duration);

// Pressure gradient at the interior faces of `axis` [Pa/m] (the full face array; boundary faces
// hold the one-sided gradient at the outlet, zero at walls and inlet).
std::vector<double> pressure_gradient_at_faces(const GasState& gas, int axis);

}  // namespace cascade
