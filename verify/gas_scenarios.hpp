// Gas-phase scenarios with closed-form answers, run in-process on the core (cascade verify and
// the unit tests use the same ones).
#pragma once

#include "core/gas/gas_state.hpp"

namespace cascade::verify {

// Plane Poiseuille flow between no-slip walls x = 0 and W = 1 mm (free-slip at y, one cell thick,
// no particles, no gravity): uniform inflow U = 0.01 m/s at z = 0 through a channel 4 W long,
// `cells` across, run for two diffusion times W²/ν. Returns the largest error of the cell-centre
// w at three quarters of the height against 6 U (x/W)(1 - x/W), relative to the peak 1.5 U.
double plane_poiseuille_error(int cells);

// One sphere (d = 1 mm, 2500 kg/m³) released at rest near the top of a closed column of still gas
// (20 mm × 20 mm × 0.5 m, 4 × 4 × 100 cells; ρ_f = 1.2 kg/m³, μ_f = `viscosity`), coupled both
// ways, falls for `duration` [s] (DEM step 1e-5 s, gas step 1e-4 s). Returns its final slip speed
// |u - v| against the gas at its position, and fills `terminal` with the closed form of
// fluid::terminal_speed.
struct SettlingSphere {
    double slip_speed = 0;     // [m/s]
    double terminal = 0;       // [m/s]
    double fall = 0;           // distance fallen [m]
    double residual_rel = 0;   // particle ledger closure
};
SettlingSphere settling_sphere(double viscosity, double duration);

// A fixed bed: a simple cubic lattice of 8 × 8 × 16 spheres (d = 2 mm, spacing 1.0001 d, ε =
// 1 - π/6/1.0001³ = 0.4766 in every cell of two spacings) in a column of free-slip walls twice
// the bed's height, no gravity, particles of 1e12 kg/m³ that do not move; gas at `velocity`
// through it for 0.1 s (steady after a few hundredths). What the implemented drag implies for
// that porosity: a pressure gradient n f_d(ε, U/ε)/ε, n = (1-ε)/V (model A: ε ∇p = -F, and each
// particle also feels -V ∇p), compared in the bed's interior (cells 1 to 5 of its 8, away from
// the distributor and from the top, which the cloud-in-cell weights smear over a cell); the
// whole drop against N f_d/(ε A) and Ergun's.
struct FixedBed {
    double gradient = 0, gradient_implied = 0;  // [Pa/m]
    double pressure_drop = 0;  // [Pa]
    double implied = 0;        // [Pa]
    double ergun = 0;          // [Pa]
    double porosity = 0;       // [-]
    double momentum_balance_rel = 0;  // |Δp A - Σ (f_d + f_pg)_z - inlet momentum flux| / (Δp A)
    double frictional_balance_rel = 0;  // |GasPhase::frictional_pressure_drop A - Σ (f_d + f_pg)_z| / (Δp A)
};
FixedBed fixed_bed(double velocity);

// A small bubbling bed for the gas budget's refinement study: 600 spheres (d = 1 mm, 2500 kg/m³,
// E = 1e7 Pa, mu_s = 0.3, c_n = c_t = 0.3) placed at random in a 12 × 3 × 36 mm
// column and fluidized from t = 0 by air at U = 0.8 m/s (about 1.5 U_mf) for 0.15 s, DEM step
// 5e-6 s; `cells_x` across and 3 cells_x up (one cell deep), a gas step of `substeps` DEM steps.
// The packing is drawn with `seed` (MT19937), the same initial bed at every resolution for one
// seed. Returns the closures of the gas ledger and of
// the two-phase budget, the gas's numerical channels (core/gas/gas_state.hpp, GasEnergy) after
// the impulsive start, and the momentum audit of gas and particles together.
struct BubblingBudget {
    // The gas ledger's closure (largest over the gas steps) and the two-phase budget's at the end
    double gas_residual_rel = 0, two_phase_residual_rel = 0;
    // The gas's numerical channels from t = 0.03 s to the end, as fractions of the pumping over
    // that window (GasEnergy): what the advective form, the pressure force's discretisation and
    // the pressure-gradient force's interpolation and deposition created, and their sum; and the
    // pressure channel of the first 0.03 s, the impulsive start's, against the same pumping
    double numerical_advection = 0, numerical_pressure = 0, numerical_pressure_gradient_force = 0, numerical_total = 0;
    double numerical_pressure_start = 0;
    double particle_residual_rel = 0;  // the particle ledger's closure
    double pumping = 0;                // from t = 0.03 s to the end [J]
    // Momentum: |Δ(P_gas + P_particles) - external impulse| against the particles' weight impulse
    // M g t, the gas's advection part of it (GasMomentum), and |Δ(P_gas + P_particles)| itself.
    double momentum_rel = 0, momentum_advection_rel = 0, momentum_change_rel = 0;
    // What is left of that residual once the gas's advective part is taken off: the particles'
    // side and the coupling, exact up to round-off.
    double momentum_beyond_gas_rel = 0;
};
BubblingBudget bubbling_bed_budget(int cells_x, int substeps, ConvectiveForm convection = ConvectiveForm::advective,
                                   unsigned long seed = 2017);

}  // namespace cascade::verify
