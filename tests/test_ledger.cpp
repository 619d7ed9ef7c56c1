// The ledger: the half-kick identity, closure at round-off over random dense scenes for every
// combination of contact terms, stocks booked per contact, and the physical residual's order.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "core/dem/integration.hpp"
#include "core/ledger/ledger.hpp"
#include "tests/scenes.hpp"

using namespace cascade;

BOOST_AUTO_TEST_SUITE(ledger)

BOOST_AUTO_TEST_CASE(long_double_is_wider_than_double) {
    BOOST_TEST(std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits);
}

BOOST_AUTO_TEST_CASE(half_kick_identity_for_random_forces) {
    // A body force m g with random g and random velocities: one booked half kick equals the
    // kinetic-energy change it makes, to round-off, for any step.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 100; ++trial) {
        Particles p;
        for (int i = 0; i < 20; ++i)
            p.add(Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), Vec3::Zero(), 1e-3 * (1.5 + u(rng)), 2500);
        const Vec3 g = 100 * Vec3(u(rng), u(rng), u(rng));
        for (std::size_t i = 0; i < p.size(); ++i) p.force[i] = p.mass[i] * g;
        const double h = std::pow(10.0, -6 + 4 * (u(rng) + 1) / 2);  // 1e-6 .. 1e-2 s
        EnergyLedger L;
        ContactSet none;
        std::vector<Vec3> mv, ms;
        const Energy before = kinetic_translational(p);
        book_work(L, p, {}, none, g, h, 0.5 * h, true, mv, ms);
        // the half kick of the force m g: the records' accumulators hold it after write_records
        SphereRecords records;
        write_records(p, records, 2 * h, g);
        KickSettings k;
        k.dt = 2 * h;
        KickGuards guards;
        finish_evaluation(records, k, true, 0, p.size(), guards, nullptr);
        read_records(records, p);
        const Energy change = kinetic_translational(p) - before;
        BOOST_TEST(static_cast<double>(std::fabs(change - L.work_gravity)) <=
                   1e-15 * static_cast<double>(before + std::fabs(change)));
    }
}

