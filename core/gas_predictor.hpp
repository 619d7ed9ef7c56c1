// Gas momentum predictor (first stage of the projection method; Kim & Moin 1985, J. Comput.
// Phys. 59:308): with the porosity of the new step ε^{k+1} and the pressure of the old one,
//   u* = u^k + Δt [ (3/2) N^k - (1/2) N^{k-1} + (-∇p^k + S)/(ρ_f ε) + g ],
//   N = -(u·∇)u + ν_f ∇²u   (advective form, central differences: second order in space),
//   S = -(impulse the particles' drag and pressure-gradient forces received)/(Δt V_cell),
// the reaction of the coupling (core/gas_coupling.hpp). The viscous term is μ_f ε ∇²u/(ρ_f ε):
// ∇·(ε τ) with the gradients of ε neglected, the usual reading in CFD-DEM (Zhou et al. 2010).
// The pressure-gradient force's reaction S_pg ≈ (1-ε)∇p makes -∇p + S_pg the -ε∇p of model A.
// Boundaries: side walls no-slip (ghost = -interior) or free-slip (ghost = interior) and no
// penetration; the distributor at z = 0: ε w = U, no tangential velocity; the outlet at z = Lz:
// zero normal gradient of every component, p = 0.
#pragma once

#include <array>
#include <vector>

#include "core/gas_state.hpp"

namespace cascade {

// The faces whose velocity the gas step computes: interior faces, and the outlet's w faces.
bool updated_face(const GasGrid& grid, int axis, int i, int j, int k);

// Advective and viscous accelerations at every updated face of `axis` [m/s²] (zero elsewhere).
void momentum_terms(const GasState& gas, const GasSettings& settings, int axis, std::vector<double>& advection,
                    std::vector<double>& viscous);

// Set the prescribed boundary velocities: no penetration at the side walls, w = U/ε at the inlet.
void apply_velocity_boundaries(GasState& gas, double superficial_velocity);

}  // namespace cascade
