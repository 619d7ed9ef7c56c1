#include "verify/impact_reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

namespace cascade::verify {
namespace {

struct Params {
    double m, r, e, c;
};

double force(const Params& p, double overlap, double rate) {
    const double d = std::max(overlap, 0.0);
    return 4.0 / 3.0 * p.e * std::sqrt(p.r * d) * d + p.c * std::sqrt(6 * p.m * p.e * std::sqrt(p.r * d)) * rate;
}

int rhs(double, const double y[], double f[], void* params) {
    const Params& p = *static_cast<const Params*>(params);
    f[0] = y[1];
    f[1] = -force(p, y[0], y[1]) / p.m;
    return GSL_SUCCESS;
}

// Advance (t, y) by dt with a fresh driver (restarting keeps the step control honest near the
// non-smooth δ = 0).
void advance(Params& p, double& t, double y[2], double dt) {
    gsl_odeiv2_system sys{rhs, nullptr, 2, &p};
    gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, dt * 1e-3, 1e-16, 1e-12);
    const double target = t + dt;
    const int status = gsl_odeiv2_driver_apply(d, &t, target, y);
    gsl_odeiv2_driver_free(d);
    if (status != GSL_SUCCESS) throw std::runtime_error("ODE reference: GSL integration failed");
}

}  // namespace

ImpactReference solve_normal_impact(double m, double r, double e, double c, double v) {
    Params p{m, r, e, c};
    const double overlap_scale = std::pow(15 * m * v * v / (16 * e * std::sqrt(r)), 0.4);
    const double chunk = 2.94328 * overlap_scale / v / 4000;
    double t = 0, y[2] = {0, v};
    ImpactReference out{};
    double prev_t = t, prev_y[2] = {y[0], y[1]};
    bool peak_found = false;
    for (int k = 0; k < 100000; ++k) {
        prev_t = t;
        prev_y[0] = y[0];
        prev_y[1] = y[1];
        advance(p, t, y, chunk);
        out.max_force = std::max(out.max_force, force(p, y[0], y[1]));
        if (!peak_found && y[1] <= 0) {  // bisect for δ' = 0
            double lo = 0, hi = chunk;
            for (int b = 0; b < 60; ++b) {
                const double mid = 0.5 * (lo + hi);
                double tt = prev_t, yy[2] = {prev_y[0], prev_y[1]};
                advance(p, tt, yy, mid);
                (yy[1] > 0 ? lo : hi) = mid;
                out.max_overlap = yy[0];
            }
            peak_found = true;
        }
        if (peak_found && y[0] <= 0) {  // bisect for δ = 0
            double lo = 0, hi = chunk, rate = y[1];
            for (int b = 0; b < 60; ++b) {
                const double mid = 0.5 * (lo + hi);
                double tt = prev_t, yy[2] = {prev_y[0], prev_y[1]};
                advance(p, tt, yy, mid);
                (yy[0] > 0 ? lo : hi) = mid;
                rate = yy[1];
            }
            out.contact_time = prev_t + 0.5 * (lo + hi);
            out.restitution = -rate / v;
            // the force maximum: refine over a fine scan around the sampled one is not needed at
            // 4000 samples per contact (relative error < 1e-6); keep the sampled value
            return out;
        }
    }
    throw std::runtime_error("ODE reference: the contact did not end");
}

}  // namespace cascade::verify
