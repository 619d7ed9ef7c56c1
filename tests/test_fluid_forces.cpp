// The particle-fluid force laws (core/fluid_forces.hpp) against their defining formulas.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "core/fluid_forces.hpp"

using namespace cascade;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(fluid_forces)

BOOST_AUTO_TEST_CASE(di_felice_exponent_values) {
    BOOST_TEST(fluid::di_felice_exponent(std::pow(10.0, 1.5)) == 3.05, tt::tolerance(1e-14));
    BOOST_TEST(fluid::di_felice_exponent(1e-12) == 3.7, tt::tolerance(1e-12));
    BOOST_TEST(fluid::di_felice_exponent(0.0) == 3.7);  // log10(0) = -inf: the exponential vanishes
    BOOST_TEST(fluid::di_felice_exponent(1e9) == 3.7, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(drag_equals_the_written_formula) {
    // at Re = 10^1.5 exactly: f = 0.125 C_d0 ρ π d² ε² |w| w ε^{-3.05}
    const double rho = 1.2, mu = 1.8e-5, d = 2e-3, eps = 0.6;
    const double speed = std::pow(10.0, 1.5) * mu / (rho * d * eps);
    const Vec3 w = speed * Vec3(0.6, 0, 0.8);
    const double cd = std::pow(0.63 + 4.8 / std::pow(10.0, 0.75), 2);
    const Vec3 expected = 0.125 * cd * rho * M_PI * d * d * eps * eps * speed * std::pow(eps, -3.05) * w;
    const Vec3 f = fluid::di_felice_drag(rho, mu, d, eps, w);
    BOOST_TEST((f - expected).norm() / expected.norm() < 1e-14);
    BOOST_TEST(fluid::di_felice_drag(rho, mu, d, eps, Vec3::Zero()).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(stokes_limit) {
    // Re -> 0: f -> 2.88 π μ d ε^{1-3.7} w, 0.96 of Stokes at ε = 1
    const double rho = 1.2, mu = 1.8e-5, d = 1e-4;
    for (double eps : {1.0, 0.5}) {
        const Vec3 w(0, 0, 1e-9);
        const Vec3 f = fluid::di_felice_drag(rho, mu, d, eps, w);
        const double limit = 2.88 * M_PI * mu * d * std::pow(eps, 1 - 3.7) * w.z();
        BOOST_TEST_CONTEXT("porosity " << eps) { BOOST_TEST(f.z() == limit, tt::tolerance(1e-4)); }
    }
}

BOOST_AUTO_TEST_CASE(terminal_speed_balances_weight) {
    // the closed form is the speed at which drag (ε = 1) equals the weight less buoyancy
    const double rho = 1.2, mu = 1.8e-5, rho_p = 2500, d = 2e-3, g = 9.81;
    const double vt = fluid::terminal_speed(rho, mu, rho_p, d, g);
    const double drag = fluid::di_felice_drag(rho, mu, d, 1.0, Vec3(0, 0, vt)).z();
    const double net_weight = (rho_p - rho) * M_PI / 6 * d * d * d * g;
    BOOST_TEST(drag == net_weight, tt::tolerance(1e-10));
    BOOST_TEST(vt > 5.0);   // a 2 mm glass bead in air falls at about 10 m/s
    BOOST_TEST(vt < 20.0);
}

BOOST_AUTO_TEST_CASE(minimum_fluidization_correlations) {
    // Ergun's U_mf is where its pressure gradient carries the buoyant weight (1-ε)(ρ_p-ρ_f) g
    const double rho = 1.2, mu = 1.8e-5, rho_p = 2500, d = 2e-3, g = 9.81, eps = 0.4;
    const double u = fluid::ergun_minimum_fluidization(rho, mu, rho_p, d, g, eps);
    BOOST_TEST(fluid::ergun_pressure_gradient(rho, mu, d, eps, u) == (1 - eps) * (rho_p - rho) * g, tt::tolerance(1e-10));
    const double wen_yu = fluid::wen_yu_minimum_fluidization(rho, mu, rho_p, d, g);
    BOOST_TEST(wen_yu > 0.5);  // about 1 m/s for 2 mm glass in air (Geldart D)
    BOOST_TEST(wen_yu < 1.5);
}

BOOST_AUTO_TEST_SUITE_END()
