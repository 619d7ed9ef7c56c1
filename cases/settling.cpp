// Case `settling`: N spheres fall under gravity into a box (floor z = 0, side walls at x, y = 0
// and at the box lengths, a lid only with --lid) and form a packed bed: the paper's granular
// system. They start at rest at random non-overlapping positions (GSL's MT19937, so a seed
// gives the same bed on any machine), or from a LAMMPS data file (--initial-state).
// The run ends at --t-end or when the kinetic energy has fallen below --stop-kinetic-fraction
// of the potential energy released.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "cases/case.hpp"
#include "cases/random_packing.hpp"
#include "core/io/lammps_data.hpp"
#include "core/io/vtk_output.hpp"
#include "core/ledger/ledger.hpp"

namespace cascade {
namespace {

// The solid fraction of the box [lo, hi] [m], sampled on a regular grid of spacing h [m]: the
// fraction of sample points inside at least one sphere (|x - q|² < r²; a point in two
// overlapping spheres counts once). The samples along each axis are lo + h/2, lo + 3h/2, ...,
// below hi. The grid is swept one z-layer at a time; each sphere marks the points of its own
// bounding square in the layers it crosses, so that the cost is that of the points near the
// spheres (about (4/3)π r³/h³ each), not of every point against every neighbouring sphere.
double sampled_solid_fraction(const Particles& p, const Vec3& lo, const Vec3& hi, double h) {
    auto axis = [h](double from, double to) {
        std::vector<double> samples;
        for (double q = from + h / 2; q < to; q += h) samples.push_back(q);
        return samples;
    };
    const std::vector<double> xs = axis(lo.x(), hi.x()), ys = axis(lo.y(), hi.y()), zs = axis(lo.z(), hi.z());
    // the samples of `along` within r of c (a little wider, the exact test decides): [first, last)
    auto within = [](const std::vector<double>& along, double c, double r) {
        const double reach = r * (1 + 1e-9);
        const auto first = std::lower_bound(along.begin(), along.end(), c - reach);
        const auto last = std::upper_bound(first, along.end(), c + reach);
        return std::pair<std::size_t, std::size_t>(static_cast<std::size_t>(first - along.begin()),
                                                   static_cast<std::size_t>(last - along.begin()));
    };
    // the spheres in the order of the first layer each reaches
    std::vector<std::size_t> order(p.size());
    std::vector<std::pair<std::size_t, std::size_t>> layers(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        order[i] = i;
        layers[i] = within(zs, p.position[i].z(), p.radius[i]);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return layers[a].first < layers[b].first; });
    std::vector<std::uint8_t> inside(xs.size() * ys.size());
    std::vector<std::size_t> active;
    std::size_t next = 0;
    long long solid = 0;
    for (std::size_t c = 0; c < zs.size(); ++c) {
        while (next < order.size() && layers[order[next]].first <= c) active.push_back(order[next++]);
        std::erase_if(active, [&](std::size_t i) { return layers[i].second <= c; });
        std::fill(inside.begin(), inside.end(), 0);
        for (std::size_t i : active) {
            const Vec3& x = p.position[i];
            const double r = p.radius[i];
            const auto [b0, b1] = within(ys, x.y(), r);
            const auto [a0, a1] = within(xs, x.x(), r);
            for (std::size_t b = b0; b < b1; ++b)
                for (std::size_t a = a0; a < a1; ++a)
                    if ((x - Vec3(xs[a], ys[b], zs[c])).squaredNorm() < r * r) inside[b * xs.size() + a] = 1;
        }
        for (std::uint8_t hit : inside) solid += hit;
    }
    return static_cast<double>(solid) / static_cast<double>(xs.size() * ys.size() * zs.size());
}

class SettlingCase final : public CaseWithOptions<SettlingOptions> {
public:
    std::string description() const override {
        return "spheres poured under gravity form a packed bed (teaching run; the paper's granular case)";
    }
    Scene build(const CommonOptions& o) override {
        Scene s;
        s.material = o.material;
        s.gravity = Vec3(0, 0, -options_.gravity);
        // the box as given; a zero is the default, or with an initial state the file's
        box_[0] = options_.box_x;
        box_[1] = options_.box_y;
        box_[2] = options_.box_z;
        count_ = options_.particles;
        if (!options_.initial_state.empty()) {
            read_state(o, s);
        } else {
            for (int d = 0; d < 3; ++d)
                if (box_[d] == 0) box_[d] = SettlingOptions::default_box[d];
            place_at_random(o, s);
        }
        s.walls = box_walls(box_[0], box_[1], box_[2], options_.lid);
        s.domain_low = Vec3::Zero();
        s.domain_high = Vec3(box_[0], box_[1], options_.lid ? box_[2] : std::numeric_limits<double>::infinity());
        return s;
    }
    double expected_impact_speed(const Scene& s) const override {
        double top = 0, v2 = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            top = std::max(top, s.particles.position[i].z());
            v2 = std::max(v2, s.particles.velocity[i].squaredNorm());
        }
        return std::sqrt(v2 + 2 * options_.gravity * top);
    }
    double default_t_end(const Scene&, const TimeStepEstimate&) const override { return 1.0; }
    void observe(const Simulation& sim) override {
        // Contact statistics and the stop criterion need a pass over the particles: every 100 steps.
        if (sim.steps() % 100 != 0) return;
        const EvaluationResult& e = sim.last_evaluation();
        contact_times_.push_back(sim.time());
        contacts_pp_.push_back(static_cast<double>(e.live_contacts[particle_particle]));
        contacts_pw_.push_back(static_cast<double>(e.live_contacts[particle_wall]));
        if (options_.stop_kinetic_fraction <= 0) return;
        const Energy released = initial_potential(sim) - potential_gravity(sim.particles(), sim.scene().gravity);
        const Energy kinetic = kinetic_translational(sim.particles()) + kinetic_rotational(sim.particles());
        settled_ = released > 0 && kinetic < options_.stop_kinetic_fraction * released;
    }
    bool done(const Simulation&) const override { return settled_; }
    nlohmann::json results(const Simulation& sim) const override;
    nlohmann::json effective_parameters() const override {
        return {{"box-x", box_[0]}, {"box-y", box_[1]}, {"box-z", box_[2]}, {"particles", count_}};
    }

