// The gas phase: coupling identities, the projection, and plane Poiseuille flow.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <optional>
#include <array>
#include <random>

#include "core/gas/gas_coupling.hpp"
#include "core/gas/gas_phase.hpp"
#include "core/gas/gas_predictor.hpp"
#include "core/gas/gas_projection.hpp"
#include "core/io/checkpoint.hpp"
#include "core/ledger/two_phase_budget.hpp"
#include "core/simulation.hpp"
#include "tests/scenes.hpp"
#include "verify/gas_scenarios.hpp"

using namespace cascade;

namespace {
Particles random_particles(int n, const Vec3& box, double radius, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    Particles p;
    for (int i = 0; i < n; ++i)
        p.add(Vec3(radius + (box.x() - 2 * radius) * u(rng), radius + (box.y() - 2 * radius) * u(rng),
                   radius + (box.z() - 2 * radius) * u(rng)),
              Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), Vec3::Zero(), radius * (0.8 + 0.4 * u(rng)), 2500);
    return p;
}

// As random_particles, but each sphere clear of the ones before it (drawn again where it would
// overlap one): a scene a coupled run can start from without spheres inside each other.
Particles separated_particles(int n, const Vec3& box, double radius, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    Particles p;
    while (static_cast<int>(p.size()) < n) {
        const double r = radius * (0.8 + 0.4 * u(rng));
        const Vec3 x(r + (box.x() - 2 * r) * u(rng), r + (box.y() - 2 * r) * u(rng), r + (box.z() - 2 * r) * u(rng));
        const Vec3 v(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        bool clear = true;
        for (std::size_t j = 0; j < p.size() && clear; ++j) clear = (p.position[j] - x).norm() > p.radius[j] + r;
        if (clear) p.add(x, v, Vec3::Zero(), r, 2500);
    }
    return p;
}

void random_gas(GasState& s, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (auto& v : s.velocity)
        for (double& x : v) x = u(rng);
    for (double& x : s.pressure) x = 100 * u(rng);
    for (int a = 0; a < 3; ++a) s.pressure_gradient[static_cast<std::size_t>(a)] = pressure_gradient_at_faces(s, a);
}
// A coupled run in a 12 × 6 × 30 mm walled column under gravity, 4 × 2 × 10 gas cells, the gas
// entering at `inlet` [m/s] from t = 0 (test::gas_column).
const Vec3 column(0.012, 0.006, 0.03);
Simulation coupled_column(Particles particles, double inlet) {
    return test::gas_column(std::move(particles), {column, {4, 2, 10}, inlet});
}
}  // namespace

BOOST_AUTO_TEST_SUITE(gas)

