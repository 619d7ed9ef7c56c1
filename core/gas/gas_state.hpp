// The gas phase's state and settings: locally averaged incompressible Navier-Stokes, model A of
// Zhou, Kuang, Chu & Yu (2010, J. Fluid Mech. 661:482), as core/README.md, gas phase writes it, on the
// staggered grid of core/gas/gas_grid.hpp. Velocities are interstitial [m/s], pressure is the gauge
// pressure [Pa] (0 at the outlet), porosity ε is the gas volume fraction [-].
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/gas/gas_grid.hpp"
#include "core/types.hpp"

namespace cascade {

// Superficial gas velocity at the distributor against time [m/s]: constant, or a schedule that
// ramps linearly from 0 to `maximum` over `ramp_time`, holds for `hold_time`, and ramps back
// to 0 over `ramp_time`, after `start_time` (before it the gas is at rest: the bed settles).
struct InletSchedule {
    double constant = 0;      // used when ramp_time == 0
    double maximum = 0;
    double ramp_time = 0;
    double hold_time = 0;
    double start_time = 0;
    double startup_time = 0;  // with `constant`: rise linearly from 0 over this time [s] (0: a step)

    double at(double t) const {
        if (t < start_time) return 0;
        if (ramp_time <= 0)
            return startup_time > 0 && t - start_time < startup_time ? constant * (t - start_time) / startup_time
                                                                     : constant;
        const double s = t - start_time;
        if (s < ramp_time) return maximum * s / ramp_time;
        if (s < ramp_time + hold_time) return maximum;
        const double down = s - ramp_time - hold_time;
        return down < ramp_time ? maximum * (1 - down / ramp_time) : 0.0;
    }
    double end_time() const { return start_time + (ramp_time > 0 ? 2 * ramp_time + hold_time : 0.0); }
};

// The discrete form of the convective term (core/gas/gas_predictor.hpp).
enum class ConvectiveForm {
    advective,       // -(u·∇)u, central differences
    skew_symmetric,  // the mass fluxes εu through each face's control volume, energy-conserving
};

struct GasSettings {
    double density = 1.205;        // ρ_f [kg/m³] (air at 20 °C)
    double viscosity = 1.8e-5;     // μ_f [Pa s]
    Vec3 gravity = Vec3::Zero();   // [m/s²]
    // side walls at x = 0, Lx and at y = 0, Ly: no-slip (default) or free-slip
    bool free_slip[2] = {false, false};
    InletSchedule inlet;
    double minimum_porosity = 0.2; // ε used by drag and fluxes is not let below this [-]
    ConvectiveForm convection = ConvectiveForm::advective;
};

// The gas ledger: the mechanical energy E_g = Σ ½ ρ_f ε u² V of the computed velocity faces [J]
// (core/gas/gas_phase.cpp), and what each term of the discrete momentum update did to it, booked
// as applied with the step's mean face velocity ū = (u^k + u^{k+1})/2, the construction of the
// particles' half kicks: for a face of mass m = ρ_f ε^{k+1} V whose velocity a term changed by δ,
// ½ m^{k+1} (u^{k+1})² - ½ m^k (u^k)² = ½ ρ_f (ε^{k+1} - ε^k) (u^k)² V + Σ_terms m ū δ exactly.
// So the booked terms close against ΔE_g to round-off (residual()); the boundary and continuum
// terms below them are what the booked terms stand for in the continuum, and the differences are
// the discretisation's own channels (numerical_*), converging with the cell and the gas step.
struct GasEnergy {
    Energy kinetic = 0;               // E_g now [J]
    Energy initial_kinetic = 0;       // E_g at t = 0 [J]
    // Booked as applied [J]:
    Energy advection_power = 0;       // Σ ρ_f ε (A u) ū V Δt, A u the Adams-Bashforth advection used
    Energy porosity_kinetic = 0;      // Σ ½ ρ_f (ε^{k+1} - ε^k) (u^k)² V: what the porosity change alone moves
    Energy pressure_work = 0;         // Σ -∇p^k ū V Δt (predictor) + Σ m ū (u^{k+1} - u*) (projection)
    Energy work_gravity = 0;          // Σ ρ_f ε g ū V Δt
    Energy viscous_dissipation = 0;   // -Σ ρ_f ε (ν ∇²u) ū V Δt
    Energy drag_power = 0;            // Σ J_drag·ū over the computed faces: what drag takes from the gas
    Energy pressure_force_power = 0;  // Σ J_pg·ū over the computed faces: what the reaction of f_pg takes
    // The boundaries and the continuum [J]:
    Energy pumping = 0;               // Σ p U A Δt over the distributor (the bottom cells' p, p = 0 at the outlet)
    // the kinetic energy the convective fluxes carry in through the boundaries, -Σ ρ_f A F_out u_f u_g / 2
    // Δt over the control-volume sides on the boundary at u^k (momentum_terms' boundary_power)
    Energy kinetic_flux = 0;
    Energy pressure_porosity_work = 0;        // Σ p^{k+1} (ε^{k+1} - ε^k) V over the cells: ∫∫ p ∂ε/∂t
    Energy pressure_gradient_force_gas = 0;   // Σ (1 - ε) ∇p^k ū V Δt: the continuum reaction of f_pg on the gas
    // The particles' reaction that falls on boundary faces goes to the distributor (and the walls,
    // at rest), which move it at their prescribed velocity: the power they put in through it [J].
    Energy boundary_drag_power = 0;
    Energy boundary_pressure_force_power = 0;
    // The closure's check after every gas step: the largest |residual| / scale of the run.
    double max_residual_rel = 0;