    nlohmann::json observation_state() const override {
        return {{"settled", settled_}, {"contact_times", contact_times_}, {"contacts_pp", contacts_pp_},
                {"contacts_pw", contacts_pw_}};
    }
    void restore_observation_state(const nlohmann::json& j) override {
        settled_ = j.at("settled").get<bool>();
        contact_times_ = j.at("contact_times").get<std::vector<double>>();
        contacts_pp_ = j.at("contacts_pp").get<std::vector<double>>();
        contacts_pw_ = j.at("contacts_pw").get<std::vector<double>>();
    }

private:
    Energy initial_potential(const Simulation& sim) const { return sim.ledger().initial_potential_gravity; }
    void read_state(const CommonOptions& o, Scene& s);
    void place_at_random(const CommonOptions& o, Scene& s);
    std::vector<double> draw_diameters(const CommonOptions& o, gsl_rng* rng) const;

    int count_ = 0;           // the particles of the scene (with an initial state: the file's)
    double box_[3] = {0, 0, 0};  // the box of the scene [m]
    bool settled_ = false;
    std::vector<double> contact_times_, contacts_pp_, contacts_pw_;  // every 100 steps
};

void SettlingCase::read_state(const CommonOptions&, Scene& s) {
    LammpsData data;
    try {
        data = read_lammps_data(options_.initial_state);
    } catch (const std::exception& e) {
        throw InputError(std::string("--initial-state: ") + e.what());
    }
    if (data.x[0] != 0 || data.y[0] != 0 || data.z[0] != 0)
        throw InputError("--initial-state: the box must start at x = y = z = 0 (floor at z = 0)");
    const std::array<double, 2>* bounds[3] = {&data.x, &data.y, &data.z};
    for (int d = 0; d < 3; ++d)
        if (box_[d] == 0) box_[d] = (*bounds[d])[1];
    for (const LammpsAtom& a : data.atoms) {
        const double r = 0.5 * a.diameter;
        const Vec3& x = a.position;
        // A settled bed (Cascade's own state.data) presses into its walls a little: accept an
        // overlap with a wall up to a quarter of the radius, the default runaway-overlap limit.
        const double inside = 0.75 * r;
        if (x.x() < inside || x.x() > box_[0] - inside || x.y() < inside || x.y() > box_[1] - inside ||
            x.z() < inside || (options_.lid && x.z() > box_[2] - inside))
            throw InputError("--initial-state: atom " + std::to_string(a.id) + " at (" + std::to_string(x.x()) + ", " +
                             std::to_string(x.y()) + ", " + std::to_string(x.z()) +
                             ") m overlaps a wall of the box by more than a quarter of its radius " +
                             std::to_string(r) + " m: move it, or enlarge the box");
        s.particles.add(a.position, a.velocity, a.angular_velocity, r, a.density);
    }
    count_ = static_cast<int>(data.atoms.size());
}