BOOST_AUTO_TEST_CASE(porosity_holds_the_solid_volume) {
    // every node set's solid volumes add up to the particles' volume (the weights sum to one)
    const Vec3 box(0.02, 0.006, 0.03);
    GasGrid grid(5, 2, 7, box.x(), box.y(), box.z());
    GasState s(grid);
    const Particles p = random_particles(200, box, 4e-4, 3);
    update_porosity(s, p, 0.0);
    double volume = 0;
    for (double r : p.radius) volume += 4.0 / 3.0 * M_PI * r * r * r;
    auto solid = [](const NodeSet& set, const std::vector<double>& eps) {
        double sum = 0;
        for (int k = 0; k < set.count[2]; ++k)
            for (int j = 0; j < set.count[1]; ++j)
                for (int i = 0; i < set.count[0]; ++i)
                    sum += (1 - eps[set.full_index(i, j, k)]) * set.node_length(0, i) * set.node_length(1, j) * set.node_length(2, k);
        return sum;
    };
    BOOST_TEST(solid(grid.centres, s.porosity) == volume, boost::test_tools::tolerance(1e-12));
    for (int a = 0; a < 3; ++a)
        BOOST_TEST(solid(grid.faces[a], s.face_porosity[static_cast<std::size_t>(a)]) == volume, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(coupling_conserves_momentum) {
    // what the particles receive (drag and pressure-gradient force over the evaluations of a gas
    // step) is what is deposited on the gas's faces, boundary faces included
    const Vec3 box(0.02, 0.004, 0.03);
    GasGrid grid(6, 1, 8, box.x(), box.y(), box.z());  // one cell thick: v goes to the walls
    GasState s(grid);
    const Particles p = random_particles(150, box, 5e-4, 5);
    GasSettings settings;
    update_porosity(s, p, settings.minimum_porosity);
    random_gas(s, 7);
    ParticleCoupling coupling;
    coupling.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) take_gas_at(s, settings, i, p.position[i], p.radius[i], coupling);
    SphereRecords records;
    records.resize(p.size());
    FluidForces f;
    f.drag.resize(p.size());
    f.pressure_gradient.resize(p.size());
    const double dt = 1e-5;
    Vec3 received = Vec3::Zero();
    for (int evaluation = 0; evaluation < 3; ++evaluation) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            // the particle's predicted velocity v + k changes between evaluations
            SphereKinematics& k = records.kinematics[i];
            k.vx = p.velocity[i].x() * (1 + 0.1 * evaluation), k.vy = p.velocity[i].y(), k.vz = p.velocity[i].z();
            k.kx = k.ky = 0, k.kz = -1e-3 * evaluation;
        }
        fluid_forces_on(records, 0, p.size(), dt, coupling, f, false);
        for (std::size_t i = 0; i < p.size(); ++i) received += dt * (f.drag[i] + f.pressure_gradient[i]);
    }
    deposit_reaction(s, coupling);
    Vec3 deposited = s.impulse_to_walls;
    for (int a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < s.drag_impulse[static_cast<std::size_t>(a)].size(); ++k)
            deposited[a] += s.drag_impulse[static_cast<std::size_t>(a)][k] + s.pressure_force_impulse[static_cast<std::size_t>(a)][k];
    BOOST_TEST(received.norm() > 0);
    BOOST_TEST((received - deposited).norm() <= 1e-14 * received.norm());
}

BOOST_AUTO_TEST_CASE(projection_satisfies_continuity) {
    // a random predicted velocity, a porosity that changed: after the projection the averaged
    // continuity equation holds to round-off in every cell
    const Vec3 box(0.01, 0.005, 0.02);
    GasGrid grid(4, 3, 6, box.x(), box.y(), box.z());
    GasState s(grid);
    update_porosity(s, random_particles(60, box, 4e-4, 1), 0.2);
    s.previous_porosity = s.porosity;
    update_porosity(s, random_particles(60, box, 4e-4, 2), 0.2);
    random_gas(s, 11);
    apply_velocity_boundaries(s, 0.3);
    PressureProjection projection(grid);
    const double dt = 1e-4;
    const double before = PressureProjection::continuity_residual(s, dt).lpNorm<Eigen::Infinity>();
    projection.project(s, 1.2, dt);
    BOOST_TEST(before > 1.0);
    BOOST_TEST(s.max_divergence < 1e-9 * before);
}

BOOST_AUTO_TEST_CASE(plane_poiseuille_second_order) {
    // plane Poiseuille flow converges to the parabola at second order (verify/gas_scenarios.hpp)
    const double coarse = verify::plane_poiseuille_error(8), fine = verify::plane_poiseuille_error(16);
    const double order = std::log2(coarse / fine);
    BOOST_TEST_MESSAGE("Poiseuille error " << coarse << " (8 cells), " << fine << " (16 cells), order " << order);
    BOOST_TEST(fine < 0.01);
    BOOST_TEST(order > 1.7);
    BOOST_TEST(order < 2.5);
}