namespace {

struct Run {
    double max_residual_rel = 0;
    double min_dissipation = 0;  // most negative dissipation channel at the end [J]
    double stock_mismatch = 0;   // |Σ per-contact booked - ledger elastic_normal| / scale
    double work_boundaries = 0;
    std::size_t contacts = 0;
};

Run run_scene(const Material& m, int steps, double dt, unsigned seed) {
    Scene scene = test::dense_scene(60, seed, m);
    SimulationSettings st;
    st.dt = dt;
    st.alarm_tolerance = 0.5;  // the closure is under test here, not the alarm
    Simulation sim(std::move(scene), st);
    Run r;
    for (int k = 0; k < steps; ++k) {
        sim.step();
        if (k % 50 == 0 || k == steps - 1) {
            const LedgerSnapshot s = sim.audit();
            r.max_residual_rel = std::max(r.max_residual_rel, static_cast<double>(s.residual_rel));
        }
        r.contacts += sim.last_evaluation().live_contacts[0] + sim.last_evaluation().live_contacts[1];
    }
    const LedgerSnapshot s = sim.audit();
    for (const auto& [name, value] : s.channels)
        if (name.rfind("dissipation_", 0) == 0)
            r.min_dissipation = std::min(r.min_dissipation, static_cast<double>(value));
    // the contacts' own booked stocks against the ledger's (both without the last half kick)
    Energy booked = 0;
    for (int kind = 0; kind < 2; ++kind) {
        const LiveContacts& live = sim.live_contacts(kind);
        for (std::size_t c = 0; c < live.count; ++c) booked += live.elastic_normal_booked[c];
    }
    const EnergyLedger& L = sim.ledger();
    Energy ledger_stock = 0;
    for (int k = 0; k < 2; ++k) ledger_stock += L.initial_elastic_normal[k] - L.work_normal_elastic[k] - L.contact_release_normal[k];
    r.stock_mismatch = static_cast<double>(std::fabs(booked - ledger_stock) / s.scale);
    r.work_boundaries = static_cast<double>(s.value("work_boundaries"));
    return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(closure_for_every_combination_of_terms_and_three_time_steps) {
    // 16 combinations of {normal damping, tangential (μ_s), tangential damping, rolling} at
    // three time steps, in a dense polydisperse scene with walls, a moving wall and gravity.
    // The closure is round-off: 1e-13 leaves a factor 1000 over what is seen (1e-16).
    for (int code = 0; code < 16; ++code) {
        Material m = test::full_material();
        m.normal_damping = (code & 1) ? 0.3 : 0.0;
        m.sliding_friction = (code & 2) ? 0.3 : 0.0;
        m.tangential_damping = (code & 4) ? 0.3 : 0.0;
        m.rolling_friction = (code & 8) ? 2e-5 : 0.0;
        for (double dt : {2e-6, 1e-6, 5e-7}) {
            const Run r = run_scene(m, static_cast<int>(4e-4 / dt), dt, 100 + static_cast<unsigned>(code));
            BOOST_TEST(r.max_residual_rel <= 1e-13, "terms " << code << " dt " << dt << ": residual_rel " << r.max_residual_rel);
            BOOST_TEST(r.stock_mismatch <= 1e-13, "terms " << code << " dt " << dt);
            BOOST_TEST(r.contacts > 0u);
            BOOST_TEST(r.work_boundaries != 0.0);
            // the physically non-negative channels: the dashpots' at their own velocities, slip, release
            BOOST_TEST(r.min_dissipation >= -1e-12, "terms " << code << " dt " << dt);
        }
    }
}

BOOST_AUTO_TEST_CASE(alarm_does_not_fire_on_a_dense_scene) {
    Scene scene = test::dense_scene(60, 5, test::full_material());
    SimulationSettings st;
    st.dt = 1e-6;
    Simulation sim(std::move(scene), st);
    for (int k = 0; k < 3000; ++k) {
        sim.step();
        BOOST_REQUIRE(!sim.check());
    }
    BOOST_TEST(sim.worst_alarm_ratio() < st.alarm_tolerance);
}

BOOST_AUTO_TEST_CASE(attribution_sums_to_the_channels) {
    // Every dissipation channel shared out to particles, and to the bins of the contact points,
    // adds up to the raw ledger's channel: a dense scene with every term, moving walls, contacts
    // that end (release) and are dropped.
    Scene scene = test::dense_scene(60, 9, test::full_material());
    SimulationSettings st;
    st.dt = 1e-6;
    st.attribute_dissipation = true;
    const Vec3 side(scene.walls[2].point.x(), scene.walls[4].point.y(), scene.walls[5].point.z());
    st.dissipation_bins = SpatialBins::covering(Vec3::Zero(), side, 2e-3);
    Simulation with(scene, st);
    st.attribute_dissipation = false;
    st.dissipation_bins.reset();
    Simulation without(std::move(scene), st);
    for (int k = 0; k < 3000; ++k) {
        with.step();
        without.step();
    }
    const EnergyLedger& L = with.ledger();
    const DissipationAttribution& d = *with.dissipation_attribution();
    BOOST_REQUIRE(d.spatial);
    BOOST_TEST(d.bins.size() > 4u);
    auto sum = [](const std::vector<Energy>& v) {
        Energy s = 0;
        for (Energy x : v) s += x;
        return s;
    };
    using A = DissipationAttribution;
    auto check = [&](int mechanism, Energy channel) {
        BOOST_TEST_CONTEXT(A::name(mechanism)) {
            BOOST_TEST(channel > 0.0L);
            const auto m = static_cast<std::size_t>(mechanism);
            BOOST_TEST(static_cast<double>(std::fabs(sum(d.particle[m]) - channel) / channel) < 1e-12);
            BOOST_TEST(static_cast<double>(std::fabs(sum(d.field[m]) - channel) / channel) < 1e-12);
        }
    };
    check(A::normal_damping, -(L.work_normal_damping[0] + L.work_normal_damping[1]));
    check(A::tangential_damping, -(L.work_tangential_damping[0] + L.work_tangential_damping[1]));
    check(A::rolling_friction, -(L.work_rolling[0] + L.work_rolling[1]));
    check(A::sliding_friction, L.dissipation_sliding_friction[0] + L.dissipation_sliding_friction[1]);
    check(A::contact_release, L.contact_release_tangential[0] + L.contact_release_tangential[1]);
    // attributing changes nothing the run computes
    BOOST_TEST(with.particles().position == without.particles().position);
    BOOST_TEST(without.dissipation_attribution() == nullptr);
}

BOOST_AUTO_TEST_CASE(attribution_is_at_the_contact_point) {
    // A sphere dropped on the floor with bins R/2 tall: its centre never goes below R - δ_max,
    // in the second layer, but every joule of its contact is dissipated at the floor, z = 0.
    Scene scene;
    scene.material = test::full_material();
    const double r = 1e-3;
    scene.particles.add(Vec3(2.5 * r, 2.5 * r, 1.02 * r), Vec3(0.3, 0, -0.5), Vec3(0, 200, 0), r,
                        scene.material.density);
    scene.walls = box_walls(5 * r, 5 * r, 5 * r, false);
    scene.gravity = Vec3(0, 0, -9.81);
    SimulationSettings st;
    st.dt = 1e-7;
    st.attribute_dissipation = true;
    st.dissipation_bins = SpatialBins::covering(Vec3::Zero(), Vec3::Constant(5 * r), 0.5 * r);
    Simulation sim(std::move(scene), st);
    double lowest = 1;
    for (int k = 0; k < 20000; ++k) {
        sim.step();
        lowest = std::min(lowest, sim.particles().position[0].z());
    }
    BOOST_TEST(lowest > 0.5 * r);  // the centre stayed in the second layer or above
    const DissipationAttribution& d = *sim.dissipation_attribution();
    Energy floor_layer = 0, elsewhere = 0;
    for (int m = 0; m < DissipationAttribution::mechanisms; ++m)
        for (std::size_t b = 0; b < d.bins.size(); ++b)
            (b < static_cast<std::size_t>(d.bins.nx) ? floor_layer : elsewhere) += d.field[static_cast<std::size_t>(m)][b];
    BOOST_TEST(floor_layer > 0.0L);
    BOOST_TEST(elsewhere == 0.0L);
    // and in the column of x = 2.5 R (the contact point has not moved far along x)
    const std::size_t column = static_cast<std::size_t>(d.bins.column(2.5 * r));
    Energy in_column = 0;
    for (int m = 0; m < DissipationAttribution::mechanisms; ++m) in_column += d.field[static_cast<std::size_t>(m)][column];
    BOOST_TEST(static_cast<double>(in_column / floor_layer) > 0.99);
}

BOOST_AUTO_TEST_SUITE_END()