// Diameters: all --diameter (mono), uniform in --diameter × (1 ± --diameter-spread), or
// log-normal with median --diameter and --diameter-spread the standard deviation of ln d,
// truncated at ±3 standard deviations (redrawn). Drawn first, from the same generator.
std::vector<double> SettlingCase::draw_diameters(const CommonOptions& o, gsl_rng* rng) const {
    std::vector<double> d(static_cast<std::size_t>(count_), o.diameter);
    if (options_.size_distribution == "uniform") {
        for (double& x : d) x = o.diameter * (1 + options_.diameter_spread * (2 * gsl_rng_uniform(rng) - 1));
    } else if (options_.size_distribution == "lognormal") {
        for (double& x : d) {
            double z;
            do z = gsl_ran_gaussian(rng, 1.0);
            while (std::fabs(z) > 3);
            x = o.diameter * std::exp(options_.diameter_spread * z);
        }
    }
    // largest first: random sequential insertion places a polydisperse set more easily so
    std::sort(d.begin(), d.end(), std::greater<>());
    return d;
}

// Random sequential insertion at rest, uniform in the box below --box-z (cases/random_packing.hpp).
void SettlingCase::place_at_random(const CommonOptions& o, Scene& s) {
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), o.seed);
    const std::vector<double> diameters = draw_diameters(o, rng.get());
    const std::vector<Vec3> placed =
        random_sequential_positions(diameters, Vec3(box_[0], box_[1], box_[2]), rng.get());
    for (std::size_t k = 0; k < placed.size(); ++k)
        s.particles.add(placed[k], Vec3::Zero(), Vec3::Zero(), 0.5 * diameters[k], o.material.density);
}

