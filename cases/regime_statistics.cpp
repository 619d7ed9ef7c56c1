#include "cases/regime_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "cases/batch_statistics.hpp"
#include "core/ledger/ledger.hpp"
#include "core/gas/fluid_forces.hpp"
#include "core/io/profiles.hpp"
#include "core/ledger/ledger_channels.hpp"

namespace cascade {

namespace {

constexpr double histogram_bin = 0.05;  // of |F_c| / (m g)
constexpr std::size_t histogram_bins = 80;  // 0 to 4, the last bin holds everything above
constexpr std::size_t batches = 8;

nlohmann::json channels_json(const LedgerSnapshot& s) {
    nlohmann::json j;
    for (const auto& [name, value] : s.channels) j[name] = static_cast<double>(value);
    return j;
}

nlohmann::json gas_json(const GasEnergy& e) {
    return {{"pumping", static_cast<double>(e.pumping)},
            {"kinetic_flux", static_cast<double>(e.kinetic_flux)},
            {"work_gravity", static_cast<double>(e.work_gravity)},  // the gas's own work of gravity: not a ledger channel
            {"viscous_dissipation", static_cast<double>(e.viscous_dissipation)},
            {"drag_power", static_cast<double>(e.drag_power)},
            {"boundary_drag_power", static_cast<double>(e.boundary_drag_power)},
            {"pressure_force_power", static_cast<double>(e.pressure_force_power)},
            {"kinetic", static_cast<double>(e.kinetic)}};
}

}  // namespace

void RegimeStatistics::count_collisions(const Simulation& sim) {
    const EvaluationResult& e = sim.last_evaluation();
    collisions_pp_ += e.contacts_begun[particle_particle];
    collisions_pw_ += e.contacts_begun[particle_wall];
    collision_time_ += sim.dt();
}

void RegimeStatistics::sample(const Simulation& sim, double surface_solids_fraction) {
    const Particles& p = sim.particles();
    const GasPhase& gas = *sim.gas();
    const FluidForces& fluid = sim.fluid_forces();
    const Vec3 g = sim.scene().gravity;
    if (histogram_.empty()) histogram_.assign(histogram_bins, 0.0);
    const GasGrid& grid = gas.state().grid;
    if (solids_fraction_.empty()) solids_fraction_.assign(static_cast<std::size_t>(grid.n[2]), 0.0);

    time_.push_back(sim.time());
    overall_.push_back(gas.frictional_pressure_drop());
    bed_.push_back(gas.pressure_drop_below(tap_height_));
    // The effective contact force of a particle: the resultant of all its contact forces
    // (particles and walls) at the last evaluation, |Σ_c f_c|, over its weight m |g|. The total
    // force holds gravity, the contacts and the fluid's forces: the contacts are what is left.
    double force_sum = 0, above = 0, vertical = 0, weight = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 contact = p.force[i] - p.mass[i] * g - fluid.drag[i] - fluid.pressure_gradient[i];
        const double ratio = contact.norm() / (p.mass[i] * gravity_);
        force_sum += ratio;
        vertical += contact.z();
        weight += p.mass[i] * gravity_;
        histogram_[std::min(histogram_bins - 1, static_cast<std::size_t>(ratio / histogram_bin))] += 1;
        if (p.position[i].z() > tap_height_) above += 1;
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, p.size()));
    contact_force_.push_back(force_sum / n);
    contact_support_.push_back(weight > 0 ? vertical / weight : 0.0);
    above_tap_.push_back(above / n);
    const EvaluationResult& e = sim.last_evaluation();
    coordination_.push_back((2.0 * static_cast<double>(e.live_contacts[particle_particle]) +
                             static_cast<double>(e.live_contacts[particle_wall])) / n);
    std::vector<double> layer_fraction(static_cast<std::size_t>(grid.n[2]));
    for (int k = 0; k < grid.n[2]; ++k) {
        double sum = 0;
        for (int j = 0; j < grid.n[1]; ++j)
            for (int i = 0; i < grid.n[0]; ++i) sum += 1 - gas.state().porosity[grid.cell(i, j, k)];
        layer_fraction[static_cast<std::size_t>(k)] = sum / (grid.n[0] * grid.n[1]);
        solids_fraction_[static_cast<std::size_t>(k)] += layer_fraction[static_cast<std::size_t>(k)];
    }
    // the suspension: the bed below its surface, or the whole column when no layer is that dense
    const double surface = surface_height(layer_fraction, 0.0, grid.h[2], surface_solids_fraction);
    const double height = std::isnan(surface) ? grid.length[2] : std::min(surface, grid.length[2]);
    suspension_height_.push_back(height);
    suspension_solids_fraction_.push_back(solids_fraction_below(layer_fraction, 0.0, grid.h[2], height));
    double momentum = 0, mass = 0;
    for (std::size_t i = 0; i < p.size(); ++i) momentum += p.mass[i] * p.velocity[i].z(), mass += p.mass[i];
    solids_velocity_.push_back(mass > 0 ? momentum / mass : 0.0);
    superficial_velocity_.push_back(gas.superficial_velocity());
    // the raw ledger (it includes the booked-ahead half kick, ledger.hpp: an offset of h times
    // the power, 1e-5 of a second's window at the default dt, which the differences keep)
    const LedgerSnapshot s = snapshot(sim.ledger(), p, g, sim.dt());
    gas_work_.push_back(
        static_cast<double>(s.value(channel_name("work_drag")) + s.value(channel_name("work_pressure_gradient"))));
    other_work_.push_back(static_cast<double>(s.work_in) - gas_work_.back());
    dissipated_.push_back(static_cast<double>(s.dissipated + s.numerical));
    stocks_.push_back(static_cast<double>(s.stock_change));
    slip_.push_back(static_cast<double>(gas.energy().slip_dissipation(s.value(channel_name("work_drag")))));
    if (first_channels_.is_null()) {
        first_channels_ = channels_json(s);
        first_gas_ = gas_json(gas.energy());
        first_recirculated_ = sim.ledger().recirculated;
        first_kinetic_carried_ = static_cast<double>(sim.ledger().recirculation_kinetic_carried);
    }
}

