#include "core/gas/gas_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/io/checkpoint.hpp"
#include "core/cpu_features.hpp"
#include "core/gas/gas_predictor.hpp"

namespace cascade {

GasPhase::GasPhase(const GasGrid& grid, const GasSettings& settings, int substeps, double dem_dt)
    : settings_(settings),
      substeps_(substeps),
      dem_dt_(dem_dt),
      gas_dt_(substeps * dem_dt),
      vectorised_drag_(use_avx2()),
      state_(grid),
      projection_(std::make_unique<PressureProjection>(grid)) {
    if (substeps < 1) throw std::invalid_argument("GasPhase: the gas step must be a whole number (>= 1) of DEM steps");
    if (!(settings.density > 0) || !(settings.viscosity > 0))
        throw std::invalid_argument("GasPhase: gas density and viscosity must be positive");
}

double GasPhase::face_volume(int axis, int along) const {
    const GasGrid& g = state_.grid;
    if (along > 0 && along < g.n[axis]) return g.cell_volume();
    return axis == 2 ? 0.5 * g.cell_volume() : 0.0;  // inlet and outlet faces: half a cell inside
}

Energy GasPhase::kinetic_energy() const {
    Energy sum = 0;
    for_each_face(state_.grid, [&](int a, int i, int j, int k, std::size_t f, int along) {
        if (!updated_face(state_.grid, a, i, j, k)) return;
        const auto aa = static_cast<std::size_t>(a);
        const double u = state_.velocity[aa][f];
        sum += 0.5 * settings_.density * state_.face_porosity[aa][f] * u * u * face_volume(a, along);
    });
    return sum;
}

Vec3 GasPhase::momentum() const {
    Vec3 m = Vec3::Zero();
    for_each_face(state_.grid, [&](int a, int i, int j, int k, std::size_t f, int along) {
        if (!updated_face(state_.grid, a, i, j, k)) return;
        const auto aa = static_cast<std::size_t>(a);
        m[a] += settings_.density * state_.face_porosity[aa][f] * state_.velocity[aa][f] * face_volume(a, along);
    });
    return m;
}

double GasPhase::pressure_drop() const {
    const GasGrid& g = state_.grid;
    // The discrete momentum balance of the column: the pressure of the bottom cells carries what
    // the particles deposit on the faces above them, and the distributor takes what they deposit
    // on its faces; less the gas's own hydrostatic head down to the bottom cells' centres.
    double sum = 0;
    for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) sum += state_.pressure[g.cell(i, j, 0)];
    return sum / (g.n[0] * g.n[1]) + state_.distributor_force / (g.length[0] * g.length[1]) +
           settings_.density * settings_.gravity.z() * (g.length[2] - 0.5 * g.h[2]);
}

double GasPhase::pressure_drop_below(double z) const {
    const GasGrid& g = state_.grid;
    auto layer_mean = [&](int k) {
        if (k >= g.n[2]) return 0.0;  // the outlet
        double sum = 0;
        for (int j = 0; j < g.n[1]; ++j)
            for (int i = 0; i < g.n[0]; ++i) sum += state_.pressure[g.cell(i, j, k)];
        return sum / (g.n[0] * g.n[1]);
    };
    const double centre = std::clamp(z / g.h[2] - 0.5, 0.0, static_cast<double>(g.n[2]) - 0.5);
    const int k = std::min(static_cast<int>(centre), g.n[2] - 1);
    // between the centres of layers k and k+1 (k+1 = n: the outlet, half a cell above the last centre)
    const double span = k + 1 < g.n[2] ? 1.0 : 0.5;
    const double s = std::min(1.0, (centre - k) / span);
    const double at_z = (1 - s) * layer_mean(k) + s * layer_mean(k + 1);
    const double height = std::clamp(z, 0.5 * g.h[2], g.length[2]);
    return layer_mean(0) + state_.distributor_force / (g.length[0] * g.length[1]) - at_z +
           settings_.density * settings_.gravity.z() * (height - 0.5 * g.h[2]);
}

double GasPhase::frictional_pressure_drop() const {
    const GasGrid& g = state_.grid;
    const double face_area = g.h[0] * g.h[1];
    double net_inflow = 0;
    for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
            const double w_in = state_.velocity[2][g.face(2, i, j, 0)];
            const std::size_t top = g.face(2, i, j, g.n[2]);
            const double w_out = state_.velocity[2][top];
            net_inflow += settings_.density *
                          (inlet_velocity_ * w_in - state_.face_porosity[2][top] * w_out * w_out) * face_area;
        }
    return pressure_drop() + net_inflow / (g.length[0] * g.length[1]);
}