    Energy booked_change() const {
        return advection_power + porosity_kinetic + pressure_work + work_gravity - viscous_dissipation - drag_power -
               pressure_force_power;
    }
    // ΔE_g - the booked terms: round-off.
    Energy residual() const { return kinetic - initial_kinetic - booked_change(); }
    Energy scale() const {
        return std::fabs(advection_power) + std::fabs(porosity_kinetic) + std::fabs(pressure_work) +
               std::fabs(work_gravity) + std::fabs(viscous_dissipation) + std::fabs(drag_power) +
               std::fabs(pressure_force_power) + std::fabs(kinetic) + std::fabs(initial_kinetic);
    }
    // The discretisation's channels [J]: zero in the continuum.
    // The advection's work and the porosity change's against the kinetic energy the convective
    // fluxes carry through the boundaries: the advective form's interior non-conservation and the
    // time discretisation's (the skew-symmetric form's interior terms cancel, semi-discretely).
    Energy numerical_advection() const { return advection_power + porosity_kinetic - kinetic_flux; }
    // The pressure force on the gas, -ε∇p (the -∇p term with the continuum reaction of f_pg), against
    // the continuous identity -∫ ε u·∇p dV = pumping - ∫ p ∂ε/∂t dV.
    Energy numerical_pressure() const {
        return pressure_work + pressure_gradient_force_gas - (pumping - pressure_porosity_work);
    }
    // The pressure-gradient force's interpolation to the particles and deposition of its reaction:
    // the reaction as deposited against (1 - ε)∇p on the gas, and the work of f_pg on the particles
    // against ∫ p ∂ε/∂t (which it equals in the continuum, by the mixture's incompressibility).
    Energy numerical_pressure_gradient_force(Energy work_pressure_gradient) const {
        return -(pressure_force_power + boundary_pressure_force_power) - pressure_gradient_force_gas +
               (work_pressure_gradient - pressure_porosity_work);
    }
    // The interphase slip loss Σ f_drag·(u - v) [J]: what drag takes from the gas and from the
    // distributor's faces, less what it gives the particles.
    Energy slip_dissipation(Energy work_drag) const { return drag_power + boundary_drag_power - work_drag; }