// The window's statistics (cases/README.md, flow regimes): contacts, pressure drops, mean powers
// and the power balance with its batch errors, one contract key after another; long (about 130
// lines) for the number of keys.
nlohmann::json RegimeStatistics::results(const Simulation& sim) const {
    if (time_.size() < 2) return nullptr;
    const Particles& p = sim.particles();
    const double span = time_.back() - time_.front();
    const double n = static_cast<double>(p.size());
    const double samples = static_cast<double>(time_.size());
    const GasGrid& grid = sim.gas()->state().grid;
    double particle_mass = 0;
    for (double m : p.mass) particle_mass += m;
    const double area = grid.length[0] * grid.length[1];

    auto summary = [&](const std::vector<double>& x) {
        return nlohmann::json{{"mean", mean(x)}, {"std", standard_deviation(x)}, {"standard_error", batch_standard_error(x, batches)}};
    };
    nlohmann::json r;
    r["window"] = {{"start", time_.front()}, {"end", time_.back()}, {"samples", time_.size()},
                   {"meaning", "time-averaged over the samples (every 10th gas step) from --statistics-start to t_end; "
                               "std is the fluctuation over time, standard_error that of the mean from 8 batch means"}};
    r["bed_weight_per_area"] = weight_per_area_;
    r["pressure_drop_overall"] = summary(overall_);
    r["pressure_drop_overall"]["meaning"] =
        "frictional pressure drop across the whole column, distributor to outlet (GasPhase::frictional_pressure_drop) [Pa]";
    r["pressure_drop_bed"] = summary(bed_);
    r["pressure_drop_bed"]["tap_height"] = tap_height_;
    r["pressure_drop_bed"]["meaning"] =
        "pressure drop from the distributor to the tap at tap_height, less the gas's hydrostatic head "
        "(GasPhase::pressure_drop_below) [Pa]";
    r["pressure_drop_bed_over_weight"] = mean(bed_) / weight_per_area_;
    r["pressure_drop_overall_over_weight"] = mean(overall_) / weight_per_area_;
    r["pressure_drop_bed_fluctuation"] = standard_deviation(bed_) / weight_per_area_;
    std::vector<double> distribution(histogram_.size());
    for (std::size_t b = 0; b < histogram_.size(); ++b) distribution[b] = histogram_[b] / (samples * n);
    r["effective_contact_force"] = summary(contact_force_);
    r["effective_contact_force"]["distribution"] = {
        {"bin_width", histogram_bin}, {"fraction", distribution},
        {"meaning", "fraction of particle samples with |F_c|/(m g) in [k w, (k+1) w); the last bin holds all above"}};
    r["effective_contact_force"]["meaning"] =
        "|resultant contact force on a particle (particles and walls)| / (m |g|), averaged over all particles at each "
        "sample; mean and std over the samples";
    r["contact_support"] = summary(contact_support_);
    r["contact_support"]["meaning"] =
        "the vertical resultant of all contact forces on all particles over their weight, Σ F_c,z / Σ m |g| (particle-"
        "particle forces cancel in the sum: what the floor and the walls carry); mean and std over the samples";
    r["coordination_number"] = mean(coordination_);
    r["fraction_above_tap"] = mean(above_tap_);
    std::vector<double> z, fraction;
    for (std::size_t k = 0; k < solids_fraction_.size(); ++k) {
        z.push_back((static_cast<double>(k) + 0.5) * grid.h[2]);
        fraction.push_back(solids_fraction_[k] / samples);
    }
    r["solids_fraction_profile"] = {{"z", z}, {"solids_fraction", fraction},
                                    {"meaning", "1 - porosity of each gas layer, averaged over the layer and the samples"}};
    const double t = collision_time_ > 0 ? collision_time_ : span;
    r["collision_frequency_pp"] = 2.0 * static_cast<double>(collisions_pp_) / (n * t);
    r["collision_frequency_pw"] = static_cast<double>(collisions_pw_) / (n * t);
    r["collision_frequency_meaning"] =
        "contacts that began per particle per second [1/s]: a particle-particle contact counts for both particles";
    const std::uint64_t recirculated = sim.ledger().recirculated - first_recirculated_;
    r["recirculated"] = recirculated;
    r["solids_flux"] = static_cast<double>(recirculated) * (particle_mass / n) / (area * span);
    r["solids_flux_meaning"] = "mass of the particles re-inserted per cross-section area and time [kg/(m^2 s)]";
    r["recirculation_kinetic_power"] =
        (static_cast<double>(sim.ledger().recirculation_kinetic_carried) - first_kinetic_carried_) / span;

    // Mean powers [W]: each channel's change over the window over its length
    const LedgerSnapshot last = snapshot(sim.ledger(), p, sim.scene().gravity, sim.dt());
    nlohmann::json power;
    for (const auto& [name, value] : last.channels) {
        const LedgerChannel* c = ledger_channel_of(name);
        if (!c || (c->kind != ChannelKind::work && c->kind != ChannelKind::dissipation)) continue;
        power[name] = (static_cast<double>(value) - first_channels_.at(name).get<double>()) / span;
    }
    r["power"] = power;
    // The balance: P_gas + P_other - P_dissipated = dE/dt (stocks: kinetic and elastic). Batch
    // errors from 8 consecutive batches of the window: of the imbalance, and of gas - dissipation
    // (which also carries the fluctuation of gravity's work as the bed rises and falls).
    const std::vector<double> gas_power = batch_rates(gas_work_), other_power = batch_rates(other_work_),
                              dissipation_rates = batch_rates(dissipated_);
    std::vector<double> imbalance, gas_minus_dissipation;
    for (std::size_t k = 0; k < gas_power.size(); ++k) {
        gas_minus_dissipation.push_back(gas_power[k] - dissipation_rates[k]);
        imbalance.push_back(gas_power[k] + other_power[k] - dissipation_rates[k]);
    }
    const double gas = (gas_work_.back() - gas_work_.front()) / span;
    const double other = (other_work_.back() - other_work_.front()) / span;
    const double dissipation = (dissipated_.back() - dissipated_.front()) / span;
    const double lift = -(power.at(channel_name("work_gravity")).get<double>() +
                          power.value(channel_name("work_recirculation"), 0.0));
    // a bed at rest has no fluctuation to compare with: within 1e-3 of the power that flows counts too
    const double throughput = std::fabs(gas) + std::fabs(other) + std::fabs(dissipation);
    auto within = [&](double value, double error) {
        return std::fabs(value) <= (std::isfinite(error) ? 2 * error : 0.0) || std::fabs(value) <= 1e-3 * throughput;
    };
    const double error = standard_error_from_batches(imbalance), gd_error = standard_error_from_batches(gas_minus_dissipation);
    r["balance"] = {{"gas_power", gas},
                    {"gas_power_standard_error", standard_error_from_batches(gas_power)},
                    {"dissipation_power", dissipation},
                    {"lift_power", lift},
                    {"other_power", other},
                    {"imbalance", gas + other - dissipation},
                    {"stock_change_rate", (stocks_.back() - stocks_.front()) / span},
                    {"imbalance_standard_error", error},
                    {"steady", within(gas + other - dissipation, error)},
                    {"gas_minus_dissipation", gas - dissipation},
                    {"gas_minus_dissipation_standard_error", gd_error},
                    {"gas_equals_dissipation", within(gas - dissipation, gd_error)},
                    {"meaning",
                     "mean powers over the window [W]: gas_power = work_drag + work_pressure_gradient; other_power = "
                     "work_gravity + work_boundaries + work_tangential_law + work_recirculation; dissipation_power = every "
                     "dissipation_* channel and the numerical ones, contact_release_normal and damping_prediction (the "
                     "integration error); lift_power = -(work_gravity + work_recirculation), what the gas spends lifting "
                     "the solids that leave the top (and, with --reinsert-velocity rest, their exit kinetic energy); "
                     "imbalance = gas + other - dissipation = the rate of change of the kinetic and elastic stocks; "
                     "*_standard_error from 8 consecutive batches of the window; steady: |imbalance| within 2 standard "
                     "errors (or within 1e-3 of |gas| + |other| + |dissipation|, for a bed at rest); "
                     "gas_equals_dissipation: the same test of gas_minus_dissipation, the paper's statement for a "
                     "statistically steady bed with no net lift"}};
    // The gas's own budget over the window [W]
    const nlohmann::json last_gas = gas_json(sim.gas()->energy());
    nlohmann::json gas_budget;
    for (auto it = last_gas.begin(); it != last_gas.end(); ++it)
        gas_budget[it.key() == "kinetic" ? "kinetic_change" : it.key()] =
            (it.value().get<double>() - first_gas_.at(it.key()).get<double>()) / span;
    gas_budget["slip_dissipation"] = gas_budget["drag_power"].get<double>() +
                                     gas_budget["boundary_drag_power"].get<double>() -
                                     power.value(channel_name("work_drag"), 0.0);
    gas_budget["meaning"] =
        "the gas's energy budget over the window [W] (core/gas/gas_state.hpp GasEnergy): pumping = the distributor's "
        "pressure work; drag_power = what drag takes from the gas (boundary_drag_power: from the distributor's faces); "
        "slip_dissipation = drag_power + boundary_drag_power - the particles' work_drag, dissipated in the slip "
        "between the phases; viscous_dissipation; kinetic_flux and work_gravity of "
        "the gas; kinetic_change = dE_gas/dt";
    r["gas_budget"] = gas_budget;
    r["energy_minimisation"] = energy_minimisation(sim, gas_budget["pumping"].get<double>(), dissipation, lift);
    return r;
}

