// Case `fluidization`: the paper's second system, a gas-fluidized bed (issue 5). N spheres are
// poured at rest into a pseudo-2-D column (width × depth × height, a few diameters deep) with the
// gas at rest and settle for --settle-time; then the superficial gas velocity at the distributor
// rises linearly to --velocity-max over --ramp-time, holds for --hold-time, and falls back to 0
// over --ramp-time (or is held at --superficial-velocity). The gas is model A on a staggered grid
// of --cells-x × --cells-y × --cells-z cells over the column (core/gas_phase.hpp), coupled through
// Di Felice drag and the pressure-gradient force; the DEM walls keep the particles in.
//
// Results: the pressure drop against the superficial velocity on both branches, its plateau
// against the bed's buoyant weight per area, and the minimum fluidization velocity from each
// branch against Ergun, Wen & Yu and what the implemented drag implies at the settled porosity.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <gsl/gsl_rng.h>

#include "cases/case.hpp"
#include "cases/random_packing.hpp"
#include "core/fluid_forces.hpp"
#include "core/profiles.hpp"

namespace cascade {
namespace {

class FluidizationCase final : public Case {
public:
    std::string name() const override { return "fluidization"; }
    std::string description() const override {
        return "a pseudo-2-D gas-fluidized bed: fixed bed to fluidized and back as the gas velocity rises and falls";
    }
    void set_defaults(CommonOptions& o) const override {
        // the glass-like spheres of the settling case (issue 4), 2 mm, in air
        o.diameter = 2e-3;
        o.material = Material{2500.0, 1e7, 0.3, 0.3, 1e-5, 0.3, 0.3};
    }
    void add_options(CLI::App& app) override {
        app.add_option("--particles", count_, "number of spheres")->capture_default_str();
        app.add_option("--bed-width", width_, "column width along x [m]")->capture_default_str();
        app.add_option("--bed-depth", depth_, "column depth along y [m] (a pseudo-2-D bed: a few diameters)")
            ->capture_default_str();
        app.add_option("--column-height", height_, "column height [m]: the gas grid's height and the lid")
            ->capture_default_str();
        app.add_option("--gas-density", gas_.density, "gas density rho_f [kg/m^3]")->capture_default_str();
        app.add_option("--gas-viscosity", gas_.viscosity, "gas dynamic viscosity mu_f [Pa s]")->capture_default_str();
        app.add_option("--cells-x", cells_[0], "gas cells across the width")->capture_default_str();
        app.add_option("--cells-y", cells_[1], "gas cells across the depth")->capture_default_str();
        app.add_option("--cells-z", cells_[2], "gas cells up the column")->capture_default_str();
        app.add_option("--superficial-velocity", constant_velocity_,
                       "constant superficial gas velocity U after the settling [m/s] (instead of the ramp)")
            ->capture_default_str();
        app.add_option("--velocity-max", velocity_max_, "the ramp's largest superficial velocity [m/s]")
            ->capture_default_str();
        app.add_option("--ramp-time", ramp_time_, "time of the ramp up, and of the ramp down [s]")->capture_default_str();
        app.add_option("--hold-time", hold_time_, "time at --velocity-max between the ramps [s]")->capture_default_str();
        app.add_option("--settle-time", settle_time_, "time the poured bed settles with the gas at rest [s]")
            ->capture_default_str();
        app.add_option("--gas-substeps", substeps_,
                       "DEM steps per gas step (0: the largest whole number with a gas step of at most 1e-4 s)")
            ->capture_default_str();
        app.add_option("--gas-walls", wall_kind_, "gas boundary condition on the side walls: no-slip | free-slip")
            ->check(CLI::IsMember({"no-slip", "free-slip"}))
            ->capture_default_str();
        app.add_option("--gravity", gravity_, "gravitational acceleration along -z [m/s^2]")->capture_default_str();
    }
    Scene build(const CommonOptions& o) override;
    double expected_impact_speed(const Scene&) const override {
        return std::max(std::sqrt(2 * gravity_ * fill_height_), std::max(velocity_max_, constant_velocity_));
    }
    double default_t_end(const Scene&, const TimeStepEstimate&) const override {
        return constant_velocity_ > 0 ? settle_time_ + 1.0 : settle_time_ + 2 * ramp_time_ + hold_time_;
    }
    void observe(const Simulation& sim) override;
    nlohmann::json results(const Simulation& sim) const override;
    nlohmann::json effective_parameters() const override {
        return {{"gas-substeps", substeps_used_}, {"particles", count_}};
    }
    nlohmann::json observation_state() const override {
        return {{"time", times_}, {"velocity", velocities_}, {"pressure_drop", pressure_drops_},
                {"bed_height", bed_heights_}, {"settled_height", settled_height_},
                {"settled_porosity", std::isfinite(settled_porosity_) ? nlohmann::json(settled_porosity_) : nlohmann::json()},
                {"last_gas_step", last_gas_step_}};
    }
    void restore_observation_state(const nlohmann::json& j) override {
        times_ = j.at("time").get<std::vector<double>>();
        velocities_ = j.at("velocity").get<std::vector<double>>();
        pressure_drops_ = j.at("pressure_drop").get<std::vector<double>>();
        bed_heights_ = j.at("bed_height").get<std::vector<double>>();
        settled_height_ = j.at("settled_height").get<double>();
        settled_porosity_ = j.at("settled_porosity").is_null() ? std::numeric_limits<double>::quiet_NaN()
                                                                : j.at("settled_porosity").get<double>();
        last_gas_step_ = j.at("last_gas_step").get<std::uint64_t>();
    }

private:
    double frictional_pressure_drop(const GasPhase& gas) const { return gas.pressure_drop(); }
    // Mean porosity of the gas cells that lie wholly below 80 % of the bed height.
    static double bed_porosity(const GasState& gas, double bed_top) {
        const GasGrid& g = gas.grid;
        double sum = 0;
        int cells = 0;
        for (int k = 0; (k + 1) * g.h[2] <= 0.8 * bed_top; ++k)
            for (int j = 0; j < g.n[1]; ++j)
                for (int i = 0; i < g.n[0]; ++i) {
                    sum += gas.porosity[g.cell(i, j, k)];
                    ++cells;
                }
        return cells ? sum / cells : std::numeric_limits<double>::quiet_NaN();
    }
    double buoyant_weight_per_area(const Particles& p) const {
        double w = 0;
        for (std::size_t i = 0; i < p.size(); ++i) w += p.mass[i] * gravity_ * (1 - gas_.density / density_);
        return w / (width_ * depth_);
    }