void GasPhase::start(const Particles& particles) {
    update_porosity(state_, particles, settings_.minimum_porosity);
    state_.previous_porosity = state_.porosity;
    inlet_velocity_ = settings_.inlet.at(0.0);
    apply_velocity_boundaries(state_, inlet_velocity_);
    energy_.initial_kinetic = energy_.kinetic = kinetic_energy();
    momentum_.initial = momentum();
    const std::size_t n = particles.size();
    coupling_.resize(n);
    forces_.drag.assign(n, Vec3::Zero());
    forces_.pressure_gradient.assign(n, Vec3::Zero());
    take_gas(particles);
}

void GasPhase::take_gas(const Particles& particles) {
    for (std::size_t i = 0; i < particles.size(); ++i)
        take_gas_at(state_, settings_, i, particles.position[i], particles.radius[i], coupling_);
}

void GasPhase::add_impulse_of_forces(double duration) {
    for (std::size_t i = 0; i < coupling_.size(); ++i) {
        coupling_.drag_impulse[i] += duration * forces_.drag[i];
        coupling_.pressure_gradient_impulse[i] += duration * forces_.pressure_gradient[i];
    }
}

void GasPhase::first_evaluation_acts_half() { add_impulse_of_forces(-0.5 * dem_dt_); }

void GasPhase::particle_moved(std::size_t i, const Vec3& from, const Vec3& to, double radius) {
    add_porosity_of_move(state_.grid, porosity_shift_, from, to, radius);
    deposit_reaction(state_, coupling_.position[i], coupling_.drag_impulse[i], coupling_.pressure_gradient_impulse[i]);
    coupling_.drag_impulse[i] = coupling_.pressure_gradient_impulse[i] = Vec3::Zero();
    take_gas_at(state_, settings_, i, to, radius, coupling_);
}

void GasPhase::after_dem_step(std::uint64_t step, double time, const Particles& particles) {
    if (!gas_step_ends(step)) return;
    // the last evaluation's second half kick (after t) belongs to the next gas step
    const double h = 0.5 * dem_dt_;
    add_impulse_of_forces(-h);
    deposit_reaction(state_, coupling_);
    advance(time, particles);
    take_gas(particles);
    std::fill(coupling_.drag_impulse.begin(), coupling_.drag_impulse.end(), Vec3::Zero());
    std::fill(coupling_.pressure_gradient_impulse.begin(), coupling_.pressure_gradient_impulse.end(), Vec3::Zero());
    add_impulse_of_forces(h);
}

// The gas step from t^k to t^{k+1}: the porosity at the particles' positions, the Adams-Bashforth
// predictor with the particles' reaction, the boundary velocities, the projection and the new
// pressure gradient. Returns what the audit of the step needs: the old velocities and face
// porosities, and the advection and viscous terms the predictor used.
GasPhase::StepTerms GasPhase::solve(double time, const Particles& particles) {
    GasState& s = state_;
    const GasGrid& g = s.grid;
    const double dt = gas_dt_;
    const double rho = settings_.density;
    StepTerms terms{s.velocity, s.face_porosity, {}, {}, s.pressure_gradient, {}};
    auto& viscous_used = terms.viscous;
    auto& advection_used = terms.advection;

    update_porosity(s, particles, settings_.minimum_porosity);
    if (!porosity_shift_.empty()) {  // re-insertions since the last gas step (particle_moved)
        for (std::size_t c = 0; c < porosity_shift_.size(); ++c) s.previous_porosity[c] += porosity_shift_[c];
        porosity_shift_.clear();
    }
    inlet_velocity_ = settings_.inlet.at(time);
    // predictor
    std::array<std::vector<double>, 3> advection, viscous;
    for (int a = 0; a < 3; ++a) {
        const auto aa = static_cast<std::size_t>(a);
        double boundary_power = 0;
        momentum_terms(s, settings_, a, terms.old_face_porosity[aa], dt, advection[aa], viscous[aa], boundary_power);
        terms.boundary_kinetic_power += boundary_power;
    }
    const double first = s.has_previous_step ? 1.5 : 1.0, second = s.has_previous_step ? -0.5 : 0.0;
    for (int a = 0; a < 3; ++a) {
        viscous_used[static_cast<std::size_t>(a)].assign(g.face_count(a), 0.0);
        advection_used[static_cast<std::size_t>(a)].assign(g.face_count(a), 0.0);
    }
    s.distributor_force = 0;
    for_each_face(g, [&](int a, int i, int j, int k, std::size_t f, int along) {
        const auto aa = static_cast<std::size_t>(a);
        const double impulse = s.drag_impulse[aa][f] + s.pressure_force_impulse[aa][f];
        if (!updated_face(g, a, i, j, k)) {
            // the reaction on a boundary face goes to the wall or the distributor
            s.impulse_to_walls[a] += impulse;
            if (a == 2 && k == 0) s.distributor_force += impulse / dt;
            return;
        }
        const double reaction = -impulse / (dt * face_volume(a, along));
        const double adv = first * advection[aa][f] + second * s.previous_advection[aa][f];
        advection_used[aa][f] = adv;
        viscous_used[aa][f] = first * viscous[aa][f] + second * s.previous_viscous[aa][f];
        s.velocity[aa][f] += dt * (adv + viscous_used[aa][f] +
                                   (-s.pressure_gradient[aa][f] + reaction) / (rho * s.face_porosity[aa][f]) +
                                   settings_.gravity[a]);
    });
    for (int a = 0; a < 3; ++a) {
        s.previous_advection[static_cast<std::size_t>(a)] = std::move(advection[static_cast<std::size_t>(a)]);
        s.previous_viscous[static_cast<std::size_t>(a)] = std::move(viscous[static_cast<std::size_t>(a)]);
    }
    s.has_previous_step = true;
    apply_velocity_boundaries(s, inlet_velocity_);
    terms.predicted = s.velocity;
    projection_->project(s, rho, dt);
    for (int a = 0; a < 3; ++a) s.pressure_gradient[static_cast<std::size_t>(a)] = pressure_gradient_at_faces(s, a);
    return terms;
}