BOOST_AUTO_TEST_CASE(gas_ledger_closes_at_round_off) {  // and the momentum audit's split
    // A coupled run whose porosity changes every gas step (120 spheres falling through an upward
    // flow): every term of the gas step booked as applied (GasEnergy), so the gas ledger's closure,
    // checked after every gas step, is round-off, and so is the two-phase budget's; the numerical
    // channels are what the discretisation made, far above round-off, and they add up as their
    // definitions say.
    Simulation sim =
        coupled_column(separated_particles(120, Vec3(column.x(), column.y(), 0.5 * column.z()), 5e-4, 9), 0.5);
    for (int n = 0; n < 3000; ++n) {
        sim.step();
        const std::optional<Failure> failure = sim.check();
        BOOST_REQUIRE_MESSAGE(!failure, (failure ? failure->what + ": " + failure->detail : std::string()));
    }
    const LedgerSnapshot audit = sim.audit();
    const GasEnergy& e = sim.gas()->energy();
    BOOST_TEST_MESSAGE("gas ledger max residual_rel " << e.max_residual_rel << ", residual "
                                                      << static_cast<double>(e.residual()) << " J of "
                                                      << static_cast<double>(e.scale()) << " J");
    BOOST_TEST(sim.gas()->gas_steps() > 100u);
    BOOST_TEST(e.max_residual_rel <= GasPhase::closure_tolerance);
    BOOST_TEST(e.max_residual_rel <= 1e-14);
    const TwoPhaseBudget both = two_phase_budget(e, audit);
    BOOST_TEST(static_cast<double>(std::fabs(both.residual()) / both.scale()) <= 1e-14);
    const Energy work_pg = audit.value("work_pressure_gradient");
    BOOST_TEST_MESSAGE("numerical advection " << static_cast<double>(e.numerical_advection()) << " J, pressure "
                                              << static_cast<double>(e.numerical_pressure()) << " J, f_pg "
                                              << static_cast<double>(e.numerical_pressure_gradient_force(work_pg))
                                              << " J, pumping " << static_cast<double>(e.pumping) << " J");
    // the discretisation's channels are not round-off: they carry what the old residual carried
    BOOST_TEST(std::fabs(static_cast<double>(e.numerical_advection() + e.numerical_pressure() +
                                             e.numerical_pressure_gradient_force(work_pg))) > 1e-8 * static_cast<double>(e.pumping));
    // the momentum audit: its residual is the advection's non-conservation alone (double sums:
    // 1e-12 of the largest term), and it is small against the impulses
    const nlohmann::json m = sim.gas()->momentum_json();
    double largest = 0;
    for (const char* key : {"from_particles_Ns", "pressure_Ns", "gravity_Ns"})
        for (int a = 0; a < 3; ++a) largest = std::max(largest, std::fabs(m.at(key)[a].get<double>()));
    for (int a = 0; a < 3; ++a)
        BOOST_TEST(std::fabs(m.at("residual_Ns")[a].get<double>() - m.at("residual_advection_Ns")[a].get<double>()) <=
                   1e-12 * largest);
    BOOST_TEST_MESSAGE("gas momentum residual_rel " << m.at("residual_rel").get<double>());
}

BOOST_AUTO_TEST_CASE(unstable_gas_step_stops_the_run) {
    // inflow at 60 m/s through cells of 3 mm with a gas step of 1e-4 s: Courant number 2; the
    // run's guard names the gas, not the particles it would throw about
    Particles one;
    one.add(Vec3(0.006, 0.003, 0.01), Vec3::Zero(), Vec3::Zero(), 5e-4, 2500);
    Simulation sim = coupled_column(std::move(one), 60.0);
    for (int n = 0; n < 10; ++n) sim.step();
    const auto failure = sim.check();
    BOOST_REQUIRE(failure);
    BOOST_TEST(failure->what == "gas unstable");
    BOOST_TEST(sim.gas()->state().max_courant > 1.0);
}

