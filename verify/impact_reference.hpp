// Independent reference for a central impact with the Table 1 normal law: the ODE
//   m* δ'' = -(4/3) E* √R* δ^{3/2} - c_n (6 m* E* √(R* δ))^{1/2} δ',   δ(0) = 0, δ'(0) = v,
// solved with GSL's Runge-Kutta-Prince-Dormand (8,9) at relative tolerance 1e-12, the contact's
// end (δ back to 0) and the peak (δ' = 0) located by bisection of the integration interval.
// It shares no code with the DEM step: only the equation.
#pragma once

namespace cascade::verify {

struct ImpactReference {
    double restitution;    // -δ'(end)/v
    double contact_time;   // [s]
    double max_overlap;    // [m]
    double max_force;      // largest elastic + damping normal force [N]
};

ImpactReference solve_normal_impact(double effective_mass, double effective_radius,
                                    double effective_modulus, double normal_damping, double speed);

}  // namespace cascade::verify