// The step's gas ledger and momentum audit (energy_, momentum_): each term booked as applied
// with the step's mean velocity ū = (u^k + u^{k+1})/2 (GasEnergy), the boundary and continuum
// terms beside them, the closure's check, and the Courant number the run's guard watches.
void GasPhase::audit_step(const StepTerms& terms) {
    GasState& s = state_;
    const GasGrid& g = s.grid;
    const double dt = gas_dt_;
    const double rho = settings_.density;
    const auto& old_velocity = terms.old_velocity;
    const auto& old_face_porosity = terms.old_face_porosity;
    const auto& viscous_used = terms.viscous;
    const auto& advection_used = terms.advection;
    Energy gravity = 0, viscous_power = 0, drag = 0, pressure_force = 0, advection_power = 0, porosity_kinetic = 0,
           pressure_work = 0, pressure_gradient_force_gas = 0, boundary_drag = 0, boundary_pressure_force = 0;
    s.max_courant = 0;
    for_each_face(g, [&](int a, int i, int j, int k, std::size_t f, int along) {
        const auto aa = static_cast<std::size_t>(a);
        const double mean = 0.5 * (old_velocity[aa][f] + s.velocity[aa][f]);
        if (!updated_face(g, a, i, j, k)) {
            // the reaction the distributor and the walls carry, moved at their prescribed velocity
            boundary_drag += s.drag_impulse[aa][f] * mean;
            boundary_pressure_force += s.pressure_force_impulse[aa][f] * mean;
            return;
        }
        const double volume = face_volume(a, along);
        const double mass = rho * s.face_porosity[aa][f] * volume;
        gravity += dt * mass * settings_.gravity[a] * mean;
        viscous_power += dt * mass * viscous_used[aa][f] * mean;
        drag += s.drag_impulse[aa][f] * mean;
        pressure_force += s.pressure_force_impulse[aa][f] * mean;
        // the Courant number the run's guard watches (Simulation::check)
        const double courant = std::fabs(s.velocity[aa][f]) * dt / g.h[a];
        if (!(courant <= s.max_courant)) {  // NaN counts as the largest
            s.max_courant = std::isnan(courant) ? std::numeric_limits<double>::infinity() : courant;
            s.courant_face[0] = a, s.courant_face[1] = i, s.courant_face[2] = j, s.courant_face[3] = k;
        }
        advection_power += dt * mass * advection_used[aa][f] * mean;
        porosity_kinetic += 0.5 * rho * (s.face_porosity[aa][f] - old_face_porosity[aa][f]) * old_velocity[aa][f] *
                            old_velocity[aa][f] * volume;
        // the predictor's -∇p^k, and the projection's correction as it changed the velocity
        const double old_gradient = terms.old_pressure_gradient[aa][f];
        pressure_work += -dt * old_gradient * mean * volume +
                         static_cast<Energy>(mass * mean) * (s.velocity[aa][f] - terms.predicted[aa][f]);
        pressure_gradient_force_gas += dt * (1 - s.face_porosity[aa][f]) * old_gradient * mean * volume;
        momentum_.from_particles[a] -= s.drag_impulse[aa][f] + s.pressure_force_impulse[aa][f];
        momentum_.pressure[a] -= dt * s.pressure_gradient[aa][f] * volume;
        momentum_.viscous[a] += dt * mass * viscous_used[aa][f];
        momentum_.gravity[a] += dt * mass * settings_.gravity[a];
        momentum_.advection[a] += dt * mass * advection_used[aa][f];
        momentum_.porosity_change[a] +=
            rho * (s.face_porosity[aa][f] - old_face_porosity[aa][f]) * old_velocity[aa][f] * volume;
    });
    const double area = g.h[0] * g.h[1];
    Energy pumping = 0, pressure_porosity = 0;
    const Energy flux = dt * terms.boundary_kinetic_power;
    for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
            const double w_in = s.velocity[2][g.face(2, i, j, 0)];
            const std::size_t top = g.face(2, i, j, g.n[2]);
            const double w_out = 0.5 * (old_velocity[2][top] + s.velocity[2][top]);
            pumping += dt * s.pressure[g.cell(i, j, 0)] * inlet_velocity_ * area;
            momentum_.net_inflow[2] += dt * rho * (inlet_velocity_ * w_in - s.face_porosity[2][top] * w_out * w_out) * area;
        }
    for (std::size_t c = 0; c < g.cells(); ++c)
        pressure_porosity += s.pressure[c] * (s.porosity[c] - s.previous_porosity[c]) * g.cell_volume();
    GasEnergy& e = energy_;
    e.advection_power += advection_power;
    e.porosity_kinetic += porosity_kinetic;
    e.pressure_work += pressure_work;
    e.work_gravity += gravity;
    e.viscous_dissipation -= viscous_power;
    e.drag_power += drag;
    e.pressure_force_power += pressure_force;
    e.pumping += pumping;
    e.kinetic_flux += flux;
    e.pressure_porosity_work += pressure_porosity;
    e.pressure_gradient_force_gas += pressure_gradient_force_gas;
    e.boundary_drag_power += boundary_drag;
    e.boundary_pressure_force_power += boundary_pressure_force;
    s.worst_courant = std::max(s.worst_courant, s.max_courant);
    e.kinetic = kinetic_energy();
    const Energy scale = e.scale();
    if (scale > 0) e.max_residual_rel = std::max(e.max_residual_rel, static_cast<double>(std::fabs(e.residual()) / scale));
}

