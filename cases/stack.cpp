// Case `stack`: a vertical column of N equal spheres on a floor (plane z = 0) under gravity,
// released touching without overlap; damping settles it. At rest each contact carries the
// weight of the spheres above it, so the Hertz law gives its overlap in closed form:
//   k m g = (4/3) E* √R* δ_k^{3/2},  δ_k = (3 k m g / (4 E* √R*))^{2/3},
// with R* = R for the floor contact (k = N) and R/2 between spheres (k = N-1 ... 1 from the
// bottom up), and E* of that pair (Johnson, Contact Mechanics, 1985, §4.2). The booked normal
// elastic stock must then equal the Hertz potential Σ (8/15) E* √R* δ_k^{5/2}. The run stops when
// the column is at rest (kinetic energy below --rest-fraction of the elastic energy).
#include <algorithm>
#include <cmath>
#include <memory>

#include "cases/case.hpp"
#include "core/dem/contact_law.hpp"

namespace cascade {
namespace {

class StackCase final : public CaseWithOptions<StackOptions> {
public:
    std::string description() const override {
        return "a column of spheres settles on a floor: static Hertz overlaps and elastic stock";
    }
    Scene build(const CommonOptions& o) override {
        Scene s;
        s.material = o.material;
        s.gravity = Vec3(0, 0, -options_.gravity);
        radius_ = 0.5 * o.diameter;
        for (int k = 0; k < options_.particles; ++k)
            s.particles.add(Vec3(0, 0, radius_ * (1 + 2 * k)), Vec3::Zero(), Vec3::Zero(), radius_, o.material.density);
        s.walls.push_back({"floor", Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero(), WallRole::floor});
        s.domain_low.z() = 0;  // above the floor
        mass_ = s.particles.mass[0];
        pair_modulus_ = law::effective_modulus(o.material.youngs_modulus, o.material.poisson_ratio,
                                               o.material.youngs_modulus, o.material.poisson_ratio);
        wall_modulus_ = pair_modulus_;  // the floor has the particles' material by default
        return s;
    }
    // the largest speed in the settling: a free fall through the floor overlap of the whole column
    double expected_impact_speed(const Scene&) const override {
        return std::max(std::sqrt(2 * options_.gravity * overlap(options_.particles, wall_modulus_, radius_)), 1e-3);
    }
    double default_t_end(const Scene&, const TimeStepEstimate& estimate) const override {
        // a bound: the slowest mode of the column has a period ~ N t_c and, under damping
        // proportional to the relative velocity, decays on ~ N² t_c; the run stops earlier
        // when it is at rest (--rest-fraction)
        return 100 * estimate.hertz_contact_time * options_.particles * options_.particles + 1000 * estimate.hertz_contact_time;
    }
    void observe(const Simulation& sim) override {
        if (sim.steps() % 100 != 0) return;
        const Particles& p = sim.particles();
        double kinetic = 0;
        for (std::size_t i = 0; i < p.size(); ++i) kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
        // at rest over ten checks in a row (1000 steps, several periods of the slowest mode), so
        // that a turning point of an oscillation does not count
        const bool still = kinetic < options_.rest_fraction * static_cast<double>(sim.last_evaluation().hertz_potential[0] +
                                                                          sim.last_evaluation().hertz_potential[1]);
        checks_at_rest_ = still ? checks_at_rest_ + 1 : 0;
    }
    bool done(const Simulation&) const override { return options_.rest_fraction > 0 && checks_at_rest_ >= 10; }
    nlohmann::json results(const Simulation& sim) const override {
        const Particles& p = sim.particles();
        std::vector<double> overlaps, expected;
        double worst = 0;
        // bottom up: the floor contact carries N spheres, the k-th pair contact N - k
        std::vector<std::size_t> order(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.position[a].z() < p.position[b].z(); });
        overlaps.push_back(radius_ - p.position[order[0]].z());
        expected.push_back(overlap(options_.particles, wall_modulus_, radius_));
        for (std::size_t k = 1; k < order.size(); ++k) {
            overlaps.push_back(2 * radius_ - (p.position[order[k]] - p.position[order[k - 1]]).norm());
            expected.push_back(overlap(options_.particles - static_cast<int>(k), pair_modulus_, radius_ / 2));
        }
        for (std::size_t k = 0; k < overlaps.size(); ++k)
            worst = std::max(worst, std::fabs(overlaps[k] - expected[k]) / expected[k]);
        double hertz = 0;
        for (std::size_t k = 0; k < overlaps.size(); ++k) {
            const double modulus = k == 0 ? wall_modulus_ : pair_modulus_;
            const double reduced_radius = k == 0 ? radius_ : radius_ / 2;
            hertz += law::hertz_potential(modulus, reduced_radius, expected[k]);
        }
        double kinetic = 0;
        for (std::size_t i = 0; i < p.size(); ++i) kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
        return {{"overlaps", overlaps},
                {"overlaps_hertz", expected},
                {"max_overlap_error_rel", worst},
                {"hertz_potential_expected", hertz},
                {"final_kinetic_energy", kinetic}};
    }

    nlohmann::json observation_state() const override { return {{"checks_at_rest", checks_at_rest_}}; }
    void restore_observation_state(const nlohmann::json& j) override { checks_at_rest_ = j.at("checks_at_rest"); }

private:
    // δ for a contact carrying `spheres` weights: (3 k m g / (4 E* √R*))^{2/3}
    double overlap(int spheres, double modulus, double reduced_radius) const {
        return std::pow(3 * spheres * mass_ * options_.gravity / (4 * modulus * std::sqrt(reduced_radius)), 2.0 / 3.0);
    }

    int checks_at_rest_ = 0;
    double radius_ = 0, mass_ = 0, pair_modulus_ = 0, wall_modulus_ = 0;
};

}  // namespace

void StackOptions::set_common_defaults(CommonOptions& o) {
    o.diameter = 2e-3;
    o.material = Material{2500.0, 1e7, 0.3, 0.3, 1e-5, 0.3, 0.3};
}

void StackOptions::validate(const CommonOptions&) const {
    if (particles < 1 || particles > 10000)
        throw InputError("--particles = " + std::to_string(particles) + " is outside [1, 10000]: give a column height");
    require_positive("gravity", gravity, "m/s^2");
    require_range("rest-fraction", rest_fraction, 0, 1, false, true, "", "give a small fraction, e.g. 1e-20");
}

std::unique_ptr<Case> make_stack_case() { return std::make_unique<StackCase>(); }

}  // namespace cascade