// The settled bed's results (cases/INTERFACE.md), one contract key after another; long (about 100
// lines) for the number of keys, not for its logic.
nlohmann::json SettlingCase::results(const Simulation& sim) const {
    const Particles& p = sim.particles();
    const std::size_t n = p.size();
    double d_max = 0, r_max = 0;
    std::vector<double> heights(n);
    for (std::size_t i = 0; i < n; ++i) {
        r_max = std::max(r_max, p.radius[i]);
        heights[i] = p.position[i].z();
    }
    d_max = 2 * r_max;
    std::sort(heights.begin(), heights.end());
    const double z99 = heights[static_cast<std::size_t>(0.99 * static_cast<double>(n - 1))];
    // Bulk region: two diameters away from every wall and below the top 1 % of centres less
    // two diameters. Solid fraction by sampling a regular grid of spacing d/16 in it.
    const Vec3 lo(2 * d_max, 2 * d_max, 2 * d_max);
    const Vec3 hi(box_[0] - 2 * d_max, box_[1] - 2 * d_max, z99 - 2 * d_max);
    nlohmann::json packing = nullptr;
    if ((hi - lo).minCoeff() > d_max) packing = sampled_solid_fraction(p, lo, hi, d_max / 16);
    // Coordination: particle-particle contacts per particle (2 C_pp / N), over all particles
    // and over those whose centres lie in the bulk region.
    std::vector<int> contacts(n, 0);
    const LiveContacts& pairs = sim.live_contacts(particle_particle);
    const std::size_t live = pairs.count;
    for (std::size_t k = 0; k < live; ++k) {
        ++contacts[pairs.particle[k]];
        ++contacts[pairs.partner[k]];
    }
    long long bulk_contacts = 0, bulk_count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& q = p.position[i];
        if ((q.array() > lo.array()).all() && (q.array() < hi.array()).all()) {
            bulk_contacts += contacts[i];
            ++bulk_count;
        }
    }
    const Energy released = initial_potential(sim) - potential_gravity(p, sim.scene().gravity);
    const Energy kinetic = kinetic_translational(p) + kinetic_rotational(p);
    return {{"packing_fraction", packing},
            {"mean_coordination_number", 2.0 * static_cast<double>(live) / static_cast<double>(n)},
            {"mean_coordination_number_bulk",
             bulk_count ? nlohmann::json(static_cast<double>(bulk_contacts) / static_cast<double>(bulk_count))
                        : nlohmann::json()},
            {"bulk_region_m", {{"low", {lo.x(), lo.y(), lo.z()}}, {"high", {hi.x(), hi.y(), hi.z()}}}},
            {"bed_height_z99", z99},
            {"final_kinetic_energy", static_cast<double>(kinetic)},
            {"potential_released", static_cast<double>(released)},
            {"kinetic_fraction_of_released", released > 0 ? static_cast<double>(kinetic / released) : 0.0},
            {"settled", settled_},
            // the contact number and the dissipation rate over time (the paper correlates them):
            // live contacts every 100 steps; coordination = (2 pp + pw) / N
            {"contact_statistics",
             {{"time", contact_times_},
              {"contacts_pp", contacts_pp_},
              {"contacts_pw", contacts_pw_},
              {"mean_coordination", [&] {
                   std::vector<double> z(contact_times_.size());
                   for (std::size_t k = 0; k < z.size(); ++k)
                       z[k] = (2 * contacts_pp_[k] + contacts_pw_[k]) / static_cast<double>(n);
                   return z;
               }()}}},
            {"coordination_distribution", [&] {
                 // number of particles with z = 0, 1, 2, ... contacts (walls included) at the end
                 std::vector<int> histogram;
                 for (int z : coordination_numbers(n, sim.contacts())) {
                     if (static_cast<std::size_t>(z) >= histogram.size()) histogram.resize(static_cast<std::size_t>(z) + 1, 0);
                     ++histogram[static_cast<std::size_t>(z)];
                 }
                 return histogram;
             }()}};
}

}  // namespace

void SettlingOptions::set_common_defaults(CommonOptions& o) {
    o.diameter = 2e-3;
    o.material = Material{2500.0, 1e7, 0.3, 0.3, 1e-5, 0.3, 0.3};
}

void SettlingOptions::validate(const CommonOptions&) const {
    if (!initial_state.empty() && !std::filesystem::is_regular_file(initial_state))
        throw InputError("--initial-state " + initial_state + " is not a regular file: give a LAMMPS data file");
    require_positive("gravity", gravity, "m/s^2");
    if (size_distribution == "uniform")
        require_range("diameter-spread", diameter_spread, 0, 0.9, false, false, "",
                      "give the relative half-width of the diameters, e.g. 0.2");
    else if (size_distribution == "lognormal")
        require_range("diameter-spread", diameter_spread, 0, 0.5, false, false, "",
                      "give the standard deviation of ln d, e.g. 0.15");
    else if (diameter_spread != 0)
        throw InputError("--diameter-spread = " + std::to_string(diameter_spread) +
                         " needs --size-distribution uniform or lognormal");
    require_range("stop-kinetic-fraction", stop_kinetic_fraction, 0, 1, false, true, "",
                  "give a small fraction, e.g. 1e-6, or 0 to run to --t-end");
    const double box[3] = {box_x, box_y, box_z};
    for (int d = 0; d < 3; ++d)
        require_non_negative(d == 0 ? "box-x" : d == 1 ? "box-y" : "box-z", box[d], "m");
    if (initial_state.empty() && (particles < 1 || particles > 2000000))
        throw InputError("--particles = " + std::to_string(particles) +
                         " is outside [1, 2000000]: Cascade is serial; for larger beds export the scene to "
                         "LAMMPS (README, 'When one machine is not enough')");
}

std::unique_ptr<Case> make_settling_case() { return std::make_unique<SettlingCase>(); }

}  // namespace cascade
