// Contact law of Hou, Kuang & Yu (2017), Table 1, as small stateless functions.
//
// Each function is templated on the number type so that the same formula runs in double in
// the time step and in long double in the tests (finite-difference checks of -dU/dδ).
// Units: SI throughout (m, kg, s, N, N m, J). Readings of the paper that are not explicit in
// the excerpt are the ones of core/README.md, contact law and are noted where used.
//
// Sign convention used by every caller (contact_forces.cpp): n is the unit vector from
// particle i towards partner j, v_ij is the velocity of j's contact point relative to i's,
// and every force returned here is a magnitude or a vector acting on i. Table 1 prints the
// damping terms with a leading minus and v_ij = v_j - v_i; taken literally that pulls i
// towards an approaching j. Cascade fixes the sign (core/README.md) so that each dissipative term opposes
// the relative motion that created it, which with v_ij = v_j - v_i means f_i = +η v_ij.
//
// The force kernel evaluates these functions on four contacts at a time (core/dem/contact_kernel.hpp,
// a SIMD batch as the number type), so none of them branches on its arguments: where the law has
// two regimes both are computed and `select` keeps one. select(condition, a, b) is a ? : for
// plain numbers; for a batch it is a lane-wise blend (Selector, specialised where the batch type
// is defined). Both sides are computed in full, so a discarded side may divide by zero or take
// the square root of a negative number; its result is never used.
#pragma once

#include <cmath>

#include "core/vector3.hpp"