// Li & Kwauk's energy for suspending and transporting the particles per unit of their mass,
// N_st [W/kg], measured and for the homogeneous suspension (cases/README.md, "Clusters and
// energy"). Measured: the slip dissipation rate over the window, Σ f_drag·(u - v) booked by the
// gas ledger, over the particles' mass. Homogeneous: the same particles spread evenly at the
// suspension's mean voidage ε, the gas passing them at the mean slip w = U/ε - v̄_z, Di Felice's
// drag f(ε, w) on each: Σ f w / M. Balance: what a homogeneous suspension in equilibrium would
// spend, (ρ_p - ρ_f)/ρ_p |g| ε w, because model A's drag then carries ε (ρ_p - ρ_f) V g per particle
// (Li & Kwauk 1994's N_st of the homogeneous state, (ρ_p - ρ_f)/ρ_p g U for particles at rest).
std::vector<double> RegimeStatistics::batch_rates(const std::vector<double>& cumulative) const {
    std::vector<double> rates;
    for (std::size_t b = 0; b < batches && time_.size() > batches; ++b) {
        const std::size_t from = b * (time_.size() - 1) / batches, to = (b + 1) * (time_.size() - 1) / batches;
        const double dt = time_[to] - time_[from];
        if (dt > 0) rates.push_back((cumulative[to] - cumulative[from]) / dt);
    }
    return rates;
}

