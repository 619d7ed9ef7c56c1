#include "core/integration.hpp"

#include "core/bookkeeping.hpp"
#include "core/compensated_sum.hpp"
#include "core/gas_coupling.hpp"
#include "core/integration_avx2.hpp"

namespace cascade {

namespace {
// value += increment + residual, with the rounding error of the sum left in residual
// (TwoSum: exact for any magnitudes in IEEE arithmetic without contraction).
inline void compensated_add(Vec3& value, Vec3& residual, const Vec3& increment) {
    for (int k = 0; k < 3; ++k) {
        const double a = value[k];
        const double b = increment[k] + residual[k];
        const double sum = a + b;
        const double b_virtual = sum - a;
        const double a_virtual = sum - b_virtual;
        residual[k] = (a - a_virtual) + (b - b_virtual);
        value[k] = sum;
    }
}

// a·b as (a_x b_x + a_y b_y) + a_z b_z
inline double dot3(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }

inline void write_kinematics(SphereKinematics& s, const Vec3& v, const Vec3& w) {
    s.vx = v.x();
    s.vy = v.y();
    s.vz = v.z();
    s.wx = w.x();
    s.wy = w.y();
    s.wz = w.z();
}

inline void reset_loads(SphereRecords& r, std::size_t i, double mass, const Vec3& gravity) {
    r.force[i] = {mass * gravity.x(), mass * gravity.y(), mass * gravity.z(), 0};
    r.torque[i] = {0, 0, 0, 0};
    r.rolling_torque[i] = {0, 0, 0, 0};
    r.live_contacts[i] = 0;
}

inline void write_constants(const Particles& p, SphereRecords& r, std::size_t i) {
    SphereKinematics& s = r.kinematics[i];
    s.mass = p.mass[i];
    s.inverse_inertia = p.inverse_inertia[i];
    s.radius = p.radius[i];
    s.inverse_radius = 1.0 / p.radius[i];
}
}  // namespace

bool first_half_kick_and_drift(Particles& p, SphereRecords& r, std::vector<Wall>& walls, const KickSettings& k,
                               const Vec3* reference, double limit2, SphereForceWork& booked) {
    for (Wall& w : walls) w.point += k.dt * w.velocity;
    if (k.vectorised) return avx2::first_half_kick_and_drift(p, r, k, reference, limit2, booked);
    const std::size_t n = p.size();
    const double dt = k.dt;
    const Vec3& gravity = k.gravity;
    const FluidForces* fluid = k.fluid;
    CompensatedSum gravity_power, drag_power, pressure_power;
    const bool gravity_acts = gravity != Vec3::Zero();  // a term that is zero is not evaluated
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i) {
        SphereKinematics& s = r.kinematics[i];
        if constexpr (ledger_bookkeeping) {
            const Vec3 full_step = p.velocity[i] + p.velocity_residual[i];  // v^n
            if (gravity_acts) gravity_power += p.mass[i] * dot3(gravity, full_step);
            if (fluid) {
                drag_power += dot3(fluid->drag[i], full_step);
                pressure_power += dot3(fluid->pressure_gradient[i], full_step);
            }
        }
        compensated_add(p.velocity[i], p.velocity_residual[i], Vec3(s.kx, s.ky, s.kz));
        compensated_add(p.angular_velocity[i], p.angular_velocity_residual[i], Vec3(s.qx, s.qy, s.qz));
        p.position[i] += dt * p.velocity[i];
        if (reference) {
            const Vec3 d = p.position[i] - reference[i];
            moved |= dot3(d, d) > limit2;
        }
        write_kinematics(s, p.velocity[i], p.angular_velocity[i]);
        r.position[i] = {p.position[i].x(), p.position[i].y(), p.position[i].z(), p.radius[i]};
        reset_loads(r, i, p.mass[i], gravity);
    }
    booked.gravity = dt * gravity_power.value();
    booked.drag = dt * drag_power.value();
    booked.pressure_gradient = dt * pressure_power.value();
    return moved;
}

void finish_evaluation(Particles& p, SphereRecords& r, const KickSettings& k, bool kick, KickGuards& guards) {
    guards.non_finite = guards.outside = guards.too_fast = -1;
    if (k.vectorised) return avx2::finish_evaluation(p, r, k, kick, guards);
    const double h = 0.5 * k.dt, dt2 = k.dt * k.dt;
    const FluidForces* fluid = k.fluid;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const SphereLoad& f = r.force[i];
        const SphereLoad& t = r.torque[i];
        const SphereLoad& rolling = r.rolling_torque[i];
        Vec3 force(f.x, f.y, f.z);
        if (fluid) force += fluid->drag[i] + fluid->pressure_gradient[i];
        p.force[i] = force;
        p.torque[i] = Vec3(t.x + rolling.x, t.y + rolling.y, t.z + rolling.z);
        const Vec3 kick_v = (h * p.inverse_mass[i]) * p.force[i];
        const Vec3 kick_w = (h * p.inverse_inertia[i]) * p.torque[i];
        SphereKinematics& s = r.kinematics[i];
        s.kx = kick_v.x();
        s.ky = kick_v.y();
        s.kz = kick_v.z();
        s.qx = kick_w.x();
        s.qy = kick_w.y();
        s.qz = kick_w.z();
        if (!kick) continue;
        compensated_add(p.velocity[i], p.velocity_residual[i], kick_v);
        compensated_add(p.angular_velocity[i], p.angular_velocity_residual[i], kick_w);
        const Vec3& x = p.position[i];
        const Vec3& v = p.velocity[i];
        if (guards.non_finite < 0 && !(x.allFinite() && v.allFinite() && p.angular_velocity[i].allFinite()))
            guards.non_finite = static_cast<long>(i);
        if (guards.outside < 0 && ((x.array() < guards.low.array()).any() || (x.array() > guards.high.array()).any()))
            guards.outside = static_cast<long>(i);
        // more than half its radius in one step, squared (no square root per sphere)
        if (guards.too_fast < 0 && dot3(v, v) * dt2 > 0.25 * p.radius[i] * p.radius[i])
            guards.too_fast = static_cast<long>(i);
    }
}

void write_records(const Particles& p, SphereRecords& r, double dt, const Vec3& gravity) {
    const std::size_t n = p.size();
    r.resize(n);
    const double h = 0.5 * dt;
    for (std::size_t i = 0; i < n; ++i) {
        write_constants(p, r, i);
        SphereKinematics& s = r.kinematics[i];
        write_kinematics(s, p.velocity[i], p.angular_velocity[i]);
        const Vec3 kick_v = (h * p.inverse_mass[i]) * p.force[i];
        const Vec3 kick_w = (h * p.inverse_inertia[i]) * p.torque[i];
        s.kx = kick_v.x();
        s.ky = kick_v.y();
        s.kz = kick_v.z();
        s.qx = kick_w.x();
        s.qy = kick_w.y();
        s.qz = kick_w.z();
        r.position[i] = {p.position[i].x(), p.position[i].y(), p.position[i].z(), p.radius[i]};
        reset_loads(r, i, p.mass[i], gravity);
    }
}

void write_positions(const Particles& p, SphereRecords& r) {
    for (std::size_t i = 0; i < p.size(); ++i)
        r.position[i] = {p.position[i].x(), p.position[i].y(), p.position[i].z(), p.radius[i]};
}

}  // namespace cascade