namespace cascade::law {

// The blend of `select`; this primary template serves bool conditions.
template <class Condition, class Value>
struct Selector {
    static Value apply(const Condition& condition, const Value& a, const Value& b) { return condition ? a : b; }
};

template <class Condition, class Value>
Value select(const Condition& condition, const Value& a, const Value& b) {
    return Selector<Condition, Value>::apply(condition, a, b);
}

template <class Condition, class Real>
Vector3<Real> select(const Condition& condition, const Vector3<Real>& a, const Vector3<Real>& b) {
    return {select(condition, a.x, b.x), select(condition, a.y, b.y), select(condition, a.z, b.z)};
}

// Whether a condition holds in any lane: the condition itself for a bool; AnyLane is specialised
// where a batch type is defined. A branch on it skips work no lane needs, and changes no result:
// the lanes that do not need it discard it anyway.
template <class Condition>
struct AnyLane {
    static bool apply(const Condition& condition) { return condition; }
};
template <class Condition>
bool any(const Condition& condition) {
    return AnyLane<Condition>::apply(condition);
}

// min(a, b) as (b < a) ? b : a, in every instantiation (a on ties, so that ±0 and equal values
// give the same bits whatever the number type).
template <class Real>
Real minimum(const Real& a, const Real& b) {
    return select(b < a, b, a);
}

// Effective modulus for identical materials, Table 1: E* = E / [2 (1 - ν²)]   [Pa].
// General pair (core/README.md, contact law): 1/E* = (1-ν_i²)/E_i + (1-ν_j²)/E_j, which reduces to it.
template <class Real>
Real effective_modulus(Real youngs_i, Real poisson_i, Real youngs_j, Real poisson_j) {
    return Real(1) / ((Real(1) - poisson_i * poisson_i) / youngs_i +
                      (Real(1) - poisson_j * poisson_j) / youngs_j);
}

// Normal elastic force magnitude, Table 1 row 1: |f_en| = (4/3) E* √R* δ_n^{3/2}   [N].
template <class Real>
Real hertz_force(Real effective_modulus, Real effective_radius, Real overlap) {
    using std::sqrt;
    return Real(4) / Real(3) * effective_modulus * sqrt(effective_radius * overlap) * overlap;
}

// The overlap at which Table 1 row 1 carries a normal force F, its inverse:
// δ_n = (F / ((4/3) E* √R*))^{2/3}   [m] (a sphere at rest under a static load).
template <class Real>
Real hertz_overlap(Real effective_modulus, Real effective_radius, Real normal_force) {
    using std::pow;
    using std::sqrt;
    return pow(normal_force / (Real(4) / Real(3) * effective_modulus * sqrt(effective_radius)), Real(2) / Real(3));
}

// Hertz potential, the integral of hertz_force over δ: U = (8/15) E* √R* δ^{5/2}   [J].
template <class Real>
Real hertz_potential(Real effective_modulus, Real effective_radius, Real overlap) {
    using std::sqrt;
    return Real(8) / Real(15) * effective_modulus * sqrt(effective_radius * overlap) * overlap *
           overlap;
}

// Normal damping coefficient, Table 1 row 2: η_n = c_n (6 m_ij E* √(R* δ_n))^{1/2}   [kg/s],
// so that f_dn,i = η_n v_n (v_n the normal part of v_ij): it opposes approach and separation.
// With this damping the coefficient of restitution is e = exp(-π b/√(1-b²)), b = c_n √0.9
// (core/README.md, contact law), independent of speed, size and material.
template <class Real>
Real normal_damping_coefficient(Real normal_damping, Real effective_mass, Real effective_modulus,
                                Real effective_radius, Real overlap) {
    using std::sqrt;
    return normal_damping *
           sqrt(Real(6) * effective_mass * effective_modulus * sqrt(effective_radius * overlap));
}

// The dashpots' impulse over a step, as a factor on the force evaluated at its middle [-].
// Both Table 1 dashpots grow as δ_n^{1/4} (rows 2 and 4), whose time derivatives are unbounded
// where a contact begins and ends. A force evaluated at r^{n+1} acts over the step's window
// [t - h, t + h], h = dt/2 (the two half kicks); the midpoint value 2h f(t) misses the integral
// of f over the window by an amount that near a touch point is of the order of the impulse
// itself, and depends on where in the step the touch falls: the damped restitution then
// converges at first order, irregularly (0.08 to 1.1 % off e(c_n) at t_c/50). Near a touch
// point the overlap is linear in time, δ_n = w |t - t_0| with w = |v_n|, so with s = δ_n/(w h)
// (the time from or to the touch point in half steps) the window's impulse of A δ_n^{1/4} is
// (4/5) A w^{1/4} h^{5/4} [(s + 1)^{5/4} - (s - 1)^{5/4}], and the factor on the midpoint's
// 2h A δ_n^{1/4} is, with q = 1/s = w h/δ_n:
//   within the contact:  φ = (2/5) [(1 + q)^{5/4} - (1 - q)^{5/4}] / q
//                          = 1 - q²/32 - 77 q⁴/10240 - 0.0031891 q⁶ - ...
//     (binomial series; the terms left out are below 2e-5 at q = 1/2 and fall as q⁸);
//   at the edges, where the window must also carry the impulse between the touch point and the
//   neighbouring window, which no evaluation sees:  φ = (2/5) (1 + q)^{5/4} / q.
// The edges are the first evaluation of a contact whose touch point lies within the last step
// (fresh, q > 1/2), and the last one before it separates: separating (v_n > 0) and the next
// drift, at about v^{n+1/2} + dt F^n/m = 2 v_pred - v^{n+1/2}, takes the overlap below zero.
// That last evaluation `claims` the edge. Where the prediction was wrong and the next evaluation
// still finds the contact, that evaluation (`claimed`) is an inner window, not a second edge, so
// part of the tail is applied twice: at most one window's impulse, at an overlap below dt |v_n|.
// No impulse there would leave a bed's flickering contacts undamped, and a second edge would
// damp them unevenly; with either a bed at rest creeps (tests/stress_extremes.sh).
// Elsewhere, where the linear model does not hold (q > 1/2 at a contact that is neither), the
// factor is 1. Every factor is positive, so a dashpot still only dissipates; away from the edges
// it is the midpoint rule's own correction, 1 - O(dt²), and with it the damped restitution
// converges at second order.
// `approach`, `predicted_approach`: v_ij·n (< 0 approaching) at the drift and at the predicted
// velocities [m/s]; `fresh`: the contact was not live at the previous evaluation.
template <class Real, class Mask>
struct DashpotStep {
    Real factor;  // φ [-]
    Mask claims;  // this evaluation took the edge of the separation it predicted
};

template <class Real, class Mask>
DashpotStep<Real, Mask> dashpot_step(Real overlap, Real approach, Real predicted_approach, Real dt, const Mask& fresh,
                                     const Mask& claimed) {
    using std::sqrt;
    const Real speed = select(approach < Real(0), -approach, approach);
    const Real q = speed * (Real(0.5) * dt) / overlap;
    const Real q2 = q * q;
    // the series within its range (q <= 1/2); beyond it, where the overlap is not linear in time
    // since a touch point (a contact that has lasted, or goes on, while the linear model says it
    // touched or separates within half a step), the midpoint value
    const Real series = Real(1) - q2 * (Real(1) / Real(32) + q2 * (Real(77) / Real(10240) + q2 * Real(0.0031891)));
    Real factor = select(q2 <= Real(0.25), series, Real(1));
    const Mask last = approach > Real(0) && overlap <= dt * (Real(2) * predicted_approach - approach) && !claimed;
    const Mask edge = (fresh && q2 > Real(0.25)) || last;
    if (any(edge)) {
        const Real one_plus = Real(1) + q;
        factor = select(edge, Real(0.4) * one_plus * sqrt(sqrt(one_plus)) / q, factor);
    }
    // a zero overlap (distance and reach equal after rounding) has no dashpot to scale
    factor = select(q2 < Real(1e300), factor, Real(1));
    return {factor, last};
}

// Maximum tangential displacement, Table 1 footnote: δ_t,max = μ_s δ_n (2-ν)/(2(1-ν))   [m],
// as δ_t,max = λ δ_n with λ = μ_s (2-ν)/(2(1-ν)) the same for every contact of a kind [-].
template <class Real>
Real tangential_limit_ratio(Real sliding_friction, Real poisson) {
    return sliding_friction * (Real(2) - poisson) / (Real(2) * (Real(1) - poisson));
}
template <class Real>
Real max_tangential_displacement(Real sliding_friction, Real overlap, Real poisson) {
    return tangential_limit_ratio(sliding_friction, poisson) * overlap;
}

// Tangential elastic force magnitude, Table 1 row 3, as a function of ζ = δ_t/δ_t,max ∈ [0,1]:
// |f_et| = μ_s |f_en| (1 - (1 - ζ)^{3/2})   [N]; it points along δ̂_t (on i, see above).
template <class Real>
Real tangential_elastic_force(Real sliding_friction, Real normal_force, Real zeta) {
    using std::sqrt;
    const Real one_minus = Real(1) - zeta;
    return sliding_friction * normal_force * (Real(1) - one_minus * sqrt(one_minus));
}

// Energy held by the Table 1 tangential spring at fixed normal load, the integral of
// tangential_elastic_force over δ_t (core/README.md, energy consistency):
// U_t = μ_s |f_en| δ_t,max [ζ - (2/5)(1 - (1-ζ)^{5/2})]   [J], ζ ∈ [0,1].
// Beyond ζ = 1 the force is the constant Coulomb value, so U_t continues linearly; the
// continuation is used only to book the return map's slip dissipation.
// The form taking root_one_minus = √(1 - ζ), for a caller that has it at hand (the force kernel
// shares the spring's and the damping's): the same operations, so the same bits.
template <class Real>
Real tangential_elastic_energy(Real sliding_friction, Real normal_force, Real max_displacement, Real zeta,
                               Real root_one_minus) {
    const Real scale = sliding_friction * normal_force * max_displacement;
    const Real one_minus = Real(1) - zeta;
    return select(zeta >= Real(1), scale * (zeta - Real(2) / Real(5)),
                  scale * (zeta - Real(2) / Real(5) * (Real(1) - one_minus * one_minus * root_one_minus)));
}
template <class Real>
Real tangential_elastic_energy(Real sliding_friction, Real normal_force, Real max_displacement,
                               Real zeta) {
    using std::sqrt;
    return tangential_elastic_energy(sliding_friction, normal_force, max_displacement, zeta, sqrt(Real(1) - zeta));
}

// Tangential damping coefficient, Table 1 row 4:
// η_t = c_t (6 μ_s m_ij |f_en| √(1 - ζ) / δ_t,max)^{1/2}   [kg/s]; f_dt,i = η_t v_t. Takes
// 1/δ_t,max, which the force kernel has at hand (it divides once per contact, not three times).
template <class Real>
Real tangential_damping_coefficient(Real tangential_damping, Real sliding_friction,
                                    Real effective_mass, Real normal_force, Real zeta,
                                    Real inverse_max_displacement) {
    using std::sqrt;
    return tangential_damping * sqrt(Real(6) * sliding_friction * effective_mass * normal_force *
                                     sqrt(Real(1) - zeta) * inverse_max_displacement);
}

// Coulomb sliding force magnitude, Table 1 row 5: |f_t| = μ_s |f_en|   [N]; replaces
// f_et + f_dt while δ_t ≥ δ_t,max.
template <class Real>
Real coulomb_force(Real sliding_friction, Real normal_force) {
    return sliding_friction * normal_force;
}

// Slip dissipated by the return map in one step (core/README.md, energy consistency): with the trial displacement
// |δ_t*| beyond δ_t,max, U_t(δ_t*) - U_t(δ_t,max δ̂_t*) = μ_s |f_en| (|δ_t*| - δ_t,max) ≥ 0   [J].
template <class Real>
Real slip_dissipation(Real sliding_friction, Real normal_force, Real trial_displacement,
                      Real max_displacement) {
    return sliding_friction * normal_force * (trial_displacement - max_displacement);
}

// Rolling-friction torque on i, Table 1 row 7 with μ_r a length (core/README.md, contact law): |T_r| ≤ μ_r |f_en|
// [N m], on j the opposite. A constant torque -μ_r |f_en| ω̂_ij chatters at ω_ij = 0 and has no
// static resistance, so a sphere on a slope flatter than atan(μ_r/R) creeps. This is the
// set-valued (Coulomb-like) form of the same law, T_r ∈ -μ_r |f_en| Sign(ω_ij), solved
// implicitly over one step, the standard time-stepping treatment of dry friction (Moreau 1988;
// Acary & Brogliato 2008, ch. 10). All changes of ω_ij below are over one full step (the two
// half kicks that apply this step's torques):
//   a = ω_ij^{n+1/2}                             relative spin before the step [rad/s]
//   b = dt (T_i/I_i - T_j/I_j)                   change from every other torque [rad/s]
//   c = dt T_r s,  s = n_i/I_i + n_j/I_j         change from this torque [rad/s]
// (n the particle's number of rolling contacts; a wall has none and no 1/I. Splitting by n keeps
// several contacts of one particle from stopping it n times over.) The torque aims at c = -(a+b),
// which leaves the contact at rest at the end of the step, within the limit |c| ≤ μ_r |f_en| dt s.
// Its booked power T_r·ω_ij^{n+1}, with ω_ij^{n+1} = a + (b + c)/2, must not be positive
// (core/README.md, contact law: rolling dissipation is never negative); that holds for c·(2a + b + c) ≤ 0, the ball
// |c + m| ≤ |m| with m = a + b/2. When the other torques reverse the spin within the step
// (a·(a+b) < 0) the target lies outside that ball and c is its nearest point of the ball,
// -m - |m| b̂; scaling towards 0 to meet the limit stays inside it (the ball contains 0).
// With one rolling contact per particle the sign is exact; with several it holds for each
// contact's own share, and the energy alarm watches the sum. The torque alone never reverses
// a + b: |c| ≤ |a + b| along -(a+b), or it is the ball's point nearest that target.
template <class Real>
Vector3<Real> rolling_torque(Real rolling_friction, Real normal_force, const Vector3<Real>& spin,
                             const Vector3<Real>& other_change, Real share_inverse_inertia, Real dt) {
    using std::sqrt;
    const Vector3<Real> free_spin = spin + other_change;  // a + b
    // target c: -(a+b), or the ball's point nearest it when the others reverse the spin
    Vector3<Real> change = -free_spin;
    const auto reversed = dot(spin, free_spin) < Real(0);
    if (any(reversed)) {
        const Vector3<Real> centre = spin + Real(0.5) * other_change;  // m
        const Real other = sqrt(dot(other_change, other_change));
        change = select(reversed, -centre - (sqrt(dot(centre, centre)) / other) * other_change, change);
    }
    const Real limit = rolling_friction * normal_force * dt * share_inverse_inertia;
    const Real size2 = dot(change, change);
    const auto capped = size2 > limit * limit;
    if (any(capped)) change = select(capped, (limit / sqrt(size2)) * change, change);
    return (Real(1) / (dt * share_inverse_inertia)) * change;
}

// Restitution of the Table 1 normal law (no attraction clipping), core/README.md, contact law:
// e = exp(-π b / √(1 - b²)), b = c_n √0.9; valid for b < 1.
template <class Real>
Real restitution_from_damping(Real normal_damping) {
    using std::exp;
    using std::sqrt;
    const Real b = normal_damping * sqrt(Real(0.9));
    return exp(-Real(M_PI) * b / sqrt(Real(1) - b * b));
}

}  // namespace cascade::law
