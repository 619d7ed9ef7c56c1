#include "core/ledger/two_phase_budget.hpp"

#include <cmath>

#include "core/ledger/ledger_channels.hpp"

namespace cascade {

Energy TwoPhaseBudget::scale() const {
    Energy sum = 0;
    for (Energy x : {pumping, kinetic_energy_inflow, work_gravity_gas, work_on_particles_other, work_boundary_reaction,
                     kinetic_change_gas, stock_change_particles, viscous_dissipation, slip_dissipation,
                     dissipated_particles, numerical_advection, numerical_pressure, numerical_pressure_gradient_force,
                     numerical_particles})
        sum += std::fabs(x);
    return sum;
}

TwoPhaseBudget two_phase_budget(const GasEnergy& gas, const LedgerSnapshot& particles) {
    const Energy work_drag = particles.value(channel_name("work_drag"));
    const Energy work_pressure_gradient = particles.value(channel_name("work_pressure_gradient"));
    TwoPhaseBudget b;
    b.pumping = gas.pumping;
    b.kinetic_energy_inflow = gas.kinetic_flux;
    b.work_gravity_gas = gas.work_gravity;
    b.work_on_particles_other = particles.work_in - work_drag - work_pressure_gradient;
    b.work_boundary_reaction = gas.boundary_drag_power + gas.boundary_pressure_force_power;
    b.kinetic_change_gas = gas.kinetic - gas.initial_kinetic;
    b.stock_change_particles = particles.stock_change;
    b.viscous_dissipation = gas.viscous_dissipation;
    b.slip_dissipation = gas.slip_dissipation(work_drag);
    b.dissipated_particles = particles.dissipated;
    b.numerical_advection = gas.numerical_advection();
    b.numerical_pressure = gas.numerical_pressure();
    b.numerical_pressure_gradient_force = gas.numerical_pressure_gradient_force(work_pressure_gradient);
    b.numerical_particles = particles.numerical;
    return b;
}

nlohmann::json to_json(const TwoPhaseBudget& b) {
    auto d = [](Energy x) { return static_cast<double>(x); };
    const Energy scale = b.scale();
    return {{"pumping_J", d(b.pumping)},
            {"kinetic_energy_inflow_J", d(b.kinetic_energy_inflow)},
            {"work_gravity_gas_J", d(b.work_gravity_gas)},
            {"work_on_particles_other_J", d(b.work_on_particles_other)},
            {"work_boundary_reaction_J", d(b.work_boundary_reaction)},
            {"supplied_J", d(b.supplied())},
            {"kinetic_change_gas_J", d(b.kinetic_change_gas)},
            {"stock_change_particles_J", d(b.stock_change_particles)},
            {"viscous_dissipation_J", d(b.viscous_dissipation)},
            {"slip_dissipation_J", d(b.slip_dissipation)},
            {"dissipated_particles_J", d(b.dissipated_particles)},
            {"numerical_advection_J", d(b.numerical_advection)},
            {"numerical_pressure_J", d(b.numerical_pressure)},
            {"numerical_pressure_gradient_force_J", d(b.numerical_pressure_gradient_force)},
            {"numerical_particles_J", d(b.numerical_particles)},
            {"residual_J", d(b.residual())},
            {"residual_rel", scale > 0 ? d(std::fabs(b.residual()) / scale) : 0.0},
            {"scale_J", d(scale)},
            {"balance",
             "supplied = pumping + kinetic_energy_inflow + work_gravity_gas + work_on_particles_other (every particle "
             "work but drag's and the pressure-gradient force's) + work_boundary_reaction (the distributor moving the "
             "particles' reaction it carries) = kinetic_change_gas + stock_change_particles + viscous_dissipation + "
             "slip_dissipation + dissipated_particles + numerical_particles - (numerical_advection + "
             "numerical_pressure + numerical_pressure_gradient_force) + residual; the residual is the two ledgers' "
             "closures together, round-off"}};
}

}  // namespace cascade
