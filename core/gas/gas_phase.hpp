// The gas phase of a coupled run: its state on the staggered grid, the gas step (porosity,
// predictor, projection) every `substeps` DEM steps, the fluid forces on the particles at every
// DEM evaluation, and the gas's energy budget (GasEnergy, core/gas/gas_state.hpp).
//
// Time levels. The gas advances from t^k to t^{k+1} = t^k + Δt_g, Δt_g = substeps × dt, after
// the DEM step that reaches t^{k+1}. During those DEM steps the particles see the gas of t^k, each
// at the position it had at t^k (ParticleCoupling, core/gas/gas_coupling.hpp). The reaction of a gas
// step is exactly the impulse the particles received in it: each evaluation's forces act for the
// second half kick of their step and the first of the next (ledger.hpp), so an evaluation adds
// dt × its forces to each particle's impulse, and a gas step hands the half kick that falls after
// it on to the next one.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gas/gas_coupling.hpp"
#include "core/gas/gas_projection.hpp"
#include "core/gas/gas_state.hpp"
#include "core/dem/particles.hpp"

namespace cascade {

class StateWriter;
class StateReader;

class GasPhase {
public:
    GasPhase(const GasGrid& grid, const GasSettings& settings, int substeps, double dem_dt);

    // Porosity from the particles at t = 0, the inlet velocity, the gas energy's start; each
    // particle takes the gas at its position.
    void start(const Particles& particles);
    // The fluid forces of this DEM evaluation on particles [begin, end) of `records` (their
    // predicted velocities v + k), into forces(); their impulse over dt is added to the reaction.
    void particle_forces(const SphereRecords& records, std::size_t begin, std::size_t end) {
        fluid_forces_on(records, begin, end, dem_dt_, coupling_, forces_, vectorised_drag_);
    }
    // The first evaluation of a run acts for the first half kick only: take dt/2 of its impulse off.
    void first_evaluation_acts_half();
    // After DEM step `step` (time t): if a gas step ends there, deposit the reaction, advance the
    // gas and let each particle take the new gas at its position (the half kick of the last
    // evaluation's forces after t is carried to the next gas step).
    void after_dem_step(std::uint64_t step, double time, const Particles& particles);
    bool gas_step_ends(std::uint64_t step) const { return step % static_cast<std::uint64_t>(substeps_) == 0; }
    // The last evaluation's fluid forces, and the gas the particles hold.
    const FluidForces& forces() const { return forces_; }
    const ParticleCoupling& coupling() const { return coupling_; }

    // A particle re-inserted elsewhere (core/dem/recirculation.hpp) between two gas steps: the next
    // gas step takes the porosity it moved out of the continuity equation's ∂ε/∂t, so the jump
    // drives no gas flow (the gas it displaced goes round the loop with it). Without this a burst
    // of spheres leaving the top cell made a divergence source that pushed the outlet face to
    // Courant 1.0 at U = 5 m/s.
    // Particle `i` also deposits the reaction it has collected where it was and takes the gas at
    // its new place (the last evaluation's forces, computed before the move, still act on it).
    void particle_moved(std::size_t i, const Vec3& from, const Vec3& to, double radius);
    const GasState& state() const { return state_; }
    const GasSettings& settings() const { return settings_; }
    const GasEnergy& energy() const { return energy_; }
    const GasMomentum& momentum_audit() const { return momentum_; }
    // The momentum audit as JSON: change, each impulse, the residual and its size against the
    // largest term.
    nlohmann::json momentum_json() const;
    double gas_dt() const { return gas_dt_; }
    int substeps() const { return substeps_; }
    std::uint64_t gas_steps() const { return gas_steps_; }
    double superficial_velocity() const { return inlet_velocity_; }
    // Mean pressure on the distributor's face minus the outlet's (0), less the gas's own
    // hydrostatic head ρ_f |g_z| L_z: the pressure drop the particles cause [Pa].
    double pressure_drop() const;
    // The pressure drop plus the net inflow of gas momentum per area, (Σ_in ρ_f U w_in -
    // Σ_out ρ_f ε w_out²) a / A: the vertical force the gas exerts on the particles per area in
    // a steady column (gas.fixed_bed checks it), which is what a fluidized bed's weight rests on.
    // The gas enters at U/ε and leaves at U, so the plain pressure drop falls short of it by
    // about ρ_f U² (1/ε_in - 1) [Pa].
    double frictional_pressure_drop() const;
    // The pressure drop from the distributor up to height z, as pressure_drop() does it for the
    // whole column: the bottom cells' mean pressure with the distributor's share, less the mean
    // pressure at z (linear between the layers' centres, and to the outlet's 0 above the top
    // centre), less the gas's own hydrostatic head over that height [Pa]. z = L_z gives
    // pressure_drop(). A pressure tap on the column's wall at height z reads this.
    double pressure_drop_below(double z) const;
    // Total gas momentum Σ ρ_f ε u V over the computed faces [kg m/s].
    Vec3 momentum() const;
    // The gas ledger as JSON (GasEnergy: the booked terms, the closure, the boundary and continuum
    // terms and the numerical channels), with the particle ledger's work_drag and
    // work_pressure_gradient for the slip dissipation and the pressure-gradient force's channel.
    nlohmann::json energy_json(Energy work_drag, Energy work_pressure_gradient) const;
    // The largest relative residual of the gas ledger's closure a gas step may leave: a failure
    // beyond it is a booking error (Simulation raises the gas energy alarm).
    static constexpr double closure_tolerance = 1e-12;

    void write_state(StateWriter& w) const;
    void read_state(StateReader& r);

private:
    // One gas step: solve, then audit_step.
    void advance(double time, const Particles& particles);
    struct StepTerms {
        std::array<std::vector<double>, 3> old_velocity, old_face_porosity;  // u^k, ε at the faces at t^k
        std::array<std::vector<double>, 3> viscous, advection;  // the predictor's terms as used [m/s²]
        std::array<std::vector<double>, 3> old_pressure_gradient;  // ∇p^k at the faces, as the predictor used it [Pa/m]
        std::array<std::vector<double>, 3> predicted;              // u*, before the projection [m/s]
        double boundary_kinetic_power = 0;  // momentum_terms' boundary_power at u^k, all components [W]
    };
    StepTerms solve(double time, const Particles& particles);
    void audit_step(const StepTerms& terms);
    void take_gas(const Particles& particles);
    // every particle's impulses += duration × the last evaluation's fluid forces
    void add_impulse_of_forces(double duration);
    Energy kinetic_energy() const;
    double face_volume(int axis, int along) const;

    GasSettings settings_;
    int substeps_;
    double dem_dt_, gas_dt_;
    bool vectorised_drag_;  // the drag four particles at a time (AVX2), chosen once per run
    GasState state_;
    std::unique_ptr<PressureProjection> projection_;
    GasEnergy energy_;
    GasMomentum momentum_;
    std::uint64_t gas_steps_ = 0;
    double inlet_velocity_ = 0;
    std::vector<double> porosity_shift_;  // per cell, since the last gas step (particle_moved)
    ParticleCoupling coupling_;
    FluidForces forces_;
};

}  // namespace cascade
