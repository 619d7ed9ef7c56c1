// Contact storage: per candidate pair, the named history of the Table 1 law and the terms the
// last force evaluation applied (kept so that the ledger books exactly the forces that acted).
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace cascade {

enum ContactKind : int { particle_particle = 0, particle_wall = 1 };

struct ContactHistory {
    Vec3 tangential_displacement = Vec3::Zero();  // δ_t [m], kept in the current tangent plane
    Energy elastic_normal_booked = 0;  // normal elastic stock booked for this contact [J]
    double elastic_tangential = 0;     // U_t of the last evaluation [J] (model.md §6)
    bool active = false;               // overlapping at the last evaluation
    bool sliding = false;              // at the Coulomb limit at the last evaluation
};

// The forces and torque a contact applied to particle i at the last evaluation. The partner
// receives the opposite force; torques follow from the lever arms (Table 1).
struct ContactTerms {
    Vec3 normal = Vec3::Zero();              // n, from i towards the partner
    double arm_i = 0;                        // |R_ij| [m]: R_ij = arm_i n
    double arm_j = 0;                        // |R_ji| [m]: R_ji = -arm_j n (0 for a wall)
    double normal_elastic = 0;               // |f_en| [N]; f_en,i = -|f_en| n
    Vec3 normal_damping = Vec3::Zero();      // f_dn,i [N]
    Vec3 tangential_spring = Vec3::Zero();   // f_et,i, or the Coulomb force f_t,i while sliding [N]
    Vec3 tangential_damping = Vec3::Zero();  // f_dt,i [N]
    Vec3 rolling_torque = Vec3::Zero();      // T_r on i [N m]; -T_r on a particle partner
    // For the attribution of dissipation (DissipationAttribution, ledger.hpp): what the last
    // evaluation's return map removed at this contact, and the elastic energy it gave up when
    // it ended in that evaluation (the contact's terms are then zero but for normal and arm_i,
    // which say where it was) [J].
    double slip_dissipation = 0;
    double released_energy = 0;
};

// The summed force of one contact on particle i at the last evaluation [N]: f_en + f_dn + f_t
// + f_dt (Table 1; f_en,i = -|f_en| n). The partner receives the opposite.
inline Vec3 contact_force_on_i(const ContactTerms& t) {
    return -t.normal_elastic * t.normal + t.normal_damping + t.tangential_spring + t.tangential_damping;
}

// Candidate contacts in compressed rows: for particle i, entries first[i] .. first[i+1]-1,
// partners sorted ascending (particles j > i, or wall indices).
struct ContactList {
    std::vector<std::uint32_t> first{0};
    std::vector<std::uint32_t> partner;
    std::vector<ContactHistory> history;
    std::vector<ContactTerms> terms;
    // Periodic runs only (empty otherwise): the translation [m] added to the partner's position
    // to reach its nearest image, fixed at the last rebuild (core/periodic.hpp).
    std::vector<Vec3> image;

    std::size_t size() const { return partner.size(); }
};

}  // namespace cascade
