// Case `cooling`: homogeneous cooling of a granular gas. N equal spheres in a periodic cube (no
// walls, no gravity) start at random non-overlapping positions (GSL's MT19937) with Gaussian
// velocities of granular temperature T0 per component, T = Σ m |v - V|² / (3 Σ m) [m²/s²],
// the total momentum removed. With c_n = 0 kinetic plus elastic energy is conserved; with
// c_n > 0 the temperature follows Haff's law in the early, homogeneous regime (Haff 1983):
//   T(t) = T0 / (1 + t/τ)²,   τ = 6 / ((1 - e²) ω0),   ω0 = 4 n σ² g0 √(π T0)
// with the Enskog collision frequency ω0 of smooth spheres (Chapman & Cowling 1970; Brilliantov &
// Pöschel, Kinetic Theory of Granular Gases, 2004, ch. 6), n = 6φ/(πσ³), the Carnahan-Starling
// contact value g0 = (1 - φ/2)/(1 - φ)³ (Carnahan & Starling 1969), and e the restitution of the
// case's c_n (core/README.md, contact law; Table 1's damping makes e independent of the impact speed).
// Derivation: a collision dissipates (m/4)(1 - e²) g_n², and over collisions <g_n²> = 4T for a
// Maxwellian, so d(3T/2)/dt = -(ω/2)(1 - e²) T with ω ∝ √T.
// τ is fitted from 1/√T = (1 + t/τ)/√T0, a straight line in t: τ = intercept/slope (GSL least
// squares) over the samples after --fit-start (in units of τ_haff), so that the relaxation of
// the inserted structure to that of a gas at the start does not bias it.
#include <cmath>
#include <memory>
#include <optional>
#include <unordered_map>

#include <gsl/gsl_fit.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "cases/case.hpp"
#include "cases/observation_state.hpp"
#include "core/dem/contact_law.hpp"
#include "core/ledger/ledger.hpp"