nlohmann::json RegimeStatistics::energy_minimisation(const Simulation& sim, double pumping, double dissipation,
                                                     double lift) const {
    const Particles& p = sim.particles();
    const double span = time_.back() - time_.front();
    double mass = 0;
    for (double m : p.mass) mass += m;
    if (!(mass > 0) || !(span > 0)) return nullptr;
    std::vector<double> rates = batch_rates(slip_);
    for (double& r : rates) r /= mass;
    const double measured = (slip_.back() - slip_.front()) / span / mass;
    const double voidage = 1 - mean(suspension_solids_fraction_);
    const double velocity = mean(superficial_velocity_), solids_velocity = mean(solids_velocity_);
    const double slip = velocity / voidage - solids_velocity;
    double power = 0, force = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double f = fluid::di_felice_drag(gas_density_, gas_viscosity_, 2 * p.radius[i], voidage, Vec3(0, 0, slip)).z();
        power += f * slip, force += f;
    }
    const double homogeneous = power / mass;
    const double equilibrium = fluid::homogeneous_equilibrium_porosity(gas_density_, gas_viscosity_, particle_density_,
                                                                      2 * p.radius[0], gravity_, velocity, solids_velocity);
    const double balance = (particle_density_ - gas_density_) / particle_density_ * gravity_ * voidage * slip;
    return {{"n_st", measured},
            {"n_st_standard_error", standard_error_from_batches(rates)},
            {"n_st_homogeneous", homogeneous},
            {"n_st_balance", balance},
            {"n_st_over_homogeneous", homogeneous > 0 ? measured / homogeneous : std::nan("")},
            {"n_st_over_balance", balance > 0 ? measured / balance : std::nan("")},
            {"n_pumping", pumping / mass},
            {"n_dissipation", dissipation / mass},
            {"n_lift", lift / mass},
            {"suspension_voidage", voidage},
            {"equilibrium_voidage", std::isfinite(equilibrium) ? nlohmann::json(equilibrium) : nlohmann::json()},
            {"suspension_height", mean(suspension_height_)},
            {"solids_velocity", solids_velocity},
            {"slip_velocity", slip},
            {"homogeneous_drag_over_balance",
             balance > 0 ? force / (voidage * (1 - gas_density_ / particle_density_) * mass * gravity_) : std::nan("")},
            {"meaning",
             "Li & Kwauk's N_st, the energy for suspending and transporting the particles per unit of their mass "
             "[W/kg]: n_st = the slip dissipation rate sum f_drag.(u - v) over the window (gas_budget.slip_dissipation) / "
             "the particles' mass, standard error from 8 batches; suspension_voidage = 1 - the mean solids fraction "
             "below the bed's surface (where the gas layers cross half the settled solids fraction; the whole column "
             "when none does), suspension_height [m] its mean; slip_velocity = U/voidage - solids_velocity (the "
             "particles' mass-weighted mean vertical velocity) [m/s]; n_st_homogeneous = sum of Di Felice's drag on "
             "each particle at that voidage and slip, times the slip, / mass; n_st_balance = (rho_p - rho_f)/rho_p |g| "
             "voidage slip, what a homogeneous suspension in equilibrium spends; homogeneous_drag_over_balance = the "
             "homogeneous drag over the equilibrium drag voidage (1 - rho_f/rho_p) M |g| (above 1: the homogeneous "
             "suspension at that voidage and slip would be blown away); n_pumping, n_dissipation, n_lift = the gas's "
             "pumping power, the particles' dissipation power and the lift power (balance) over the mass [W/kg]; "
             "equilibrium_voidage = the voidage at which a homogeneous suspension of the first particle's size would "
             "be in equilibrium at U and solids_velocity (fluid::homogeneous_equilibrium_porosity; null when U - "
             "solids_velocity exceeds the terminal velocity)"}};
}