    int count_ = 1000;
    double width_ = 0.04, depth_ = 0.006, height_ = 0.12;
    int cells_[3] = {8, 1, 24};
    GasSettings gas_;
    double constant_velocity_ = 0;
    double velocity_max_ = 2.0, ramp_time_ = 0.8, hold_time_ = 0.4, settle_time_ = 0.3;
    int substeps_ = 0;
    int substeps_used_ = 0;
    std::string wall_kind_ = "no-slip";
    double gravity_ = 9.81;
    double fill_height_ = 0;
    double density_ = 2500, diameter_ = 2e-3;
    // every 10th gas step after the settling: time, U, frictional Δp, bed height
    std::vector<double> times_, velocities_, pressure_drops_, bed_heights_;
    double settled_height_ = 0, settled_porosity_ = std::numeric_limits<double>::quiet_NaN();
    std::uint64_t last_gas_step_ = 0;
};

double bed_height(const Particles& p) { return centre_height_quantile(p, 0.99); }

Scene FluidizationCase::build(const CommonOptions& o) {
    if (count_ < 1 || count_ > 200000)
        throw InputError("--particles = " + std::to_string(count_) + " is outside [1, 200000]");
    require_positive("bed-width", width_, "m");
    require_positive("bed-depth", depth_, "m");
    require_positive("column-height", height_, "m");
    require_positive("gas-density", gas_.density, "kg/m^3");
    require_positive("gas-viscosity", gas_.viscosity, "Pa s");
    require_positive("gravity", gravity_, "m/s^2");
    require_non_negative("superficial-velocity", constant_velocity_, "m/s");
    require_non_negative("velocity-max", velocity_max_, "m/s");
    require_non_negative("hold-time", hold_time_, "s");
    require_non_negative("settle-time", settle_time_, "s");
    if (constant_velocity_ == 0) require_positive("ramp-time", ramp_time_, "s");
    if (gas_.density >= o.material.density)
        throw InputError("--gas-density = " + std::to_string(gas_.density) +
                         " kg/m^3 is not below the particles' density: the bed would float");
    const char* names[3] = {"cells-x", "cells-y", "cells-z"};
    for (int a = 0; a < 3; ++a)
        if (cells_[a] < 1 || cells_[a] > 2000)
            throw InputError(std::string("--") + names[a] + " = " + std::to_string(cells_[a]) + " is outside [1, 2000]");
    if (cells_[2] < 2) throw InputError("--cells-z = 1: the column needs at least 2 gas cells in height");
    if (static_cast<double>(cells_[0]) * cells_[1] * cells_[2] > 2e6)
        throw InputError("more than 2e6 gas cells: use a coarser grid");
    if (substeps_ < 0) throw InputError("--gas-substeps = " + std::to_string(substeps_) + " is negative");
    density_ = o.material.density;
    diameter_ = o.diameter;
    const double cell_min = std::min({width_ / cells_[0], depth_ / cells_[1], height_ / cells_[2]});
    if (cell_min < o.diameter)
        throw InputError("a gas cell (" + std::to_string(cell_min) + " m) is smaller than a particle (" +
                         std::to_string(o.diameter) + " m): the porosity of model A needs cells of a few diameters; "
                         "use fewer cells");

    Scene s;
    s.material = o.material;
    s.gravity = Vec3(0, 0, -gravity_);
    // poured from rest: the spheres fill 0.25 of the lowest part of the column, at most all of it
    const double volume = count_ * M_PI / 6 * o.diameter * o.diameter * o.diameter;
    fill_height_ = std::min(height_, volume / (0.25 * width_ * depth_));
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), o.seed);
    const std::vector<double> diameters(static_cast<std::size_t>(count_), o.diameter);
    for (const Vec3& x : random_sequential_positions(diameters, Vec3(width_, depth_, fill_height_), rng.get()))
        s.particles.add(x, Vec3::Zero(), Vec3::Zero(), 0.5 * o.diameter, o.material.density);
    s.walls = box_walls(width_, depth_, height_, true);
    s.domain_low = Vec3::Zero();
    s.domain_high = Vec3(width_, depth_, height_);

