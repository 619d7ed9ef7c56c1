// The kicks of core/integration.cpp on AVX2: one sphere's x, y and z in the first three lanes of
// a vector (the fourth is zero), the same IEEE operations lane by lane as the scalar code, so
// that both give the same bits. This file alone (with the contact kernel) is compiled with
// -mavx2; the integration stage calls it only where the CPU has AVX2.
#include "core/integration_avx2.hpp"

#include <immintrin.h>

#ifndef __AVX2__
#error "the AVX2 kernels are compiled with -mavx2 (CMakeLists.txt)"
#endif

#include "core/bookkeeping.hpp"
#include "core/compensated_sum.hpp"
#include "core/gas_coupling.hpp"

namespace cascade::avx2 {
namespace {

// x, y, z of a Vec3 and a zero.
__m256d load3(const Vec3& v) {
    const double* p = v.data();
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_load_sd(p + 2), 1);
}
void store3(Vec3& v, __m256d x) {
    double* p = v.data();
    _mm_storeu_pd(p, _mm256_castpd256_pd128(x));
    _mm_store_sd(p + 2, _mm256_extractf128_pd(x, 1));
}

// value += increment + residual, the rounding error left in residual (TwoSum, integration.cpp).
void compensated_add(__m256d& value, __m256d& residual, __m256d increment) {
    const __m256d a = value;
    const __m256d b = _mm256_add_pd(increment, residual);
    const __m256d sum = _mm256_add_pd(a, b);
    const __m256d b_virtual = _mm256_sub_pd(sum, a);
    const __m256d a_virtual = _mm256_sub_pd(sum, b_virtual);
    residual = _mm256_add_pd(_mm256_sub_pd(a, a_virtual), _mm256_sub_pd(b, b_virtual));
    value = sum;
}

// (a_x b_x + a_y b_y) + a_z b_z, as the scalar code sums it
double dot3(__m256d a, __m256d b) {
    const __m256d p = _mm256_mul_pd(a, b);
    const __m128d low = _mm256_castpd256_pd128(p);
    const __m128d xy = _mm_add_sd(low, _mm_unpackhi_pd(low, low));
    return _mm_cvtsd_f64(_mm_add_sd(xy, _mm256_extractf128_pd(p, 1)));
}

// lanes 0-2 of `v`, lane 3 of `keep`
__m256d with_fourth(__m256d v, __m256d keep) { return _mm256_blend_pd(v, keep, 0x8); }

}  // namespace

bool first_half_kick_and_drift(Particles& p, SphereRecords& r, const KickSettings& k, const Vec3* reference,
                               double limit2, SphereForceWork& booked) {
    const std::size_t n = p.size();
    const __m256d dt = _mm256_set1_pd(k.dt);
    const __m256d gravity = load3(k.gravity);
    const FluidForces* fluid = k.fluid;
    CompensatedSum gravity_power, drag_power, pressure_power;
    const bool gravity_acts = k.gravity != Vec3::Zero();
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i) {
        SphereKinematics& s = r.kinematics[i];
        __m256d v = load3(p.velocity[i]), v_residual = load3(p.velocity_residual[i]);
        __m256d w = load3(p.angular_velocity[i]), w_residual = load3(p.angular_velocity_residual[i]);
        if constexpr (ledger_bookkeeping) {
            const __m256d full_step = _mm256_add_pd(v, v_residual);  // v^n
            if (gravity_acts) gravity_power += p.mass[i] * dot3(gravity, full_step);
            if (fluid) {
                drag_power += dot3(load3(fluid->drag[i]), full_step);
                pressure_power += dot3(load3(fluid->pressure_gradient[i]), full_step);
            }
        }
        const __m256d kick = _mm256_load_pd(&s.kx), spin_kick = _mm256_load_pd(&s.qx);
        // the records hold R and 1/R in the kicks' fourth lanes: kick with x, y, z only
        compensated_add(v, v_residual, _mm256_blend_pd(kick, _mm256_setzero_pd(), 0x8));
        compensated_add(w, w_residual, _mm256_blend_pd(spin_kick, _mm256_setzero_pd(), 0x8));
        const __m256d x = _mm256_add_pd(load3(p.position[i]), _mm256_mul_pd(dt, v));
        store3(p.velocity[i], v);
        store3(p.velocity_residual[i], v_residual);
        store3(p.angular_velocity[i], w);
        store3(p.angular_velocity_residual[i], w_residual);
        store3(p.position[i], x);
        if (reference) {
            const __m256d d = _mm256_sub_pd(x, load3(reference[i]));
            moved |= dot3(d, d) > limit2;
        }
        // drift velocity and spin beside m and 1/I, the position beside R
        _mm256_store_pd(&s.vx, with_fourth(v, _mm256_load_pd(&s.vx)));
        _mm256_store_pd(&s.wx, with_fourth(w, _mm256_load_pd(&s.wx)));
        _mm256_store_pd(&r.position[i].x, with_fourth(x, _mm256_broadcast_sd(&p.radius[i])));
        _mm256_store_pd(&r.force[i].x, _mm256_mul_pd(_mm256_broadcast_sd(&p.mass[i]), gravity));
        _mm256_store_pd(&r.torque[i].x, _mm256_setzero_pd());
        _mm256_store_pd(&r.rolling_torque[i].x, _mm256_setzero_pd());
        r.live_contacts[i] = 0;
    }
    booked.gravity = k.dt * gravity_power.value();
    booked.drag = k.dt * drag_power.value();
    booked.pressure_gradient = k.dt * pressure_power.value();
    return moved;
}