void GasPhase::advance(double time, const Particles& particles) {
    audit_step(solve(time, particles));
    for (int a = 0; a < 3; ++a) {
        const auto aa = static_cast<std::size_t>(a);
        std::fill(state_.drag_impulse[aa].begin(), state_.drag_impulse[aa].end(), 0.0);
        std::fill(state_.pressure_force_impulse[aa].begin(), state_.pressure_force_impulse[aa].end(), 0.0);
    }
    ++gas_steps_;
}


nlohmann::json GasPhase::energy_json(Energy work_drag, Energy work_pressure_gradient) const {
    const GasEnergy& e = energy_;
    const Energy scale = e.scale();
    auto d = [](Energy x) { return static_cast<double>(x); };
    const double residual_rel = scale > 0 ? d(std::fabs(e.residual()) / scale) : 0.0;
    return {{"kinetic_J", d(e.kinetic)},
            {"kinetic_initial_J", d(e.initial_kinetic)},
            {"advection_power_J", d(e.advection_power)},
            {"porosity_kinetic_J", d(e.porosity_kinetic)},
            {"pressure_work_J", d(e.pressure_work)},
            {"work_gravity_J", d(e.work_gravity)},
            {"viscous_dissipation_J", d(e.viscous_dissipation)},
            {"drag_power_J", d(e.drag_power)},
            {"pressure_force_reaction_J", d(e.pressure_force_power)},
            {"residual_J", d(e.residual())},
            {"residual_rel", residual_rel},
            {"max_residual_rel", e.max_residual_rel},
            {"tolerance_rel", closure_tolerance},
            {"closed", e.max_residual_rel <= closure_tolerance},
            {"scale_J", d(scale)},
            {"pumping_J", d(e.pumping)},
            {"kinetic_energy_inflow_J", d(e.kinetic_flux)},
            {"pressure_porosity_work_J", d(e.pressure_porosity_work)},
            {"pressure_gradient_force_gas_J", d(e.pressure_gradient_force_gas)},
            {"boundary_drag_power_J", d(e.boundary_drag_power)},
            {"boundary_pressure_force_power_J", d(e.boundary_pressure_force_power)},
            {"work_on_particles_drag_J", d(work_drag)},
            {"slip_dissipation_J", d(e.slip_dissipation(work_drag))},
            {"work_on_particles_pressure_gradient_J", d(work_pressure_gradient)},
            {"numerical_advection_J", d(e.numerical_advection())},
            {"numerical_pressure_J", d(e.numerical_pressure())},
            {"numerical_pressure_gradient_force_J", d(e.numerical_pressure_gradient_force(work_pressure_gradient))},
            {"balance",
             "booked: kinetic - kinetic_initial = advection_power + porosity_kinetic + pressure_work + work_gravity - "
             "viscous_dissipation - drag_power - pressure_force_reaction + residual, each term as the gas step applied "
             "it with the mean of the old and new face velocity, so residual is round-off (max_residual_rel, checked "
             "after every gas step against tolerance_rel). numerical (zero in the continuum): numerical_advection = "
             "advection_power + porosity_kinetic - kinetic_energy_inflow; numerical_pressure = pressure_work + "
             "pressure_gradient_force_gas - (pumping - pressure_porosity_work); numerical_pressure_gradient_force = "
             "-(pressure_force_reaction + boundary_pressure_force_power) - pressure_gradient_force_gas + "
             "(work_on_particles_pressure_gradient - pressure_porosity_work). slip_dissipation = drag_power + "
             "boundary_drag_power - work_on_particles_drag"}};
}