    GasConfig gas;
    gas.grid = GasGrid(cells_[0], cells_[1], cells_[2], width_, depth_, height_);
    gas.settings = gas_;
    gas.settings.gravity = s.gravity;
    gas.settings.free_slip[0] = gas.settings.free_slip[1] = wall_kind_ == "free-slip";
    gas.settings.inlet.start_time = settle_time_;
    if (constant_velocity_ > 0) {
        gas.settings.inlet.constant = constant_velocity_;
    } else {
        gas.settings.inlet.maximum = velocity_max_;
        gas.settings.inlet.ramp_time = ramp_time_;
        gas.settings.inlet.hold_time = hold_time_;
    }
    gas.substeps = substeps_;  // 0: the driver chooses from dt (target 1e-4 s)
    gas.target_dt = 1e-4;
    s.gas = gas;
    return s;
}

void FluidizationCase::observe(const Simulation& sim) {
    const GasPhase* gas = sim.gas();
    if (!gas) return;
    substeps_used_ = gas->substeps();
    if (gas->gas_steps() == last_gas_step_) return;
    last_gas_step_ = gas->gas_steps();
    if (sim.time() < settle_time_) {
        return;
    }
    if (settled_height_ == 0) {
        settled_height_ = bed_height(sim.particles());
        settled_porosity_ = bed_porosity(gas->state(), settled_height_);
    }
    if (last_gas_step_ % 10 != 0) return;
    times_.push_back(sim.time());
    velocities_.push_back(gas->superficial_velocity());
    pressure_drops_.push_back(frictional_pressure_drop(*gas));
    bed_heights_.push_back(bed_height(sim.particles()));
}

// U_mf of one branch: Δp = a U + b U² (Ergun's form, least squares through the origin) fitted
// to the branch's points below 80 % of the plateau, solved for Δp = plateau.
nlohmann::json branch_minimum_fluidization(const std::vector<double>& u, const std::vector<double>& dp, double plateau) {
    double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    int used = 0;
    for (std::size_t k = 0; k < u.size(); ++k) {
        if (dp[k] >= 0.8 * plateau || u[k] <= 0) continue;
        const double x1 = u[k], x2 = u[k] * u[k];
        s11 += x1 * x1, s12 += x1 * x2, s22 += x2 * x2, r1 += x1 * dp[k], r2 += x2 * dp[k];
        ++used;
    }
    const double det = s11 * s22 - s12 * s12;
    if (used < 5 || !(std::fabs(det) > 0)) return nullptr;
    const double a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
    if (std::fabs(b) < 1e-12 * std::fabs(a)) return plateau / a;
    const double disc = a * a + 4 * b * plateau;
    if (disc < 0) return nullptr;
    return (-a + std::sqrt(disc)) / (2 * b);
}

