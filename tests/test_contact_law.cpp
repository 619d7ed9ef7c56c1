// Each Table 1 term against its formula, and the springs against their potentials.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "core/dem/contact_law.hpp"
#include "core/types.hpp"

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
    BOOST_TEST(law::tangential_damping_coefficient(0.2, 0.3, 2e-5, 0.01, 0.36, 1 / 4e-6) ==
                   0.2 * std::sqrt(6 * 0.3 * 2e-5 * 0.01 * 0.8 / 4e-6),
               boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rolling_torque_holds_a_contact_at_rest) {
    // ω_ij = 0 and other torques within the limit: T_r cancels them exactly (static resistance)
    const double inverse_inertia = 1.0 / 4e-11, dt = 1e-6, mu_r = 1e-5, normal_force = 0.01;
    const Vec3 other_torque(2e-8, -5e-8, 1e-8);  // |T| = 5.5e-8 < μ_r |f_en| = 1e-7
    const Vec3 t = to_vec3(law::rolling_torque(mu_r, normal_force, to_vector3(Vec3::Zero()),
                                               to_vector3(dt * inverse_inertia * other_torque), inverse_inertia, dt));
    BOOST_TEST((t + other_torque).norm() <= 1e-15 * other_torque.norm());
    // beyond the limit: the torque is μ_r |f_en|, against the spin the step would leave
    const Vec3 big = 10 * other_torque;
    const Vec3 capped = to_vec3(law::rolling_torque(mu_r, normal_force, to_vector3(Vec3::Zero()),
                                                    to_vector3(dt * inverse_inertia * big), inverse_inertia, dt));
    BOOST_TEST(capped.norm() == mu_r * normal_force, boost::test_tools::tolerance(1e-14));
    BOOST_TEST((capped.normalized() + big.normalized()).norm() <= 1e-14);
}

BOOST_AUTO_TEST_CASE(rolling_torque_never_creates_energy_or_reverses_the_spin) {
    // Random spins a, changes b from other torques and limits. With c = dt s T_r the change from
    // the torque: |T_r| ≤ μ_r |f_en|; booked power T_r·(a + (b + c)/2) ≤ 0; the torque does not
    // reverse the spin the step would otherwise leave, (a + b + c)·(a + b) ≥ 0; and when the
    // others do not reverse a (a·(a + b) ≥ 0) and the limit allows, the contact ends at rest.
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 3);
    const double dt = 1e-6, share = 2.5e10;
    int stopped = 0, reversed_by_others = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec3 a(g(rng), g(rng), g(rng)), b = 3 * Vec3(g(rng), g(rng), g(rng));
        const double limit_torque = u(rng) / (dt * share);  // |c| limit u(rng) rad/s
        const Vec3 t = to_vec3(law::rolling_torque(limit_torque, 1.0, to_vector3(a), to_vector3(b), share, dt));
        const Vec3 c = dt * share * t;
        const double scale = (a.norm() + b.norm()) * (a.norm() + b.norm());
        BOOST_TEST(t.norm() <= limit_torque * (1 + 1e-14));
        BOOST_TEST(c.dot(2 * a + b + c) <= 1e-14 * scale);
        BOOST_TEST((a + b + c).dot(a + b) >= -1e-14 * scale);
        if (a.dot(a + b) >= 0 && (a + b).norm() < 0.999 * limit_torque * dt * share) {
            BOOST_TEST((a + b + c).norm() <= 1e-14 * (a.norm() + b.norm()));
            ++stopped;
        }
        if (a.dot(a + b) < 0) ++reversed_by_others;
    }
    BOOST_TEST(stopped > 200);  // both branches were exercised
    BOOST_TEST(reversed_by_others > 1000);
}

namespace {
// The impulse of δ^{1/4} over [a, b] for δ = w (t - t0) (or its mirror), by Simpson's rule on
// 20 000 intervals after the substitution t - t0 = x^4, which makes the integrand smooth:
// ∫ (w u)^{1/4} du = ∫ w^{1/4} x 4x³ dx.
double quarter_power_impulse(double w, double from, double to) {
    const double a = std::sqrt(std::sqrt(from)), b = std::sqrt(std::sqrt(to));
    const int n = 20000;
    const double step = (b - a) / n;
    auto f = [w](double x) { return std::sqrt(std::sqrt(w)) * 4 * x * x * x * x; };
    double sum = f(a) + f(b);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(a + k * step);
    return sum * step / 3;
}
}  // namespace