void finish_evaluation(Particles& p, SphereRecords& r, const KickSettings& k, bool kick, KickGuards& guards) {
    const double h = 0.5 * k.dt, dt2 = k.dt * k.dt;
    const FluidForces* fluid = k.fluid;
    const __m256d zero = _mm256_setzero_pd();
    // the domain, with the padding lane always inside
    const __m256d low = with_fourth(load3(guards.low), _mm256_set1_pd(-HUGE_VAL));
    const __m256d high = with_fourth(load3(guards.high), _mm256_set1_pd(HUGE_VAL));
    for (std::size_t i = 0; i < p.size(); ++i) {
        __m256d force = _mm256_load_pd(&r.force[i].x);
        if (fluid) force = _mm256_add_pd(force, _mm256_add_pd(load3(fluid->drag[i]), load3(fluid->pressure_gradient[i])));
        const __m256d torque = _mm256_add_pd(_mm256_load_pd(&r.torque[i].x), _mm256_load_pd(&r.rolling_torque[i].x));
        store3(p.force[i], force);
        store3(p.torque[i], torque);
        const __m256d kick_v = _mm256_mul_pd(_mm256_set1_pd(h * p.inverse_mass[i]), force);
        const __m256d kick_w = _mm256_mul_pd(_mm256_set1_pd(h * p.inverse_inertia[i]), torque);
        SphereKinematics& s = r.kinematics[i];
        _mm256_store_pd(&s.kx, with_fourth(kick_v, _mm256_load_pd(&s.kx)));
        _mm256_store_pd(&s.qx, with_fourth(kick_w, _mm256_load_pd(&s.qx)));
        if (!kick) continue;
        __m256d v = load3(p.velocity[i]), v_residual = load3(p.velocity_residual[i]);
        __m256d w = load3(p.angular_velocity[i]), w_residual = load3(p.angular_velocity_residual[i]);
        compensated_add(v, v_residual, kick_v);
        compensated_add(w, w_residual, kick_w);
        store3(p.velocity[i], v);
        store3(p.velocity_residual[i], v_residual);
        store3(p.angular_velocity[i], w);
        store3(p.angular_velocity_residual[i], w_residual);
        const __m256d x = load3(p.position[i]);
        // finite: x - x is 0 for a finite x and NaN for an infinite or NaN one
        const __m256d differences = _mm256_or_pd(_mm256_or_pd(_mm256_sub_pd(x, x), _mm256_sub_pd(v, v)), _mm256_sub_pd(w, w));
        if (guards.non_finite < 0 && _mm256_movemask_pd(_mm256_cmp_pd(differences, zero, _CMP_NEQ_UQ)) != 0)
            guards.non_finite = static_cast<long>(i);
        if (guards.outside < 0 &&
            _mm256_movemask_pd(_mm256_or_pd(_mm256_cmp_pd(x, low, _CMP_LT_OQ), _mm256_cmp_pd(x, high, _CMP_GT_OQ))) != 0)
            guards.outside = static_cast<long>(i);
        if (guards.too_fast < 0 && dot3(v, v) * dt2 > 0.25 * p.radius[i] * p.radius[i])
            guards.too_fast = static_cast<long>(i);
    }
}

}  // namespace cascade::avx2