nlohmann::json FluidizationCase::results(const Simulation& sim) const {
    const Particles& p = sim.particles();
    const double weight = buoyant_weight_per_area(p);
    // branches by time: rising while U grows, falling after the hold
    const InletSchedule& inlet = sim.gas()->settings().inlet;
    std::vector<double> rising_u, rising_dp, falling_u, falling_dp, hold;
    for (std::size_t k = 0; k < times_.size(); ++k) {
        const double s = times_[k] - inlet.start_time;
        if (inlet.ramp_time <= 0) {
            hold.push_back(pressure_drops_[k]);
        } else if (s < inlet.ramp_time) {
            rising_u.push_back(velocities_[k]), rising_dp.push_back(pressure_drops_[k]);
        } else if (s < inlet.ramp_time + inlet.hold_time) {
            // the plateau: the hold's last three quarters (the overshoot of a fixed bed breaking up comes first)
            if (s >= inlet.ramp_time + 0.25 * inlet.hold_time) hold.push_back(pressure_drops_[k]);
        } else {
            falling_u.push_back(velocities_[k]), falling_dp.push_back(pressure_drops_[k]);
        }
    }
    double plateau = 0;
    for (double x : hold) plateau += x;
    nlohmann::json plateau_json = nullptr;
    if (!hold.empty()) plateau_json = plateau /= static_cast<double>(hold.size());
    // the settled bed: the mean porosity of the gas cells below 80 % of its height
    const double settled_porosity = settled_porosity_;
    // what the implemented drag implies: the drag that carries a particle's buoyant weight at the
    // settled porosity, f_d = ε (ρ_p - ρ_f) V g (with f_pg = -V ∇p and ε ∇p = -F + ρ_f ε g), solved
    // for U = ε |u| by bisection
    nlohmann::json implied = nullptr;
    if (std::isfinite(settled_porosity)) {
        const double eps = settled_porosity, v = M_PI / 6 * diameter_ * diameter_ * diameter_;
        const double target = eps * (density_ - gas_.density) * v * gravity_;
        double lo = 0, hi = 100;
        for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            const double f = fluid::di_felice_drag(gas_.density, gas_.viscosity, diameter_, eps, Vec3(0, 0, mid / eps)).z();
            (f < target ? lo : hi) = mid;
        }
        implied = 0.5 * (lo + hi);
    }
    nlohmann::json ergun = nullptr;
    if (std::isfinite(settled_porosity))
        ergun = fluid::ergun_minimum_fluidization(gas_.density, gas_.viscosity, density_, diameter_, gravity_, settled_porosity);
    const nlohmann::json rising = hold.empty() ? nlohmann::json() : branch_minimum_fluidization(rising_u, rising_dp, plateau);
    const nlohmann::json falling = hold.empty() ? nlohmann::json() : branch_minimum_fluidization(falling_u, falling_dp, plateau);
    return {{"minimum_fluidization_velocity",
             {{"rising", rising},
              {"falling", falling},
              {"method", "intersection of the plateau (mean pressure drop over the last three quarters of the hold) "
                         "with dp = a U + b U^2 fitted by least squares through the origin to the branch's points "
                         "below 80 % of the plateau"}}},
            {"minimum_fluidization_velocity_implied", implied},
            {"minimum_fluidization_velocity_ergun", ergun},
            {"minimum_fluidization_velocity_wen_yu",
             fluid::wen_yu_minimum_fluidization(gas_.density, gas_.viscosity, density_, diameter_, gravity_)},
            {"pressure_drop_plateau", plateau_json},
            {"bed_weight_per_area", weight},
            {"plateau_over_weight", hold.empty() ? nlohmann::json() : nlohmann::json(plateau / weight)},
            {"settled_bed_height", settled_height_},
            {"settled_bed_porosity", std::isfinite(settled_porosity) ? nlohmann::json(settled_porosity) : nlohmann::json()},
            {"gas_step", sim.gas()->gas_dt()},
            {"gas_substeps", sim.gas()->substeps()},
            {"max_continuity_residual", sim.gas()->state().worst_divergence},
            {"pressure_drop_history",
             {{"time", times_}, {"superficial_velocity", velocities_}, {"pressure_drop", pressure_drops_},
              {"bed_height", bed_heights_}}}};
}

}  // namespace

std::unique_ptr<Case> make_fluidization_case() { return std::make_unique<FluidizationCase>(); }

}  // namespace cascade
