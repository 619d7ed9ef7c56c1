#include "verify/oblique_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

namespace cascade::verify {
namespace {

// y = [δ, δ', v_x, ω_y, ξ]
constexpr int state_size = 5;
using State = std::array<double, state_size>;

struct Model {
    ObliqueImpactInput in;
    double inertia;       // 2/5 m R²
    double limit_ratio;   // δ_t,max/δ = μ_s (2-ν)/(2(1-ν))
    bool sliding = false;
    double sign = 1;      // s = sgn ξ while sliding

    double normal_force(double overlap) const {
        const double d = std::max(overlap, 0.0);
        return 4.0 / 3.0 * in.effective_modulus * std::sqrt(in.radius * d) * d;
    }
    double slip(const double* y) const { return y[2] - (in.radius - y[0]) * y[3]; }
    double tangential_force(const double* y) const {
        const double n = normal_force(y[0]);
        if (n <= 0) return 0;
        if (sliding) return -sign * in.sliding_friction * n;
        const double limit = limit_ratio * y[0];
        const double zeta = std::min(std::fabs(y[4]) / limit, 1.0);
        const double spring = in.sliding_friction * n * (1 - std::pow(1 - zeta, 1.5));
        const double eta = in.tangential_damping *
                           std::sqrt(6 * in.sliding_friction * in.mass * n * std::sqrt(1 - zeta) / limit);
        return -(y[4] > 0 ? 1.0 : (y[4] < 0 ? -1.0 : 0.0)) * spring - eta * slip(y);
    }
    void rhs(const double* y, double* f) const {
        const double d = std::max(y[0], 0.0);
        const double damping =
            in.normal_damping * std::sqrt(6 * in.mass * in.effective_modulus * std::sqrt(in.radius * d)) * y[1];
        const double ft = tangential_force(y);
        f[0] = y[1];
        f[1] = -(normal_force(y[0]) + damping) / in.mass;
        f[2] = ft / in.mass;
        f[3] = -(in.radius - y[0]) * ft / inertia;
        f[4] = sliding ? sign * limit_ratio * y[1] : slip(y);
    }
};

int gsl_rhs(double, const double y[], double f[], void* params) {
    static_cast<const Model*>(params)->rhs(y, f);
    return GSL_SUCCESS;
}

// Advance y by dt in the current mode with a fresh driver (restarting keeps the step control
// honest at the mode switches, where the right-hand side is not smooth).
State advance(Model& m, const State& y0, double dt) {
    if (dt <= 0) return y0;
    gsl_odeiv2_system sys{gsl_rhs, nullptr, state_size, &m};
    gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, dt * 1e-3, 1e-18, 1e-12);
    State y = y0;
    double t = 0;
    const int status = gsl_odeiv2_driver_apply(d, &t, dt, y.data());
    gsl_odeiv2_driver_free(d);
    if (status != GSL_SUCCESS) throw std::runtime_error("oblique ODE reference: GSL integration failed");
    return y;
}

// The first time in (0, dt] at which event(y) becomes true, by bisection (60 halvings).
double locate(Model& m, const State& y0, double dt, const std::function<bool(const State&)>& event) {
    double lo = 0, hi = dt;
    for (int b = 0; b < 60; ++b) {
        const double mid = 0.5 * (lo + hi);
        (event(advance(m, y0, mid)) ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace

ObliqueImpactReference solve_oblique_impact(const ObliqueImpactInput& in) {
    Model m{in, 0.4 * in.mass * in.radius * in.radius,
            in.sliding_friction * (2 - in.poisson_ratio) / (2 * (1 - in.poisson_ratio))};
    const double theta = in.angle_deg * M_PI / 180;
    const double vn = in.speed * std::cos(theta), vt = in.speed * std::sin(theta);
    State y = {0, vn, vt, 0, 0};
    // At onset δ_t,max grows at limit_ratio v_n: the contact slides from the start if the slip
    // outruns it.
    m.sliding = std::fabs(vt) >= m.limit_ratio * vn && in.sliding_friction > 0;
    m.sign = vt >= 0 ? 1 : -1;
    const double overlap_scale = std::pow(15 * in.mass * vn * vn / (16 * in.effective_modulus * std::sqrt(in.radius)), 0.4);
    const double chunk = 2.94328 * overlap_scale / vn / 4000;
    ObliqueImpactReference out{};
    double t = 0;
    auto ended = [](const State& s) { return s[1] < 0 && s[0] <= 0; };
    auto leaves_stick = [&m](const State& s) { return std::fabs(s[4]) >= m.limit_ratio * s[0] && s[0] > 0; };
    auto leaves_slide = [&m](const State& s) { return m.sign * m.slip(s.data()) < m.limit_ratio * s[1]; };
    for (int k = 0; k < 400000; ++k) {
        State next = advance(m, y, chunk);
        double step = chunk;
        // the earliest event in this chunk: a mode switch or the end of contact
        const bool switching = m.sliding ? leaves_slide(next) : (in.sliding_friction > 0 && leaves_stick(next));
        if (switching || ended(next)) {
            const double at_switch = switching ? locate(m, y, chunk, m.sliding ? std::function<bool(const State&)>(leaves_slide)
                                                                               : std::function<bool(const State&)>(leaves_stick))
                                               : chunk;
            const double at_end = ended(next) ? locate(m, y, chunk, ended) : chunk;
            if (at_end <= at_switch) {
                next = advance(m, y, at_end);
                out.contact_time = t + at_end;
                out.restitution_normal = -next[1] / vn;
                out.restitution_tangential = vt != 0 ? next[2] / vt : 0;
                out.rebound_angular_velocity = next[3];
                out.rebound_angle_deg = std::atan2(next[2] - in.radius * next[3], -next[1]) * 180 / M_PI;
                return out;
            }
            step = at_switch;
            next = advance(m, y, step);
            if (m.sliding) {
                m.sliding = false;  // back to sticking, the spring at the limit
                next[4] = m.sign * m.limit_ratio * next[0];
            } else {
                m.sliding = true;
                m.sign = next[4] >= 0 ? 1 : -1;
            }
            ++out.mode_switches;
        } else if (m.sliding) {
            next[4] = m.sign * m.limit_ratio * next[0];  // hold ξ on the limit exactly
        }
        y = next;
        t += step;
    }
    throw std::runtime_error("oblique ODE reference: the contact did not end");
}

}  // namespace cascade::verify
