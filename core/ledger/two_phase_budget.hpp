// The two ledgers together: the gas's (GasEnergy, core/gas/gas_state.hpp) and the particles'
// (LedgerSnapshot, ledger.hpp) as one two-phase budget of a coupled run,
//   pumping + kinetic_energy_inflow + work_gravity_gas + work_on_particles_other + work_boundary_reaction
//     = Δkinetic_gas + Δstocks_particles + viscous + slip + dissipated_particles
//       + numerical_particles - (numerical_advection + numerical_pressure + numerical_pressure_gradient_force)
//       + residual,
// where work_on_particles_other is every particle work but drag's and the pressure-gradient
// force's (gravity, recirculation, the tangential law's), which are the coupling and appear as
// the slip and the numerical channels. The residual is the sum of the two ledgers' closures:
// round-off. Between gas steps the particles' coupling work runs ahead of the gas's by the part
// of a gas step since the last one, which the slip and the pressure-gradient force's channel
// carry until the gas step books it; the closure holds at every step.
#pragma once

#include <nlohmann/json.hpp>

#include "core/gas/gas_state.hpp"
#include "core/ledger/ledger.hpp"

namespace cascade {

struct TwoPhaseBudget {
    // supplied [J]
    Energy pumping = 0, kinetic_energy_inflow = 0, work_gravity_gas = 0, work_on_particles_other = 0,
           work_boundary_reaction = 0;
    // stored [J]
    Energy kinetic_change_gas = 0, stock_change_particles = 0;
    // dissipated [J]
    Energy viscous_dissipation = 0, slip_dissipation = 0, dissipated_particles = 0;
    // numerical [J]: the gas's three (energy the discretisation created) and the particles' (the
    // integration error left in ended contacts and the dashpots' predictor error)
    Energy numerical_advection = 0, numerical_pressure = 0, numerical_pressure_gradient_force = 0,
           numerical_particles = 0;

    Energy supplied() const {
        return pumping + kinetic_energy_inflow + work_gravity_gas + work_on_particles_other + work_boundary_reaction;
    }
    Energy numerical_gas() const { return numerical_advection + numerical_pressure + numerical_pressure_gradient_force; }
    Energy residual() const {
        return kinetic_change_gas + stock_change_particles + viscous_dissipation + slip_dissipation +
               dissipated_particles + numerical_particles - supplied() - numerical_gas();
    }
    Energy scale() const;
};

TwoPhaseBudget two_phase_budget(const GasEnergy& gas, const LedgerSnapshot& particles);

// The budget with its residual, relative residual and the balance it states, for summary.json.
nlohmann::json to_json(const TwoPhaseBudget& budget);

}  // namespace cascade