namespace cascade {
namespace {

class CoolingCase final : public CaseWithOptions<CoolingOptions> {
public:
    std::string description() const override {
        return "homogeneous cooling of a granular gas in a periodic cube: Haff's law";
    }
    Scene build(const CommonOptions& o) override {
        const double d = o.diameter, r = 0.5 * d;
        length_ = std::cbrt(options_.particles * M_PI * d * d * d / (6 * options_.solid_fraction));
        // periodic detection needs three cells of one contact reach (d + the default skin 0.2 r)
        const double shortest = 3 * (d + 0.2 * r) * 1.01;
        if (length_ < shortest)
            throw InputError("--particles = " + std::to_string(options_.particles) + " at --solid-fraction = " +
                             std::to_string(options_.solid_fraction) + " makes a cube of " + std::to_string(length_ / d) +
                             " diameters; periodic contact detection needs at least " + std::to_string(shortest / d) +
                             ": give more particles");
        Scene s;
        s.material = o.material;
        s.periodic.periodic = {true, true, true};
        s.periodic.length = Vec3(length_, length_, length_);
        std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
        gsl_rng_set(rng.get(), o.seed);
        place(s, r, rng.get());
        // Gaussian velocities, zero total momentum, scaled to exactly T0
        Particles& p = s.particles;
        Vec3 mean = Vec3::Zero();
        for (Vec3& v : p.velocity) {
            const double sd = std::sqrt(options_.temperature);
            // one draw per statement, z first (as in place())
            const double vz = gsl_ran_gaussian(rng.get(), sd), vy = gsl_ran_gaussian(rng.get(), sd),
                         vx = gsl_ran_gaussian(rng.get(), sd);
            v = Vec3(vx, vy, vz);
            mean += v;
        }
        mean /= static_cast<double>(p.size());
        for (Vec3& v : p.velocity) v -= mean;
        const double scale = std::sqrt(options_.temperature / granular_temperature(p));
        for (Vec3& v : p.velocity) v *= scale;

        // Haff's τ from the case's own parameters
        const double phi = options_.solid_fraction;
        number_density_ = 6 * phi / (M_PI * d * d * d);
        contact_value_ = (1 - 0.5 * phi) / std::pow(1 - phi, 3);
        collision_frequency_ = 4 * number_density_ * d * d * contact_value_ * std::sqrt(M_PI * options_.temperature);
        restitution_ = law::restitution_from_damping(o.material.normal_damping);
        tau_haff_ = restitution_ < 1 ? 6 / ((1 - restitution_ * restitution_) * collision_frequency_) : INFINITY;
        return s;
    }
    // the fast tail of the Maxwellian: relative speed 4√(2 T0)
    double expected_impact_speed(const Scene&) const override { return 4 * std::sqrt(2 * options_.temperature); }
    double default_t_end(const Scene&, const TimeStepEstimate&) const override {
        // three Haff times (T falls to 1/16), or 100 collisions per particle when elastic
        return std::isfinite(tau_haff_) ? 3 * tau_haff_ : 100 / collision_frequency_;
    }
    void observe(const Simulation& sim) override {
        const double t = sim.time();
        if (t + 0.5 * sim.dt() < next_sample_) return;
        next_sample_ = t + sample_interval(sim);
        times_.push_back(t);
        temperatures_.push_back(granular_temperature(sim.particles()));
        const Particles& p = sim.particles();
        const EvaluationResult& e = sim.last_evaluation();
        const double mechanical = static_cast<double>(kinetic_translational(p) + kinetic_rotational(p) +
                                                      e.hertz_potential[particle_particle]);
        if (!initial_energy_) initial_energy_ = mechanical;
        final_energy_ = mechanical;
    }
    nlohmann::json results(const Simulation& sim) const override {
        nlohmann::json r;
        r["tau_haff"] = std::isfinite(tau_haff_) ? nlohmann::json(tau_haff_) : nlohmann::json();
        r["restitution"] = restitution_;
        r["collision_frequency_initial"] = collision_frequency_;
        r["contact_value_g0"] = contact_value_;
        r["box_length"] = length_;
        r["temperature_initial"] = options_.temperature;
        r["temperature_final"] = granular_temperature(sim.particles());
        r["mechanical_energy_change_rel"] =
            initial_energy_ ? nlohmann::json((final_energy_ - *initial_energy_) / *initial_energy_) : nlohmann::json();
        // Haff fit over the samples from fit-start
        std::vector<double> t, y;
        const double from = std::isfinite(tau_haff_) ? options_.fit_start * tau_haff_ : 0;
        const double to = std::isfinite(tau_haff_) ? options_.fit_end * tau_haff_ : 0;
        for (std::size_t k = 0; k < times_.size(); ++k)
            if (times_[k] >= from && times_[k] <= to && temperatures_[k] > 0) {
                t.push_back(times_[k]);
                y.push_back(1 / std::sqrt(temperatures_[k]));
            }
        nlohmann::json fitted = nullptr, fit_info = nullptr;
        if (t.size() >= 3 && std::isfinite(tau_haff_)) {
            double c0, c1, cov00, cov01, cov11, sumsq;
            gsl_fit_linear(t.data(), 1, y.data(), 1, t.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
            if (c1 > 0) fitted = c0 / c1;
            fit_info = {{"from", t.front()}, {"to", t.back()}, {"samples", t.size()},
                        {"temperature_at_t0_fitted", 1 / (c0 * c0)}, {"rms_residual_of_inverse_sqrt_T",
                                                                     std::sqrt(sumsq / static_cast<double>(t.size()))}};
        }
        r["tau_fitted"] = fitted;
        r["haff_fit"] = fit_info;
        r["temperature_history"] = {{"t", times_}, {"T", temperatures_}};
        return r;
    }
    nlohmann::json observation_state() const override {
        return {{"next_sample", next_sample_}, {"times", times_}, {"temperatures", temperatures_},
                {"initial_energy", optional_json(initial_energy_)}, {"final_energy", final_energy_}};
    }
    void restore_observation_state(const nlohmann::json& j) override {
        next_sample_ = j.at("next_sample");
        times_ = j.at("times").get<std::vector<double>>();
        temperatures_ = j.at("temperatures").get<std::vector<double>>();
        initial_energy_ = optional_from(j.at("initial_energy"));
        final_energy_ = j.at("final_energy");
    }
    nlohmann::json effective_parameters() const override { return {{"box-length", length_}}; }

private:
    static double granular_temperature(const Particles& p) {
        Vec3 momentum = Vec3::Zero();
        double mass = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            momentum += p.mass[i] * p.velocity[i];
            mass += p.mass[i];
        }
        const Vec3 mean = momentum / mass;
        double sum = 0;
        for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass[i] * (p.velocity[i] - mean).squaredNorm();
        return sum / (3 * mass);
    }
    double sample_interval(const Simulation& sim) const {
        const double span = std::isfinite(tau_haff_) ? 3 * tau_haff_ : 100 / collision_frequency_;
        return std::max(sim.dt(), span / options_.samples);
    }
    // Random sequential insertion in the periodic cube, overlaps tested against nearest images.
    void place(Scene& s, double r, gsl_rng* rng) const {
        const double cell = 2 * r;
        const auto cells = static_cast<long long>(std::floor(length_ / cell));
        const double width = length_ / static_cast<double>(cells);
        auto index = [&](long long c) { return ((c % cells) + cells) % cells; };
        auto key = [&](long long x, long long y, long long z) { return (index(z) * cells + index(y)) * cells + index(x); };
        std::unordered_map<long long, std::vector<std::size_t>> grid;
        std::vector<Vec3> placed;
        const long long max_attempts = 1000LL * options_.particles + 100000;
        long long attempts = 0;
        while (static_cast<int>(placed.size()) < options_.particles) {
            if (++attempts > max_attempts)
                throw InputError("could place only " + std::to_string(placed.size()) + " of --particles = " +
                                 std::to_string(options_.particles) + " spheres without overlap: lower --solid-fraction");
            // one draw per statement, z first (as in cases/random_packing.cpp)
            const double uz = gsl_rng_uniform(rng), uy = gsl_rng_uniform(rng), ux = gsl_rng_uniform(rng);
            const Vec3 p(length_ * ux, length_ * uy, length_ * uz);
            const long long cx = static_cast<long long>(p.x() / width), cy = static_cast<long long>(p.y() / width),
                            cz = static_cast<long long>(p.z() / width);
            bool free = true;
            for (int dz = -1; dz <= 1 && free; ++dz)
                for (int dy = -1; dy <= 1 && free; ++dy)
                    for (int dx = -1; dx <= 1 && free; ++dx) {
                        auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
                        if (it == grid.end()) continue;
                        for (std::size_t k : it->second) {
                            const Vec3 separation = placed[k] - p;
                            if ((separation + s.periodic.nearest_image_shift(separation)).squaredNorm() < cell * cell) {
                                free = false;
                                break;
                            }
                        }
                    }
            if (!free) continue;
            grid[key(cx, cy, cz)].push_back(placed.size());
            placed.push_back(p);
        }
        for (const Vec3& p : placed) s.particles.add(p, Vec3::Zero(), Vec3::Zero(), r, s.material.density);
    }