nlohmann::json GasPhase::momentum_json() const {
    const GasMomentum& m = momentum_;
    const Vec3 change = momentum() - m.initial;
    const Vec3 external = m.pressure + m.viscous + m.gravity + m.net_inflow;
    const Vec3 residual = change - m.from_particles - external;
    double largest = 0;
    for (const Vec3& v : {m.from_particles, m.pressure, m.viscous, m.gravity, m.net_inflow, change})
        largest = std::max(largest, v.norm());
    auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    return {{"change_Ns", vec(change)},
            {"from_particles_Ns", vec(m.from_particles)},
            {"pressure_Ns", vec(m.pressure)},
            {"viscous_Ns", vec(m.viscous)},
            {"gravity_Ns", vec(m.gravity)},
            {"net_inflow_Ns", vec(m.net_inflow)},
            {"to_walls_from_particles_Ns", vec(state_.impulse_to_walls)},
            {"residual_Ns", vec(residual)},
            {"residual_advection_Ns", vec(m.advection + m.porosity_change - m.net_inflow)},
            {"residual_rel", largest > 0 ? residual.norm() / largest : 0.0},
            {"balance",
             "change = from_particles + pressure + viscous + gravity + net_inflow + residual [N s], vectors (x, y, z) "
             "of the gas momentum sum rho_f eps u V over the computed faces; pressure is the distributor's and the "
             "side walls' push (the discrete gradient's sum telescopes to them), viscous the wall shear, net_inflow "
             "the momentum carried in at the distributor less that carried out at the outlet; residual = "
             "residual_advection + the round-off, what the advective form and the porosity change leave beyond the "
             "net inflow; residual_rel against the largest term. The particles' reaction that falls on boundary "
             "faces (to_walls_from_particles) goes to the walls, not the gas: the particles' momentum change is "
             "gravity + wall contacts - from_particles + to_walls_from_particles, so gas + particles change by the "
             "external impulses alone, up to residual"}};
}