    // Every field, for the checkpoint.
    template <class Self, class Visit> static void for_each_field(Self& e, Visit&& visit) {
        for (auto* x : {&e.kinetic, &e.initial_kinetic, &e.advection_power, &e.porosity_kinetic, &e.pressure_work,
                        &e.work_gravity, &e.viscous_dissipation, &e.drag_power, &e.pressure_force_power, &e.pumping,
                        &e.kinetic_flux, &e.pressure_porosity_work, &e.pressure_gradient_force_gas,
                        &e.boundary_drag_power, &e.boundary_pressure_force_power})
            visit(*x);
    }
};

// The gas's momentum audit, running sums over the gas steps [N s]. Per step the discrete update
// gives, exactly, Δ Σ ρ_f ε u V = Σ (ρ_f ε^{k+1} (A u + ν∇²u + g) - ∇p^{k+1}) V Δt - (the
// particles' reaction on the computed faces) + Σ ρ_f (ε^{k+1} - ε^k) u^k V. The pressure sum
// telescopes to the pressure on the distributor row and the side walls, the viscous one is the
// wall shear (and ε's variation), gravity is a body force: those and the net momentum inflow
// through distributor and outlet are the external impulses. What the advective form and the
// porosity change do beyond the net inflow is the discrete non-conservation: the residual.
struct GasMomentum {
    Vec3 initial = Vec3::Zero();          // Σ ρ_f ε u V at t = 0
    Vec3 from_particles = Vec3::Zero();   // minus the reaction deposited on computed faces
    Vec3 pressure = Vec3::Zero();         // -Σ ∇p V Δt
    Vec3 viscous = Vec3::Zero();          // Σ ρ_f ε ν∇²u V Δt
    Vec3 gravity = Vec3::Zero();          // Σ ρ_f ε g V Δt
    Vec3 net_inflow = Vec3::Zero();       // (Σ_in ρ_f U w_in - Σ_out ρ_f ε w_out²) a Δt, along z
    Vec3 advection = Vec3::Zero();        // Σ ρ_f ε (A u) V Δt
    Vec3 porosity_change = Vec3::Zero();  // Σ ρ_f (ε^{k+1} - ε^k) u^k V
};

struct GasState {
    GasGrid grid;
    std::array<std::vector<double>, 3> velocity;       // full face arrays [m/s]
    std::vector<double> pressure;                      // cells [Pa]
    std::vector<double> porosity;                      // cells, ε_c [-]
    std::vector<double> previous_porosity;             // cells, at the previous gas step [-]
    std::array<std::vector<double>, 3> face_porosity;  // full face arrays [-]
    std::array<std::vector<double>, 3> pressure_gradient;   // ∂p/∂x_a at the faces [Pa/m]
    // Adams-Bashforth 2: the advective and viscous accelerations of the previous gas step [m/s²]
    std::array<std::vector<double>, 3> previous_advection, previous_viscous;
    bool has_previous_step = false;
    // Impulse the particles' drag and pressure-gradient forces received during the current gas
    // step, deposited with the faces' weights: minus this is what the gas receives [N s].
    std::array<std::vector<double>, 3> drag_impulse, pressure_force_impulse;
    // The particles' reaction that landed on boundary faces (side walls, distributor), whose
    // velocity is prescribed: it goes to them [N s], cumulative; and the distributor's share of
    // the last gas step as a force [N].
    Vec3 impulse_to_walls = Vec3::Zero();
    double distributor_force = 0;
    double max_divergence = 0;     // largest |∇·(ε u) + ∂ε/∂t| over the cells after the last projection [1/s]
    double worst_divergence = 0;   // the largest max_divergence of the run [1/s]
    // Largest Courant number |u| Δt_g / h over the computed faces after the last gas step, its
    // face (axis and the face's cell indices), and the largest of the run [-] (checkpointed; the
    // last step's value is set again by each gas step).
    double max_courant = 0;
    int courant_face[4] = {0, 0, 0, 0};
    double worst_courant = 0;

    explicit GasState(const GasGrid& g = GasGrid()) : grid(g) {
        for (int a = 0; a < 3; ++a) {
            velocity[a].assign(g.face_count(a), 0.0);
            face_porosity[a].assign(g.face_count(a), 1.0);
            previous_advection[a].assign(g.face_count(a), 0.0);
            previous_viscous[a].assign(g.face_count(a), 0.0);
            pressure_gradient[a].assign(g.face_count(a), 0.0);
            drag_impulse[a].assign(g.face_count(a), 0.0);
            pressure_force_impulse[a].assign(g.face_count(a), 0.0);
        }
        pressure.assign(g.cells(), 0.0);
        porosity.assign(g.cells(), 1.0);
        previous_porosity = porosity;
    }
};

}  // namespace cascade