nlohmann::json RegimeStatistics::state() const {
    return {{"time", time_}, {"overall", overall_}, {"bed", bed_}, {"contact_force", contact_force_}, {"contact_support", contact_support_},
            {"coordination", coordination_}, {"above_tap", above_tap_}, {"gas_work", gas_work_},
            {"other_work", other_work_}, {"dissipated", dissipated_}, {"stocks", stocks_},
            {"histogram", histogram_}, {"solids_fraction", solids_fraction_}, {"slip", slip_},
            {"suspension_height", suspension_height_}, {"suspension_solids_fraction", suspension_solids_fraction_},
            {"solids_velocity", solids_velocity_}, {"superficial_velocity", superficial_velocity_},
            {"first_channels", first_channels_},
            {"first_gas", first_gas_}, {"first_recirculated", first_recirculated_},
            {"first_kinetic_carried", first_kinetic_carried_},
            {"collisions_pp", collisions_pp_}, {"collisions_pw", collisions_pw_}, {"collision_time", collision_time_}};
}

void RegimeStatistics::restore(const nlohmann::json& j) {
    auto v = [&](const char* key) { return j.at(key).get<std::vector<double>>(); };
    time_ = v("time"), overall_ = v("overall"), bed_ = v("bed"), contact_force_ = v("contact_force");
    contact_support_ = v("contact_support");
    coordination_ = v("coordination"), above_tap_ = v("above_tap"), gas_work_ = v("gas_work");
    other_work_ = v("other_work"), dissipated_ = v("dissipated"), stocks_ = v("stocks");
    histogram_ = v("histogram"), solids_fraction_ = v("solids_fraction"), slip_ = v("slip");
    suspension_height_ = v("suspension_height"), suspension_solids_fraction_ = v("suspension_solids_fraction");
    solids_velocity_ = v("solids_velocity"), superficial_velocity_ = v("superficial_velocity");
    first_channels_ = j.at("first_channels"), first_gas_ = j.at("first_gas");
    first_recirculated_ = j.at("first_recirculated").get<std::uint64_t>();
    first_kinetic_carried_ = j.at("first_kinetic_carried").get<double>();
    collisions_pp_ = j.at("collisions_pp").get<std::uint64_t>();
    collisions_pw_ = j.at("collisions_pw").get<std::uint64_t>();
    collision_time_ = j.at("collision_time").get<double>();
}

}  // namespace cascade
