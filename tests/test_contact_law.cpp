// Each Table 1 term against its formula, and the springs against their potentials.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "core/contact_law.hpp"

using namespace cascade;

BOOST_AUTO_TEST_SUITE(contact_law)

BOOST_AUTO_TEST_CASE(effective_modulus_reduces_to_table1) {
    // E* = E / [2(1-ν²)] for identical materials.
    const double e = law::effective_modulus(1e7, 0.3, 1e7, 0.3);
    BOOST_TEST(e == 1e7 / (2 * (1 - 0.09)), boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(hertz_force_value) {
    // (4/3) E* √R* δ^{3/2} at E* = 5e6 Pa, R* = 1e-3 m, δ = 1e-5 m, worked by hand:
    // 4/3 · 5e6 · 0.0316227766 · 3.16227766e-8 = 6.6666667e-3 N
    BOOST_TEST(law::hertz_force(5e6, 1e-3, 1e-5) == 4.0 / 3.0 * 5e6 * 1e-4 * 1e-5 * std::sqrt(10.0) * std::sqrt(10.0) / 10.0,
               boost::test_tools::tolerance(1e-13));
    BOOST_TEST(law::hertz_force(5e6, 1e-3, 1e-5) == 6.666666666666667e-3, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(hertz_force_is_minus_gradient_of_potential) {
    // central differences in long double: error O(h²) ≈ (1e-4)² relative
    for (long double delta : {1e-7L, 1e-6L, 3e-5L, 2e-4L}) {
        const long double h = 1e-4L * delta;
        const long double de = (law::hertz_potential<long double>(6e6L, 7e-4L, delta + h) -
                                law::hertz_potential<long double>(6e6L, 7e-4L, delta - h)) /
                               (2 * h);
        const long double f = law::hertz_force<long double>(6e6L, 7e-4L, delta);
        BOOST_TEST(static_cast<double>(std::fabs(de - f) / f) < 1e-8);
    }
}

BOOST_AUTO_TEST_CASE(tangential_spring_is_gradient_of_its_energy_at_fixed_load) {
    const long double mu = 0.3L, fn = 0.02L, dmax = 4e-6L;
    for (long double zeta : {0.01L, 0.2L, 0.5L, 0.9L, 0.999L}) {
        const long double h = 1e-6L;
        const long double du = (law::tangential_elastic_energy(mu, fn, dmax, zeta + h) -
                                law::tangential_elastic_energy(mu, fn, dmax, zeta - h)) /
                               (2 * h * dmax);
        const long double f = law::tangential_elastic_force(mu, fn, zeta);
        BOOST_TEST(static_cast<double>(std::fabs(du - f) / f) < 1e-7);
    }
    // at ζ = 1 the spring reaches the Coulomb force, and U_t continues linearly beyond
    BOOST_TEST(law::tangential_elastic_force(0.3, 0.02, 1.0) == law::coulomb_force(0.3, 0.02));
    const double u1 = law::tangential_elastic_energy(0.3, 0.02, 4e-6, 1.0);
    BOOST_TEST(u1 == 0.6 * 0.3 * 0.02 * 4e-6, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(law::tangential_elastic_energy(0.3, 0.02, 4e-6, 1.5) - u1 ==
                   law::slip_dissipation(0.3, 0.02, 1.5 * 4e-6, 4e-6),
               boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(max_tangential_displacement_value) {
    // δ_t,max = μ_s δ_n (2-ν)/(2(1-ν)): 0.3 · 1e-5 · 1.7 / 1.4
    BOOST_TEST(law::max_tangential_displacement(0.3, 1e-5, 0.3) == 0.3 * 1e-5 * 1.7 / 1.4,
               boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(damping_coefficients_value) {
    // η_n = c_n (6 m E* √(R* δ))^{1/2}
    BOOST_TEST(law::normal_damping_coefficient(0.3, 2e-5, 5e6, 1e-3, 1e-5) ==
                   0.3 * std::sqrt(6 * 2e-5 * 5e6 * std::sqrt(1e-8)),
               boost::test_tools::tolerance(1e-14));
    // η_t = c_t (6 μ_s m |f_en| √(1-ζ) / δ_t,max)^{1/2}
    BOOST_TEST(law::tangential_damping_coefficient(0.2, 0.3, 2e-5, 0.01, 0.36, 4e-6) ==
                   0.2 * std::sqrt(6 * 0.3 * 2e-5 * 0.01 * 0.8 / 4e-6),
               boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rolling_torque_limiter) {
    // the limiter caps the torque at the value that brings the relative spin to rest in one step
    const double inv_i = 1.0 / 4e-11, dt = 1e-6;
    BOOST_TEST(law::rolling_torque(1e-5, 0.01, 100.0, inv_i, dt) == 1e-7, boost::test_tools::tolerance(1e-15));
    const double small_spin = 1e-3;
    const double t = law::rolling_torque(1e-5, 0.01, small_spin, inv_i, dt);
    BOOST_TEST(t == small_spin / (dt * inv_i), boost::test_tools::tolerance(1e-14));
    BOOST_TEST(t * dt * inv_i <= small_spin * (1 + 1e-15));
}

BOOST_AUTO_TEST_CASE(restitution_closed_form) {
    BOOST_TEST(law::restitution_from_damping(0.0) == 1.0);
    const double b = 0.3 * std::sqrt(0.9);
    BOOST_TEST(law::restitution_from_damping(0.3) == std::exp(-M_PI * b / std::sqrt(1 - b * b)),
               boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_SUITE_END()
