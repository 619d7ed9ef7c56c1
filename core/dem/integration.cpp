#include "core/dem/integration.hpp"

#include "core/ledger/bookkeeping.hpp"
#include "core/compensated_sum.hpp"
#include "core/gas/gas_coupling.hpp"
#include "core/dem/integration_avx2.hpp"
#include "core/vector3.hpp"

namespace cascade {

namespace {
using V = Vector3<double>;

// value += increment + residual, with the rounding error of the sum left in residual (two_sum,
// core/compensated_sum.hpp).
inline void compensated_add(double& value, double& residual, double increment) {
    two_sum(value, increment + residual, value, residual);
}
inline void compensated_add(double* value, double* residual, const V& increment) {
    compensated_add(value[0], residual[0], increment.x);
    compensated_add(value[1], residual[1], increment.y);
    compensated_add(value[2], residual[2], increment.z);
}

inline V vector(const double* x) { return {x[0], x[1], x[2]}; }
inline V vector(const Vec3& x) { return {x.x(), x.y(), x.z()}; }
inline void put(double* to, const V& v) {
    to[0] = v.x;
    to[1] = v.y;
    to[2] = v.z;
}
inline bool finite(const V& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline void reset_loads(SphereRecords& r, std::size_t i, const Vec3& gravity) {
    const double m = r.kinematics[i].mass;
    r.force[i] = {m * gravity.x(), m * gravity.y(), m * gravity.z(), 0};
    r.torque[i] = {0, 0, 0, 0};
    r.rolling_torque[i] = {0, 0, 0, 0};
}
}  // namespace

void drift_walls(std::vector<Wall>& walls, double dt) {
    for (Wall& w : walls) w.point += dt * w.velocity;
}

void first_half_kick_and_drift(SphereRecords& r, const KickSettings& k, std::size_t begin, std::size_t end,
                               const Vec3* reference, double limit2, KickSums& sums) {
    if (k.vectorised) return avx2::first_half_kick_and_drift(r, k, begin, end, reference, limit2, sums);
    const double dt = k.dt;
    const V gravity = vector(k.gravity);
    const FluidForces* fluid = k.fluid;
    const bool gravity_acts = k.gravity != Vec3::Zero();  // a term that is zero is not evaluated
    for (std::size_t i = begin; i < end; ++i) {
        SphereKinematics& s = r.kinematics[i];
        SphereResiduals& e = r.residuals[i];
        SpherePosition& x = r.position[i];
        if constexpr (ledger_bookkeeping) {
            const V full_step = vector(&s.vx) + vector(&e.vx);  // v^n
            SphereFullStep& f = r.full_step[i];
            put(&f.vx, full_step);
            put(&f.wx, vector(&s.wx) + vector(&e.wx));
            if (gravity_acts) sums.gravity += s.mass * dot(gravity, full_step);
            if (fluid) {
                sums.drag += dot(vector(fluid->drag[i]), full_step);
                sums.pressure_gradient += dot(vector(fluid->pressure_gradient[i]), full_step);
            }
        }
        compensated_add(&s.vx, &e.vx, vector(&s.kx));
        compensated_add(&s.wx, &e.wx, vector(&s.qx));
        const V position = vector(&x.x) + dt * vector(&s.vx);
        put(&x.x, position);
        if (reference) {
            const V d = position - vector(reference[i]);
            sums.moved |= dot(d, d) > limit2;
        }
        reset_loads(r, i, k.gravity);
    }
}

void finish_evaluation(SphereRecords& r, const KickSettings& k, bool kick, std::size_t begin, std::size_t end,
                       KickGuards& guards, NextDrift* next) {
    if (k.vectorised) return avx2::finish_evaluation(r, k, kick, begin, end, guards, next);
    const double h = 0.5 * k.dt, dt2 = k.dt * k.dt;
    const FluidForces* fluid = k.fluid;
    const V low = vector(guards.low), high = vector(guards.high);
    for (std::size_t i = begin; i < end; ++i) {
        const SphereLoad& f = r.force[i];
        const SphereLoad& t = r.torque[i];
        const SphereLoad& rolling = r.rolling_torque[i];
        V force = vector(&f.x);
        if (fluid) force = force + (vector(fluid->drag[i]) + vector(fluid->pressure_gradient[i]));
        const V torque = vector(&t.x) + vector(&rolling.x);
        put(&r.total_force[i].x, force);
        put(&r.total_torque[i].x, torque);
        SphereKinematics& s = r.kinematics[i];
        SphereResiduals& e = r.residuals[i];
        const V kick_v = (h * e.inverse_mass) * force;
        const V kick_w = (h * s.inverse_inertia) * torque;
        put(&s.kx, kick_v);
        put(&s.qx, kick_w);
        if (!kick) continue;
        compensated_add(&s.vx, &e.vx, kick_v);
        compensated_add(&s.wx, &e.wx, kick_w);
        const SpherePosition& p = r.position[i];
        const V x = vector(&p.x), v = vector(&s.vx), w = vector(&s.wx);
        if (guards.non_finite < 0 && !(finite(x) && finite(v) && finite(w))) guards.non_finite = static_cast<long>(i);
        if (guards.outside < 0 && (x.x < low.x || x.y < low.y || x.z < low.z || x.x > high.x || x.y > high.y ||
                                   x.z > high.z))
            guards.outside = static_cast<long>(i);
        // more than half its radius in one step, squared (no square root per sphere)
        if (guards.too_fast < 0 && dot(v, v) * dt2 > 0.25 * p.radius * p.radius)
            guards.too_fast = static_cast<long>(i);
        if (next && next->reference) {
            // the next first half kick's velocity and drift, as it will compute them
            double velocity[3] = {v.x, v.y, v.z}, residual[3] = {e.vx, e.vy, e.vz};
            compensated_add(velocity, residual, kick_v);
            const V d = (x + k.dt * vector(velocity)) - vector(next->reference[i]);
            next->moved |= dot(d, d) > next->limit2;
        }
    }
}

void write_records(const Particles& p, SphereRecords& r, double dt, const Vec3& gravity) {
    const std::size_t n = p.size();
    r.resize(n);
    const double h = 0.5 * dt;
    for (std::size_t i = 0; i < n; ++i) {
        SphereKinematics& s = r.kinematics[i];
        SphereResiduals& e = r.residuals[i];
        const Vec3 kick_v = (h * p.inverse_mass[i]) * p.force[i];
        const Vec3 kick_w = (h * p.inverse_inertia[i]) * p.torque[i];
        r.position[i] = {p.position[i].x(), p.position[i].y(), p.position[i].z(), p.radius[i]};
        s = {p.velocity[i].x(),         p.velocity[i].y(),         p.velocity[i].z(),         p.mass[i],
             p.angular_velocity[i].x(), p.angular_velocity[i].y(), p.angular_velocity[i].z(), p.inverse_inertia[i],
             kick_v.x(),                kick_v.y(),                kick_v.z(),                p.radius[i],
             kick_w.x(),                kick_w.y(),                kick_w.z(),                1.0 / p.radius[i]};
        e = {p.velocity_residual[i].x(),         p.velocity_residual[i].y(),
             p.velocity_residual[i].z(),         p.inverse_mass[i],
             p.angular_velocity_residual[i].x(), p.angular_velocity_residual[i].y(),
             p.angular_velocity_residual[i].z(), 0};
        const Vec3 v = p.velocity[i] + p.velocity_residual[i], w = p.angular_velocity[i] + p.angular_velocity_residual[i];
        r.full_step[i] = {v.x(), v.y(), v.z(), 0, w.x(), w.y(), w.z(), 0};
        r.total_force[i] = {p.force[i].x(), p.force[i].y(), p.force[i].z(), 0};
        r.total_torque[i] = {p.torque[i].x(), p.torque[i].y(), p.torque[i].z(), 0};
        reset_loads(r, i, gravity);
    }
}

SphereState read_record(const SphereRecords& r, std::size_t i) {
    const SphereKinematics& s = r.kinematics[i];
    return {Vec3(r.position[i].x, r.position[i].y, r.position[i].z),
            Vec3(s.vx, s.vy, s.vz),
            Vec3(s.wx, s.wy, s.wz),
            Vec3(r.total_force[i].x, r.total_force[i].y, r.total_force[i].z),
            Vec3(r.total_torque[i].x, r.total_torque[i].y, r.total_torque[i].z),
            s.mass};
}

void read_records(const SphereRecords& r, Particles& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const SphereState state = read_record(r, i);
        const SphereResiduals& e = r.residuals[i];
        p.position[i] = state.position;
        p.velocity[i] = state.velocity;
        p.angular_velocity[i] = state.angular_velocity;
        p.velocity_residual[i] = Vec3(e.vx, e.vy, e.vz);
        p.angular_velocity_residual[i] = Vec3(e.wx, e.wy, e.wz);
        p.force[i] = state.force;
        p.torque[i] = state.torque;
    }
}

}  // namespace cascade
