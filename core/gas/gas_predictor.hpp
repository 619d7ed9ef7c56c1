// Gas momentum predictor (first stage of the projection method; Kim & Moin 1985, J. Comput.
// Phys. 59:308): with the porosity of the new step ε^{k+1} and the pressure of the old one,
//   u* = u^k + Δt [ (3/2) N^k - (1/2) N^{k-1} + (-∇p^k + S)/(ρ_f ε) + g ],
//   N = A u + ν_f ∇²u,
// with the convective term A u in one of two forms (GasSettings::convection), both central and
// second order in space:
//   advective:       A u = -(u·∇)u;
//   skew-symmetric:  A u_f = -(1/ε_f) [ Σ_b (F_b+ (u_b+ - u_f) - F_b- (u_b- - u_f)) / (2 h_b)
//                                       + ½ u_f (∂ε_f/∂t + Σ_b (F_b+ - F_b-) / h_b) ],
//   where F_b± is the gas volume flux εu through the ±b side of face f's control volume (the mean
//   of the two fluxes there) and u_b± the neighbouring values of the same component. Its
//   interior terms cancel pairwise in Σ_f m_f u_f A u_f, and the last term makes the kinetic
//   energy the porosity change moves, ½ ρ_f u² ∂ε/∂t V, cancel too: the convective term only
//   carries kinetic energy through the boundaries (Verstappen & Veldman 2003, J. Comput. Phys.
//   187:343, for constant density; Morinishi et al. 1998, J. Comput. Phys. 143:90, on the
//   staggered grid). The advective form does not conserve it: the gas ledger's
//   numerical_advection measures what it makes (core/gas/gas_state.hpp).
//   S = -(impulse the particles' drag and pressure-gradient forces received)/(Δt V_cell),
// the reaction of the coupling (core/gas/gas_coupling.hpp). The viscous term is μ_f ε ∇²u/(ρ_f ε):
// ∇·(ε τ) with the gradients of ε neglected, the usual reading in CFD-DEM (Zhou et al. 2010).
// The pressure-gradient force's reaction S_pg ≈ (1-ε)∇p makes -∇p + S_pg the -ε∇p of model A.
// Boundaries: side walls no-slip (ghost = -interior) or free-slip (ghost = interior) and no
// penetration; the distributor at z = 0: ε w = U, no tangential velocity; the outlet at z = Lz:
// zero normal gradient of every component, p = 0.
#pragma once

#include <array>
#include <vector>

#include "core/gas/gas_state.hpp"

namespace cascade {

// The faces whose velocity the gas step computes: interior faces, and the outlet's w faces.
bool updated_face(const GasGrid& grid, int axis, int i, int j, int k);

// Call visit(axis, i, j, k, face index, index along the axis) for every face of every component,
// boundary faces included, in the arrays' order.
template <class Visit>
void for_each_face(const GasGrid& g, Visit&& visit) {
    for (int a = 0; a < 3; ++a) {
        const int extent[3] = {g.n[0] + (a == 0), g.n[1] + (a == 1), g.n[2] + (a == 2)};
        for (int k = 0; k < extent[2]; ++k)
            for (int j = 0; j < extent[1]; ++j)
                for (int i = 0; i < extent[0]; ++i) visit(a, i, j, k, g.face(a, i, j, k), a == 0 ? i : a == 1 ? j : k);
    }
}

// Convective and viscous accelerations at every updated face of `axis` [m/s²] (zero elsewhere).
// The skew-symmetric form reads ∂ε_f/∂t as (gas.face_porosity - previous_face_porosity) / gas_dt.
// `boundary_power`: the kinetic energy the convective term's fluxes carry in through the
// boundaries per time, -Σ ρ_f A F_out u_f u_g / 2 over the sides of the faces' control volumes
// whose neighbour g is not a computed face (the distributor's faces and the ghosts beyond the
// outlet and the walls) [W]; with the skew-symmetric form the convective term and the porosity
// change do exactly this to the kinetic energy of the computed faces.
void momentum_terms(const GasState& gas, const GasSettings& settings, int axis,
                    const std::vector<double>& previous_face_porosity, double gas_dt, std::vector<double>& advection,
                    std::vector<double>& viscous, double& boundary_power);

// Set the prescribed boundary velocities: no penetration at the side walls, w = U/ε at the inlet.
void apply_velocity_boundaries(GasState& gas, double superficial_velocity);

}  // namespace cascade
