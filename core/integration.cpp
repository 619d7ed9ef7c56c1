#include "core/integration.hpp"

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
}  // namespace

[[gnu::flatten]] void half_kick(Particles& p, double half_dt) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        compensated_add(p.velocity[i], p.velocity_residual[i],
                        (half_dt * p.inverse_mass[i]) * p.force[i]);
        compensated_add(p.angular_velocity[i], p.angular_velocity_residual[i],
                        (half_dt * p.inverse_inertia[i]) * p.torque[i]);
    }
}

void drift(Particles& p, std::vector<Wall>& walls, double dt) {
    for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += dt * p.velocity[i];
    for (Wall& w : walls) w.point += dt * w.velocity;
}

}  // namespace cascade