BOOST_AUTO_TEST_CASE(dashpot_factor_is_the_windows_impulse_near_a_touch_point) {
    // φ times the midpoint value 2h A δ^{1/4} is the impulse of A δ(t)^{1/4} over what the window
    // must carry, for δ linear in time at speed w (law::dashpot_step): within the contact the
    // window [t - h, t + h]; at the first evaluation (fresh, q > 1/2) from the touch point to t + h;
    // at the last before separation (predicted) from t - h to the separation.
    const double w = 0.7, dt = 2e-6, h = dt / 2;
    for (double s : {2.0, 2.5, 4.0, 10.0, 100.0}) {  // within: the series, to 2e-5 of φ
        const double overlap = s * w * h;
        const auto step = law::dashpot_step(overlap, -w, -w, dt, false, false);
        const double exact = quarter_power_impulse(w, (s - 1) * h, (s + 1) * h) / (dt * std::sqrt(std::sqrt(overlap)));
        BOOST_TEST(step.factor == exact, boost::test_tools::tolerance(2e-5));
        BOOST_TEST(!step.claims);
    }
    for (double s : {0.01, 0.3, 1.0, 1.5, 1.99}) {
        const double overlap = s * w * h;
        // first: the contact touched (s + 1) h before the window's end
        const auto first = law::dashpot_step(overlap, -w, -w, dt, true, false);
        BOOST_TEST(first.factor ==
                       quarter_power_impulse(w, 0.0, (s + 1) * h) / (dt * std::sqrt(std::sqrt(overlap))),
                   boost::test_tools::tolerance(1e-9));
        BOOST_TEST(!first.claims);
        // last: separating at w, and the next drift (at 2 v_pred - v = w) takes the overlap below zero
        const auto last = law::dashpot_step(overlap, w, w, dt, false, false);
        BOOST_TEST(last.factor == first.factor, boost::test_tools::tolerance(1e-15));
        BOOST_TEST(last.claims);
        // the next evaluation after a claim that still finds the contact is an inner window (here
        // q > 1/2, where the linear model does not hold: the midpoint value), not a second edge
        const auto after = law::dashpot_step(overlap, w, w, dt, false, true);
        BOOST_TEST(after.factor == 1.0);
        BOOST_TEST(!after.claims);
    }
    // separating, but the next drift keeps the overlap (decelerated): not the last, no claim
    const auto kept = law::dashpot_step(3.0 * w * h, w, 0.2 * w, dt, false, false);
    BOOST_TEST(!kept.claims);
    // approaching, not fresh, with the linear model's touch point within half a step: midpoint value
    BOOST_TEST(law::dashpot_step(0.5 * w * h, -w, -w, dt, false, false).factor == 1.0);
    // at rest and at a zero overlap: the midpoint value
    BOOST_TEST(law::dashpot_step(1e-7, 0.0, 0.0, dt, true, false).factor == 1.0);
    BOOST_TEST(law::dashpot_step(0.0, -w, -w, dt, false, false).factor == 1.0);
}

BOOST_AUTO_TEST_CASE(dashpot_factor_always_positive) {
    // over overlaps, speeds and predictions in every combination of the flags: a dashpot scaled by
    // φ still only dissipates
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> decade(-12.0, 1.0), sign(-1.0, 1.0);
    double lowest = 1;
    for (int k = 0; k < 100000; ++k) {
        const double overlap = std::pow(10.0, decade(random) - 3), approach = sign(random) * std::pow(10.0, decade(random));
        const double predicted = approach * (1 + 0.5 * sign(random));
        const auto step = law::dashpot_step(overlap, approach, predicted, 1e-6, k % 2 == 0, k % 3 == 0);
        lowest = std::min(lowest, step.factor);
        BOOST_TEST_REQUIRE(std::isfinite(step.factor));
    }
    BOOST_TEST(lowest > 0.0);
}

BOOST_AUTO_TEST_CASE(restitution_closed_form) {
    BOOST_TEST(law::restitution_from_damping(0.0) == 1.0);
    const double b = 0.3 * std::sqrt(0.9);
    BOOST_TEST(law::restitution_from_damping(0.3) == std::exp(-M_PI * b / std::sqrt(1 - b * b)),
               boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_SUITE_END()