void GasPhase::write_state(StateWriter& w) const {
    const GasState& s = state_;
    for (int a = 0; a < 3; ++a) {
        const auto aa = static_cast<std::size_t>(a);
        w.f64s(s.velocity[aa]);
        w.f64s(s.face_porosity[aa]);
        w.f64s(s.pressure_gradient[aa]);
        w.f64s(s.previous_advection[aa]);
        w.f64s(s.previous_viscous[aa]);
        w.f64s(s.drag_impulse[aa]);
        w.f64s(s.pressure_force_impulse[aa]);
    }
    w.f64s(s.pressure);
    w.f64s(s.porosity);
    w.f64s(s.previous_porosity);
    w.f64s(porosity_shift_);
    w.flag(s.has_previous_step);
    w.vec(s.impulse_to_walls);
    w.f64(s.max_divergence);
    w.f64(s.worst_divergence);
    w.f64(s.worst_courant);
    w.f64(s.distributor_force);
    GasEnergy::for_each_field(energy_, [&w](const Energy& x) { w.energy(x); });
    w.f64(energy_.max_residual_rel);
    for (const Vec3& v : {momentum_.initial, momentum_.from_particles, momentum_.pressure, momentum_.viscous,
                          momentum_.gravity, momentum_.net_inflow, momentum_.advection, momentum_.porosity_change})
        w.vec(v);
    w.u64(gas_steps_);
    w.f64(inlet_velocity_);
    const ParticleCoupling& c = coupling_;
    w.vecs(c.position);
    w.vecs(c.gas_velocity);
    w.f64s(c.porosity);
    w.vecs(c.pressure_gradient_force);
    std::vector<double> factors;
    factors.reserve(4 * c.size());
    for (const fluid::DiFeliceFactors& f : c.drag_factors)
        factors.insert(factors.end(), {f.reynolds_per_speed, f.viscous_root, f.scale, f.log_porosity});
    w.f64s(factors);
    w.vecs(c.drag_impulse);
    w.vecs(c.pressure_gradient_impulse);
    w.vecs(forces_.drag);
    w.vecs(forces_.pressure_gradient);
}

void GasPhase::read_state(StateReader& r) {
    GasState& s = state_;
    auto fits = [](std::vector<double> v, std::size_t n) {
        if (v.size() != n) throw CheckpointError("the checkpoint's gas grid does not match the run's");
        return v;
    };
    for (int a = 0; a < 3; ++a) {
        const auto aa = static_cast<std::size_t>(a);
        const std::size_t n = s.grid.face_count(a);
        s.velocity[aa] = fits(r.f64s(), n);
        s.face_porosity[aa] = fits(r.f64s(), n);
        s.pressure_gradient[aa] = fits(r.f64s(), n);
        s.previous_advection[aa] = fits(r.f64s(), n);
        s.previous_viscous[aa] = fits(r.f64s(), n);
        s.drag_impulse[aa] = fits(r.f64s(), n);
        s.pressure_force_impulse[aa] = fits(r.f64s(), n);
    }
    s.pressure = fits(r.f64s(), s.grid.cells());
    s.porosity = fits(r.f64s(), s.grid.cells());
    s.previous_porosity = fits(r.f64s(), s.grid.cells());
    porosity_shift_ = r.f64s();
    if (!porosity_shift_.empty() && porosity_shift_.size() != s.grid.cells())
        throw CheckpointError("inconsistent porosity shift array in the gas state");
    s.has_previous_step = r.flag();
    s.impulse_to_walls = r.vec();
    s.max_divergence = r.f64();
    s.worst_divergence = r.f64();
    s.worst_courant = r.f64();
    s.distributor_force = r.f64();
    GasEnergy::for_each_field(energy_, [&r](Energy& x) { x = r.energy(); });
    energy_.max_residual_rel = r.f64();
    for (Vec3* v : {&momentum_.initial, &momentum_.from_particles, &momentum_.pressure, &momentum_.viscous,
                    &momentum_.gravity, &momentum_.net_inflow, &momentum_.advection, &momentum_.porosity_change})
        *v = r.vec();
    gas_steps_ = r.u64();
    inlet_velocity_ = r.f64();
    ParticleCoupling& c = coupling_;
    const std::size_t n = c.size();
    auto vectors = [&](std::vector<Vec3> v) {
        if (v.size() != n) throw CheckpointError("the checkpoint's gas coupling does not fit its particles");
        return v;
    };
    c.position = vectors(r.vecs());
    c.gas_velocity = vectors(r.vecs());
    c.porosity = r.f64s();
    c.pressure_gradient_force = vectors(r.vecs());
    const std::vector<double> factors = r.f64s();
    if (c.porosity.size() != n || factors.size() != 4 * n)
        throw CheckpointError("the checkpoint's gas coupling does not fit its particles");
    for (std::size_t i = 0; i < n; ++i)
        c.drag_factors[i] = {factors[4 * i], factors[4 * i + 1], factors[4 * i + 2], factors[4 * i + 3]};
    c.drag_impulse = vectors(r.vecs());
    c.pressure_gradient_impulse = vectors(r.vecs());
    forces_.drag = vectors(r.vecs());
    forces_.pressure_gradient = vectors(r.vecs());
}

}  // namespace cascade
