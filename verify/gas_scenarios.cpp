#include "verify/gas_scenarios.hpp"

#include "core/ledger/two_phase_budget.hpp"

#include <algorithm>
#include <cmath>

#include "core/gas/fluid_forces.hpp"
#include "core/gas/gas_phase.hpp"
#include "core/simulation.hpp"
#include "cases/random_packing.hpp"
#include "core/ledger/ledger_channels.hpp"

#include <gsl/gsl_rng.h>
#include <memory>

namespace cascade::verify {

double plane_poiseuille_error(int nx) {
    const double width = 1e-3, height = 4e-3, u_in = 0.01;
    const int nz = 4 * nx;
    GasGrid grid(nx, 1, nz, width, width / nx, height);
    GasSettings settings;
    settings.density = 1.2;
    settings.viscosity = 1.8e-5;
    settings.free_slip[1] = true;
    settings.inlet.constant = u_in;
    const double h = width / nx, nu = settings.viscosity / settings.density;
    const double dt = 0.06 * h * h / nu;  // AB2 diffusion is stable below h²/(8ν) in 2-D
    GasPhase gas(grid, settings, 1, dt);
    Particles none;
    gas.start(none);
    const auto steps = static_cast<std::uint64_t>(std::ceil(2 * width * width / nu / dt));
    for (std::uint64_t s = 1; s <= steps; ++s) gas.after_dem_step(s, static_cast<double>(s) * dt, none);
    double error = 0;
    const int k = nz * 3 / 4;
    for (int i = 0; i < nx; ++i) {
        const double x = (i + 0.5) * h;
        const double exact = 6 * u_in * x / width * (1 - x / width);
        const double w = 0.5 * (gas.state().velocity[2][grid.face(2, i, 0, k)] +
                                gas.state().velocity[2][grid.face(2, i, 0, k + 1)]);
        const double e = std::fabs(w - exact) / (1.5 * u_in);
        if (!std::isfinite(e)) return NAN;
        error = std::max(error, e);
    }
    return error;
}

SettlingSphere settling_sphere(double viscosity, double duration) {
    const double d = 1e-3, rho_p = 2500, lx = 0.02, lz = 0.5;
    Scene scene;
    scene.material = Material{rho_p, 1e7, 0.3, 0.3, 0.0, 0.3, 0.3};
    scene.gravity = Vec3(0, 0, -9.81);
    scene.particles.add(Vec3(0.5 * lx, 0.5 * lx, lz - 2 * d), Vec3::Zero(), Vec3::Zero(), 0.5 * d, rho_p);
    scene.walls = box_walls(lx, lx, lz, true);
    GasConfig gas;
    gas.grid = GasGrid(4, 4, 100, lx, lx, lz);
    gas.settings.density = 1.2;
    gas.settings.viscosity = viscosity;
    gas.settings.gravity = scene.gravity;
    gas.substeps = 10;
    scene.gas = gas;
    SimulationSettings st;
    st.dt = 1e-5;
    Simulation sim(std::move(scene), st);
    const double start = sim.particles().position[0].z();
    const auto steps = static_cast<long>(std::llround(duration / st.dt));
    for (long s = 0; s < steps; ++s) sim.step();
    SettlingSphere r;
    const Vec3 v = sim.particles().velocity[0];
    r.slip_speed = (sim.gas()->coupling().gas_velocity[0] - v).norm();
    r.terminal = fluid::terminal_speed(1.2, viscosity, rho_p, d, 9.81);
    r.fall = start - sim.particles().position[0].z();
    r.residual_rel = static_cast<double>(sim.audit().residual_rel);
    return r;
}

FixedBed fixed_bed(double velocity) {
    const double d = 2e-3, s = 1.0001 * d, rho_f = 1.2, mu = 1.8e-5;
    const int nx = 8, nz = 16;
    const double lx = nx * s, lz = 2 * nz * s;
    Scene scene;
    scene.material = Material{1e12, 1e7, 0.3, 0.0, 0.0, 0.3, 0.0};
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < nx; ++j)
            for (int i = 0; i < nx; ++i)
                scene.particles.add(Vec3((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s), Vec3::Zero(), Vec3::Zero(), 0.5 * d,
                                    1e12);
    GasConfig gas;
    gas.grid = GasGrid(nx / 2, nx / 2, nz, lx, lx, lz);
    gas.settings.density = rho_f;
    gas.settings.viscosity = mu;
    gas.settings.free_slip[0] = gas.settings.free_slip[1] = true;
    gas.settings.inlet.constant = velocity;
    gas.substeps = 10;
    scene.gas = gas;
    SimulationSettings st;
    st.dt = 1e-5;
    Simulation sim(std::move(scene), st);
    const auto steps = static_cast<long>(std::llround(0.1 / st.dt));
    for (long n = 0; n < steps; ++n) sim.step();
    FixedBed r;
    r.porosity = 1 - M_PI / 6 * d * d * d / (s * s * s);
    r.pressure_drop = sim.gas()->pressure_drop();
    const double area = lx * lx;
    const double count = static_cast<double>(nx * nx * nz);
    const double drag = fluid::di_felice_drag(rho_f, mu, d, r.porosity, Vec3(0, 0, velocity / r.porosity)).z();
    r.implied = count * drag / (r.porosity * area);
    r.ergun = fluid::ergun_pressure_gradient(rho_f, mu, d, r.porosity, velocity) * nz * s;
    double force = 0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        force += sim.fluid_forces().drag[i].z() + sim.fluid_forces().pressure_gradient[i].z();
    // the inflow carries ρ U²/ε_in per area in, the outflow ρ U² out
    const GasState& g = sim.gas()->state();
    double inflow = 0;
    for (int j = 0; j < g.grid.n[1]; ++j)
        for (int i = 0; i < g.grid.n[0]; ++i) {
            const double w_in = g.velocity[2][g.grid.face(2, i, j, 0)];
            inflow += rho_f * velocity * w_in * g.grid.h[0] * g.grid.h[1];
        }
    const double outflow = rho_f * velocity * velocity * area;
    r.momentum_balance_rel =
        std::fabs(r.pressure_drop * area + inflow - outflow - force) / (r.pressure_drop * area);
    r.frictional_balance_rel =
        std::fabs(sim.gas()->frictional_pressure_drop() * area - force) / (r.pressure_drop * area);
    double upper = 0, lower = 0;
    for (int j = 0; j < g.grid.n[1]; ++j)
        for (int i = 0; i < g.grid.n[0]; ++i) {
            lower += g.pressure[g.grid.cell(i, j, 1)];
            upper += g.pressure[g.grid.cell(i, j, 5)];
        }
    const double cells = g.grid.n[0] * g.grid.n[1];
    r.gradient = (lower - upper) / cells / (4 * g.grid.h[2]);
    const double volume = M_PI / 6 * d * d * d;
    r.gradient_implied = (1 - r.porosity) / volume * drag / r.porosity;
    return r;
}

BubblingBudget bubbling_bed_budget(int cells_x, int substeps, ConvectiveForm convection, unsigned long seed) {
    const double d = 1e-3, width = 12e-3, depth = 3e-3, height = 36e-3;
    Scene scene;
    scene.material = Material{2500, 1e7, 0.3, 0.3, 0.0, 0.3, 0.3};
    scene.gravity = Vec3(0, 0, -9.81);
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    const std::vector<double> diameters(600, d);
    for (const Vec3& x : random_sequential_positions(diameters, Vec3(width, depth, height), rng.get()))
        scene.particles.add(x, Vec3::Zero(), Vec3::Zero(), 0.5 * d, 2500);
    scene.walls = box_walls(width, depth, height, true);
    GasConfig gas;
    gas.grid = GasGrid(cells_x, 1, 3 * cells_x, width, depth, height);
    gas.settings.density = 1.2;
    gas.settings.viscosity = 1.8e-5;
    gas.settings.gravity = scene.gravity;
    gas.settings.inlet.constant = 0.8;
    gas.settings.convection = convection;
    gas.substeps = substeps;
    scene.gas = gas;
    SimulationSettings st;
    st.dt = 5e-6;
    Simulation sim(std::move(scene), st);
    const auto steps = static_cast<long>(std::llround(0.15 / st.dt));  // a whole number of gas steps
    // the particles' momentum and the walls' contact impulse on them, with kick-drift-kick's
    // trapezoid weights: P^N - P^0 = Σ (dt/2) (F^n + F^{n+1})
    auto particle_momentum = [&] {
        Vec3 m = Vec3::Zero();
        for (std::size_t i = 0; i < sim.particles().size(); ++i) m += sim.particles().mass[i] * sim.particles().velocity[i];
        return m;
    };
    auto wall_force = [&] {
        Vec3 f = Vec3::Zero();
        const LiveContacts& walls = sim.live_contacts(particle_wall);
        for (std::size_t k = 0; k < walls.count; ++k) f += walls.force_on_i(k);
        return f;
    };
    const Vec3 initial_momentum = particle_momentum() + sim.gas()->momentum();
    Vec3 wall_impulse = Vec3::Zero(), previous_wall_force = wall_force();
    double total_mass = 0;
    for (double m : sim.particles().mass) total_mass += m;
    // the numerical channels are taken after the impulsive start: the inlet's step from rest to
    // 0.8 m/s drives, in the first gas step, a pressure of order rho_f U h / dt_g whose work over
    // that one step does not shrink with the step (bubbling_bed_budget in gas_scenarios.hpp)
    const auto start_steps = static_cast<long>(std::llround(0.03 / st.dt));  // a whole number of gas steps
    GasEnergy at_start;
    Energy work_pressure_gradient_at_start = 0;
    for (long n = 0; n < steps; ++n) {
        if (n == start_steps) {
            at_start = sim.gas()->energy();
            work_pressure_gradient_at_start = sim.audit().value(channel_name("work_pressure_gradient"));
        }
        sim.step();
        if (sim.check()) return {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
        const Vec3 f = wall_force();
        wall_impulse += 0.5 * st.dt * (previous_wall_force + f);
        previous_wall_force = f;
    }
    const LedgerSnapshot audit = sim.audit();
    const GasEnergy& e = sim.gas()->energy();
    const Energy work_pressure_gradient = audit.value(channel_name("work_pressure_gradient"));
    const TwoPhaseBudget both = two_phase_budget(e, audit);
    BubblingBudget r;
    r.pumping = static_cast<double>(e.pumping - at_start.pumping);
    r.gas_residual_rel = e.max_residual_rel;
    r.two_phase_residual_rel = static_cast<double>(std::fabs(both.residual()) / both.scale());
    r.numerical_advection = static_cast<double>(e.numerical_advection() - at_start.numerical_advection()) / r.pumping;
    r.numerical_pressure = static_cast<double>(e.numerical_pressure() - at_start.numerical_pressure()) / r.pumping;
    r.numerical_pressure_gradient_force =
        static_cast<double>(e.numerical_pressure_gradient_force(work_pressure_gradient) -
                            at_start.numerical_pressure_gradient_force(work_pressure_gradient_at_start)) /
        r.pumping;
    r.numerical_total = r.numerical_advection + r.numerical_pressure + r.numerical_pressure_gradient_force;
    r.numerical_pressure_start = static_cast<double>(at_start.numerical_pressure()) / r.pumping;
    r.particle_residual_rel = static_cast<double>(audit.residual_rel);
    // gas + particles: their momentum change against the external impulses (gravity on the
    // particles, the walls' contacts, and the gas's own: GasPhase::momentum_json)
    const GasMomentum& m = sim.gas()->momentum_audit();
    const Vec3 gravity_impulse = total_mass * Vec3(0, 0, -9.81) * (static_cast<double>(steps) * st.dt);
    const Vec3 external = gravity_impulse + wall_impulse + sim.gas()->state().impulse_to_walls + m.pressure +
                          m.viscous + m.gravity + m.net_inflow;
    const Vec3 change = particle_momentum() + sim.gas()->momentum() - initial_momentum;
    r.momentum_rel = (change - external).norm() / gravity_impulse.norm();
    r.momentum_advection_rel = (m.advection + m.porosity_change - m.net_inflow).norm() / gravity_impulse.norm();
    r.momentum_change_rel = change.norm() / gravity_impulse.norm();
    r.momentum_beyond_gas_rel = (change - external - (m.advection + m.porosity_change - m.net_inflow)).norm() /
                                gravity_impulse.norm();
    return r;
}

}  // namespace cascade::verify