    double length_ = 0, number_density_ = 0, contact_value_ = 0, collision_frequency_ = 0;
    double restitution_ = 1, tau_haff_ = INFINITY;
    double next_sample_ = 0;
    std::vector<double> times_, temperatures_;
    std::optional<double> initial_energy_;
    double final_energy_ = 0;
};

}  // namespace

void CoolingOptions::set_common_defaults(CommonOptions& o) {
    o.diameter = 1e-3;
    o.material = Material{2500.0, 1e9, 0.3, 0.0, 0.0, 0.0353, 0.0};
}

void CoolingOptions::validate(const CommonOptions&) const {
    if (particles < 2 || particles > 2000000)
        throw InputError("--particles = " + std::to_string(particles) + " is outside [2, 2000000]: give a smaller gas");
    require_range("solid-fraction", solid_fraction, 0, 0.3, true, false, "",
                  "give a gas, 0 < phi <= 0.3 (random insertion cannot place more)");
    require_positive("temperature", temperature, "m^2/s^2");
    require_range("fit-start", fit_start, 0, 10, false, true, "", "give a fraction of tau_haff, e.g. 0.2");
    require_range("fit-end", fit_end, fit_start, 100, true, false, "",
                  "give a time after --fit-start, in units of tau_haff, e.g. 1");
    if (samples < 10) throw InputError("--samples = " + std::to_string(samples) + " must be at least 10");
}

std::unique_ptr<Case> make_cooling_case() { return std::make_unique<CoolingCase>(); }

}  // namespace cascade