// The skew-symmetric convective term only carries kinetic energy through the boundaries
// (gas_predictor.hpp): for any velocities (the distributor's and the outlet's included) and any
// porosities, solenoidal or not, Σ V ρ_f (ε_f u_f A u_f + ½ u_f² ∂ε_f/∂t) over the computed faces
// equals momentum_terms' boundary_power to round-off; the advective form's does not.
BOOST_AUTO_TEST_CASE(skew_symmetric_convection_conserves_kinetic_energy) {
    const GasGrid grid(5, 4, 6, 5e-3, 4e-3, 9e-3);
    GasState gas(grid);
    std::mt19937_64 random(2017);
    std::uniform_real_distribution<double> velocity(-0.5, 0.5), porosity(0.4, 1.0);
    std::array<std::vector<double>, 3> previous;
    for (int a = 0; a < 3; ++a) {
        const auto aa = static_cast<std::size_t>(a);
        previous[aa].assign(grid.face_count(a), 1.0);
        for_each_face(grid, [&](int b, int, int, int, std::size_t f, int along) {
            if (b != a) return;
            gas.face_porosity[aa][f] = porosity(random);
            previous[aa][f] = porosity(random);
            const bool wall = a < 2 && (along == 0 || along == grid.n[a]);  // no penetration
            gas.velocity[aa][f] = wall ? 0.0 : velocity(random);
        });
    }
    const double dt = 1e-4, density = 1.2;
    for (const ConvectiveForm form : {ConvectiveForm::skew_symmetric, ConvectiveForm::advective}) {
        GasSettings settings;
        settings.density = density;
        settings.convection = form;
        double rate = 0, size = 0, boundary = 0;
        for (int a = 0; a < 3; ++a) {
            const auto aa = static_cast<std::size_t>(a);
            std::vector<double> advection, viscous;
            double boundary_power = 0;
            momentum_terms(gas, settings, a, previous[aa], dt, advection, viscous, boundary_power);
            boundary += boundary_power;
            for_each_face(grid, [&](int b, int i, int j, int k, std::size_t f, int along) {
                if (b != a || !updated_face(grid, a, i, j, k)) return;
                const double volume = grid.cell_volume() * (a == 2 && along == grid.n[2] ? 0.5 : 1.0);
                const double u = gas.velocity[aa][f], eps = gas.face_porosity[aa][f];
                const double convective = density * volume * eps * u * advection[f];
                const double porosity_change = 0.5 * density * volume * u * u * (eps - previous[aa][f]) / dt;
                rate += convective + porosity_change;
                size += std::fabs(convective) + std::fabs(porosity_change);
            });
        }
        BOOST_TEST_MESSAGE((form == ConvectiveForm::skew_symmetric ? "skew-symmetric" : "advective")
                           << ": kinetic energy rate of the convective term " << rate << " W, through the boundaries "
                           << boundary << " W, of " << size << " W");
        BOOST_TEST(std::fabs(boundary) > 1e-3 * size);  // the boundaries do carry energy here
        if (form == ConvectiveForm::skew_symmetric)
            BOOST_TEST(std::fabs(rate - boundary) <= 1e-13 * size);
        else
            BOOST_TEST(std::fabs(rate - boundary) > 1e-3 * size);
    }
}

// The gas ledger's closure is a check, not a definition: a velocity that changes without its
// term being booked (here written into the gas's state between two gas steps, as a faulty term
// would) shows in the residual at the next gas step, far above the tolerance the run's alarm
// holds it to (GasPhase::closure_tolerance); untouched, the same run stays at round-off.
BOOST_AUTO_TEST_CASE(an_unbooked_velocity_change_breaks_the_gas_closure) {
    const GasGrid grid(4, 2, 10, column.x(), column.y(), column.z());
    GasSettings settings;
    settings.gravity = Vec3(0, 0, -9.81);
    settings.inlet.constant = 0.5;
    const Particles particles = random_particles(60, Vec3(column.x(), column.y(), 0.5 * column.z()), 5e-4, 3);
    for (const bool tamper : {false, true}) {
        GasPhase gas(grid, settings, 10, 1e-5);
        gas.start(particles);
        std::uint64_t step = 0;
        auto advance = [&](int gas_steps) {
            for (int n = 0; n < 10 * gas_steps; ++n) {
                ++step;
                gas.after_dem_step(step, 1e-5 * static_cast<double>(step), particles);
            }
        };
        advance(20);
        BOOST_TEST(gas.energy().max_residual_rel <= 1e-14);
        if (tamper) {
            // the state begins with the x velocities (GasPhase::write_state): a count, then the values
            StateWriter w;
            gas.write_state(w);
            std::vector<unsigned char> bytes = w.take();
            const std::size_t face = grid.face(0, 2, 1, 5);  // an interior x face
            double u;
            std::memcpy(&u, bytes.data() + 8 + 8 * face, sizeof u);
            u += 0.05;
            std::memcpy(bytes.data() + 8 + 8 * face, &u, sizeof u);
            StateReader r(bytes.data(), bytes.size());
            gas.read_state(r);
        }
        advance(1);
        BOOST_TEST_MESSAGE((tamper ? "tampered" : "untouched") << ": gas ledger max residual_rel "
                                                               << gas.energy().max_residual_rel);
        if (tamper)
            BOOST_TEST(gas.energy().max_residual_rel > 1e3 * GasPhase::closure_tolerance);
        else
            BOOST_TEST(gas.energy().max_residual_rel <= 1e-14);
    }
}

BOOST_AUTO_TEST_SUITE_END()
