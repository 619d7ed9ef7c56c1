// The force stage's law and rolling passes on four contacts at a time, for CPUs with AVX2
// (chosen at run time, core/dem/contact_forces.cpp). This file alone is compiled with -mavx2.
//
// The arithmetic is core/dem/contact_kernel.hpp's, instantiated with a batch of four doubles
// (core/batch_avx2.hpp): lane l of a batch is contact index + l, and each lane computes exactly
// the IEEE operations the scalar reference computes for that contact (no fused multiply-add, no
// reassociation: CMakeLists.txt), so the two give the same bits. What is particular to this file is moving data into and out of lanes:
//   - each sphere's SphereKinematics record (four 32-byte rows) is loaded for the four contacts
//     and transposed, so that one batch holds one quantity of four spheres (GROMACS's nbnxm
//     kernels load their cluster data the same way);
//   - the previous evaluation's terms are read as one vector per column where the four contacts
//     were live and consecutive then (the common case in a bed), else lane by lane;
//   - forces and torques are transposed back and added to the spheres' records lane after lane,
//     in the order of the contacts, which is the scalar reference's order of summation.
// Nothing here is declared outside the unnamed namespace but the two table accessors, and every
// template it instantiates has a batch type among its arguments, so no function compiled with
// AVX2 can stand in for a function of the rest of the program at link time (core/batch_avx2.hpp).
#include <cstring>

#include "core/batch_avx2.hpp"
#include "core/dem/contact_block.hpp"
#include "core/inlining.hpp"

namespace cascade {
namespace {

namespace stdx = std::experimental;
using lanes::Batch;
using lanes::Mask;
using lanes::raw;
using lanes::transpose;
using kernel::AppliedTerms;
using kernel::Sphere;
using kernel::SweepLanes;
using Vector = Vector3<Batch>;

// Four rows (x, y, z, w) from three batches and a value for the fourth components.
void rows_of(const Vector& v, __m256d rows[4], __m256d w = _mm256_setzero_pd()) {
    const __m256d t0 = _mm256_unpacklo_pd(raw(v.x), raw(v.y));  // x0 y0 x2 y2
    const __m256d t1 = _mm256_unpackhi_pd(raw(v.x), raw(v.y));  // x1 y1 x3 y3
    const __m256d t2 = _mm256_unpacklo_pd(raw(v.z), w);          // z0 w0 z2 w2
    const __m256d t3 = _mm256_unpackhi_pd(raw(v.z), w);          // z1 w1 z3 w3
    rows[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    rows[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    rows[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    rows[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

Sphere<Batch> load_spheres(const SphereKinematics* spheres, const std::uint32_t index[4]) {
    const double* r[4];
    for (int l = 0; l < 4; ++l) r[l] = &spheres[index[l]].vx;
    Sphere<Batch> s;
    Batch unused;
    transpose(_mm256_load_pd(r[0]), _mm256_load_pd(r[1]), _mm256_load_pd(r[2]), _mm256_load_pd(r[3]), s.velocity.x,
              s.velocity.y, s.velocity.z, s.mass);
    transpose(_mm256_load_pd(r[0] + 4), _mm256_load_pd(r[1] + 4), _mm256_load_pd(r[2] + 4), _mm256_load_pd(r[3] + 4),
              s.spin.x, s.spin.y, s.spin.z, unused);
    transpose(_mm256_load_pd(r[0] + 8), _mm256_load_pd(r[1] + 8), _mm256_load_pd(r[2] + 8), _mm256_load_pd(r[3] + 8),
              s.kick.x, s.kick.y, s.kick.z, s.radius);
    transpose(_mm256_load_pd(r[0] + 12), _mm256_load_pd(r[1] + 12), _mm256_load_pd(r[2] + 12),
              _mm256_load_pd(r[3] + 12), s.spin_kick.x, s.spin_kick.y, s.spin_kick.z, s.inverse_radius);
    return s;
}

// The search over whole batches of four candidates (contact_forces.cpp, search_pairs_scalar, is
// the reference): distances in lanes, the touching lanes packed to the front of each work column
// with a permutation chosen by the mask of touching lanes.
struct Packing {
    // for each mask of touching lanes: the 32-bit indices that move its lanes (as doubles: two
    // 32-bit halves each) to the front, the same for 32-bit values, and each lane's rank among
    // the touching ones
    alignas(32) std::int32_t doubles[16][8];
    alignas(32) std::int32_t words[16][8];
    alignas(16) std::int32_t rank[16][4];
    alignas(16) std::int32_t selected[16][4];  // -1 in the touching lanes
    std::uint32_t flag_bytes[16];           // four bytes, 1 where the lane's bit is set (a flag column)
    Packing() {
        for (int m = 0; m < 16; ++m) {
            int n = 0;
            for (int l = 0; l < 4; ++l) {
                rank[m][l] = n;
                selected[m][l] = (m & (1 << l)) ? -1 : 0;
                if (m & (1 << l)) {
                    doubles[m][2 * n] = 2 * l;
                    doubles[m][2 * n + 1] = 2 * l + 1;
                    words[m][n] = l;
                    ++n;
                }
            }
            for (int k = n; k < 4; ++k) {
                doubles[m][2 * k] = doubles[m][2 * k + 1] = 0;
                words[m][k] = 0;
            }
            for (int k = 4; k < 8; ++k) words[m][k] = 0;
            std::uint8_t bytes[4];
            for (int l = 0; l < 4; ++l) bytes[l] = (m >> l) & 1;
            std::memcpy(&flag_bytes[m], bytes, 4);
        }
    }
};
const Packing packing;

kernel::FullStep<Batch> load_full_step(const SphereFullStep* records, const std::uint32_t index[4]) {
    const double* r[4];
    for (int l = 0; l < 4; ++l) r[l] = &records[index[l]].vx;
    kernel::FullStep<Batch> f;
    Batch unused;
    transpose(_mm256_load_pd(r[0]), _mm256_load_pd(r[1]), _mm256_load_pd(r[2]), _mm256_load_pd(r[3]), f.velocity.x,
              f.velocity.y, f.velocity.z, unused);
    transpose(_mm256_load_pd(r[0] + 4), _mm256_load_pd(r[1] + 4), _mm256_load_pd(r[2] + 4), _mm256_load_pd(r[3] + 4),
              f.spin.x, f.spin.y, f.spin.z, unused);
    return f;
}

// The previous evaluation's index of each lane's contact, -1 for a new one.
struct Previous {
    std::int32_t index[4];
    bool consecutive;  // all four live then, at index[0] + l

    explicit Previous(const std::int32_t* p) {
        for (int l = 0; l < 4; ++l) index[l] = p[l];
        consecutive = index[0] >= 0 && index[1] == index[0] + 1 && index[2] == index[0] + 2 && index[3] == index[0] + 3;
    }
    Mask fresh() const {
        return Batch([&](auto l) { return static_cast<double>(index[static_cast<int>(l)]); }) < Batch(0.0);
    }
};

// The previous terms and booked stock of four contacts.
struct PreviousTerms {
    AppliedTerms<Batch> terms;
    Batch stock;
};

// The previous terms of four contacts, each column read by `column`.
template <class Column>
PreviousTerms previous_terms(const kernel::Columns& c, Column column) {
    return {{{column(c.normal_x), column(c.normal_y), column(c.normal_z)},
             column(c.arm_i),
             column(c.arm_j),
             column(c.normal_elastic),
             column(c.normal_damping),
             column(c.spring_stiffness),
             {column(c.tangential_x), column(c.tangential_y), column(c.tangential_z)},
             {column(c.damping_x), column(c.damping_y), column(c.damping_z)},
             {column(c.rolling_x), column(c.rolling_y), column(c.rolling_z)}},
            column(c.elastic_normal_booked)};
}

// Four consecutive previous contacts from `at`: one vector load per column.
PreviousTerms consecutive_terms(const kernel::Columns& c, std::size_t at) {
    return previous_terms(c, [at](const double* values) { return Batch(values + at, stdx::element_aligned); });
}

// Lane by lane, zero for a new contact: where contacts began or ended within the four.
[[gnu::noinline]] PreviousTerms scattered_terms(const kernel::Columns& c, const Previous& p) {
    return previous_terms(c, [&p](const double* values) {
        return Batch([&](auto l) {
            const std::int32_t k = p.index[static_cast<int>(l)];
            return k >= 0 ? values[k] : 0.0;
        });
    });
}

void put(double* column, std::size_t index, const Batch& value) {
    value.copy_to(column + index, stdx::element_aligned);
}

// The persistent lanes (four doubles each) to and from a batch.
using SumMember = kernel::CompensatedLanes<double> SweepLanes<double>::*;
using TrackMember = double SweepLanes<double>::*;
constexpr SumMember sums[] = {&SweepLanes<double>::hertz_potential,   &SweepLanes<double>::elastic_tangential,
                              &SweepLanes<double>::slip_dissipation,
                              &SweepLanes<double>::normal_damping_dissipation,
                              &SweepLanes<double>::tangential_damping_dissipation, &SweepLanes<double>::normal_elastic,
                              &SweepLanes<double>::normal_damping,    &SweepLanes<double>::tangential_spring,
                              &SweepLanes<double>::tangential_damping, &SweepLanes<double>::rolling,
                              &SweepLanes<double>::boundaries};
constexpr TrackMember tracked[] = {&SweepLanes<double>::max_overlap, &SweepLanes<double>::max_overlap_contact};

SweepLanes<Batch> load(const SweepLanes<double>* lanes) {
    SweepLanes<Batch> v;
    kernel::CompensatedLanes<Batch>* out[] = {&v.hertz_potential,   &v.elastic_tangential, &v.slip_dissipation,
                                              &v.normal_damping_dissipation, &v.tangential_damping_dissipation,
                                              &v.normal_elastic,    &v.normal_damping,     &v.tangential_spring,
                                              &v.tangential_damping, &v.rolling,           &v.boundaries};
    for (std::size_t s = 0; s < std::size(sums); ++s) {
        out[s]->sum = Batch([&](auto l) { return (lanes[static_cast<int>(l)].*sums[s]).sum; });
        out[s]->error = Batch([&](auto l) { return (lanes[static_cast<int>(l)].*sums[s]).error; });
        out[s]->partial = Batch([&](auto l) { return (lanes[static_cast<int>(l)].*sums[s]).partial; });
    }
    Batch* track[] = {&v.max_overlap, &v.max_overlap_contact};
    for (int t = 0; t < 2; ++t) *track[t] = Batch([&](auto l) { return lanes[static_cast<int>(l)].*tracked[t]; });
    return v;
}

void store(const SweepLanes<Batch>& v, SweepLanes<double>* lanes) {
    const kernel::CompensatedLanes<Batch>* in[] = {&v.hertz_potential,   &v.elastic_tangential, &v.slip_dissipation,
                                                   &v.normal_damping_dissipation, &v.tangential_damping_dissipation,
                                                   &v.normal_elastic,    &v.normal_damping,     &v.tangential_spring,
                                                   &v.tangential_damping, &v.rolling,           &v.boundaries};
    for (std::size_t s = 0; s < std::size(sums); ++s)
        for (int l = 0; l < 4; ++l) {
            (lanes[l].*sums[s]).sum = in[s]->sum[l];
            (lanes[l].*sums[s]).error = in[s]->error[l];
            (lanes[l].*sums[s]).partial = in[s]->partial[l];
        }
    const Batch* track[] = {&v.max_overlap, &v.max_overlap_contact};
    for (int t = 0; t < 2; ++t)
        for (int l = 0; l < 4; ++l) lanes[l].*tracked[t] = (*track[t])[l];
}

void add_row(SphereLoad& load, __m256d row) {
    double* p = &load.x;
    _mm256_store_pd(p, _mm256_add_pd(_mm256_load_pd(p), row));
}
void subtract_row(SphereLoad& load, __m256d row) {
    double* p = &load.x;
    _mm256_store_pd(p, _mm256_sub_pd(_mm256_load_pd(p), row));
}

// The loads of up to four contacts added to their spheres lane after lane, as the scalar
// reference adds them: on sphere i (`own`, one or two records) and, for a particle pair, on the
// partner j (`partner`, subtracted or added). Consecutive lanes with the same sphere i, the
// common case (a row of candidates), are summed in registers and stored once: the same
// additions in the same order, so the same bits, without each lane's store and reload waiting
// for the last. A partner is never the i of its own lane, and the running sum is stored before
// the next sphere i is read, so every record sees its additions in lane order.
template <int Own, int Partner>
struct LaneLoads {
    SphereLoad* own_records[Own];
    const __m256d* own_rows[Own];
    SphereLoad* partner_records[Partner > 0 ? Partner : 1];
    const __m256d* partner_rows[Partner > 0 ? Partner : 1];
    bool partner_subtracts[Partner > 0 ? Partner : 1];
};

template <int Own, int Partner>
void add_lane_loads(const LaneLoads<Own, Partner>& loads, const std::uint32_t i[4], const std::uint32_t j[4],
                    int valid) {
    __m256d sum[Own];
    for (int r = 0; r < Own; ++r) sum[r] = _mm256_load_pd(&loads.own_records[r][i[0]].x);
    for (int l = 0; l < valid; ++l) {
        if (l > 0 && i[l] != i[l - 1])
            for (int r = 0; r < Own; ++r) {
                _mm256_store_pd(&loads.own_records[r][i[l - 1]].x, sum[r]);
                sum[r] = _mm256_load_pd(&loads.own_records[r][i[l]].x);
            }
        for (int r = 0; r < Own; ++r) sum[r] = _mm256_add_pd(sum[r], loads.own_rows[r][l]);
        for (int r = 0; r < Partner; ++r) {
            if (loads.partner_subtracts[r])
                subtract_row(loads.partner_records[r][j[l]], loads.partner_rows[r][l]);
            else
                add_row(loads.partner_records[r][j[l]], loads.partner_rows[r][l]);
        }
    }
    for (int r = 0; r < Own; ++r) _mm256_store_pd(&loads.own_records[r][i[valid - 1]].x, sum[r]);
}

// The walls of four wall contacts: inward normal and velocity.
void load_walls(const kernel::WallRecord* walls, const std::uint32_t index[4], Vector& normal, Vector& velocity) {
    Batch unused;
    const double* r[4];
    for (int l = 0; l < 4; ++l) r[l] = &walls[index[l]].nx;
    transpose(_mm256_load_pd(r[0]), _mm256_load_pd(r[1]), _mm256_load_pd(r[2]), _mm256_load_pd(r[3]), normal.x,
              normal.y, normal.z, unused);
    transpose(_mm256_load_pd(r[0] + 4), _mm256_load_pd(r[1] + 4), _mm256_load_pd(r[2] + 4), _mm256_load_pd(r[3] + 4),
              velocity.x, velocity.y, velocity.z, unused);
}

// The lanes of a batch that hold real contacts (the last batch of a sweep is padded).
Mask real_lanes(int valid) {
    return Batch([](auto l) { return static_cast<double>(l); }) < Batch(static_cast<double>(valid));
}

struct Lanes4 {
    std::uint32_t i[4], j[4];
    Lanes4(const ContactWork& w, std::size_t entry) {
        for (int l = 0; l < 4; ++l) {
            i[l] = w.particle[entry + static_cast<std::size_t>(l)];
            j[l] = w.partner[entry + static_cast<std::size_t>(l)];
        }
    }
};

// The first pass over a block, four contacts at a time: each contact's previous terms booked at
// v^n. It leaves the previous history δ_t, the booked normal stock less this work and the
// dashpots' claim in the new contacts' columns, where the second pass takes them up (two short
// passes keep the registers for each; one long one spilled most of its values).
template <bool Attribute, int Kind>
void book_terms(const kernel::ContactBlock& b, const kernel::Columns& next, SweepLanes<Batch>& lanes,
                std::size_t index, const Lanes4& who, const AppliedTerms<Batch>& last, const Batch& stock,
                const Mask& real) {
    put(next.tangential_x, index, last.tangential.x);
    put(next.tangential_y, index, last.tangential.y);
    put(next.tangential_z, index, last.tangential.z);
    if constexpr (ledger_bookkeeping) {
        const Batch dt(b.dt), zero(0.0);
        const kernel::FullStep<Batch> fi = load_full_step(b.full_step, who.i);
        kernel::Work<Batch> work;
        if constexpr (Kind == particle_particle) {
            const kernel::FullStep<Batch> fj = load_full_step(b.full_step, who.j);
            const Vector relative = kernel::pair_relative_velocity(fi.velocity, fi.spin, fj.velocity, fj.spin,
                                                                   last.normal, last.arm_i, last.arm_j);
            work = kernel::work_of_terms(last, relative, fi.spin - fj.spin, dt);
        } else {
            Vector wall_normal, wall_velocity;
            load_walls(b.walls, who.j, wall_normal, wall_velocity);
            const Vector relative =
                kernel::wall_relative_velocity(fi.velocity, fi.spin, wall_velocity, last.normal, last.arm_i);
            work = kernel::work_of_terms(last, relative, fi.spin, dt);
            lanes.boundaries.add(law::select(real, dt * dot(kernel::contact_loads(last).force, wall_velocity), zero));
        }
        kernel::book(lanes, work, real);
        put(next.elastic_normal_booked, index, stock - work.normal_elastic);
        if constexpr (Attribute) {
            put(next.booked_normal_damping, index, -work.normal_damping);
            put(next.booked_tangential_damping, index, -work.tangential_damping);
            put(next.booked_rolling, index, -work.rolling);
        }
    }
}

template <bool Attribute, int Kind>
void booking_batch(const kernel::ContactBlock& b, const kernel::Columns& previous_columns, const kernel::Columns& next,
                   SweepLanes<Batch>& lanes, std::size_t entry, const Mask& real) {
    const ContactWork& w = *b.work;
    const std::size_t index = b.first_index + (entry - b.begin);
    const Lanes4 who(w, entry);
    const Previous previous(w.previous.data() + entry);
    // the common case apart, so that its terms are loaded where they are used
    if (previous.consecutive) {
        const auto at = static_cast<std::size_t>(previous.index[0]);
        const PreviousTerms before = consecutive_terms(previous_columns, at);
        book_terms<Attribute, Kind>(b, next, lanes, index, who, before.terms, before.stock, real);
        std::memcpy(next.separation_claimed + index, previous_columns.separation_claimed + at, 4);
    } else {
        const PreviousTerms before = scattered_terms(previous_columns, previous);
        book_terms<Attribute, Kind>(b, next, lanes, index, who, before.terms, before.stock, real);
        for (int l = 0; l < 4; ++l) {
            const std::int32_t k = previous.index[l];
            next.separation_claimed[index + static_cast<std::size_t>(l)] =
                k >= 0 ? previous_columns.separation_claimed[k] : std::uint8_t{0};
        }
    }
}

// The second pass: the new terms of four contacts, stored, and their forces and torques added to
// the spheres contact after contact.
template <class Terms, bool Attribute, int Kind>
void law_batch(const kernel::ContactBlock& b, const kernel::Columns& next, const kernel::Constants<Batch>& k,
               SweepLanes<Batch>& lanes, std::size_t entry, int valid, const Mask& real, const Batch& contact) {
    const ContactWork& w = *b.work;
    const std::size_t index = b.first_index + (entry - b.begin);
    const Lanes4 who(w, entry);
    const Previous previous(w.previous.data() + entry);
    const Mask fresh = previous.fresh();
    const Batch dt(b.dt), zero(0.0);
    const Sphere<Batch> si = load_spheres(b.spheres, who.i);
    const Batch distance2(w.distance2.data() + entry, stdx::element_aligned);
    const Vector history{Batch(next.tangential_x + index, stdx::element_aligned),
                         Batch(next.tangential_y + index, stdx::element_aligned),
                         Batch(next.tangential_z + index, stdx::element_aligned)};
    kernel::Geometry<Batch> g;
    Batch ratio;
    if constexpr (Kind == particle_particle) {
        const Sphere<Batch> sj = load_spheres(b.spheres, who.j);
        const Vector separation{Batch(w.separation_x.data() + entry, stdx::element_aligned),
                                Batch(w.separation_y.data() + entry, stdx::element_aligned),
                                Batch(w.separation_z.data() + entry, stdx::element_aligned)};
        g = kernel::pair_geometry<Terms>(separation, distance2, si, sj);
        ratio = g.overlap * law::select(si.inverse_radius < sj.inverse_radius, sj.inverse_radius, si.inverse_radius);
    } else {
        Vector wall_normal, wall_velocity;
        load_walls(b.walls, who.j, wall_normal, wall_velocity);
        g = kernel::wall_geometry<Terms>(distance2, wall_normal, wall_velocity, si);
        ratio = g.overlap * si.inverse_radius;
    }
    std::uint8_t claimed_bytes[4];
    std::memcpy(claimed_bytes, next.separation_claimed + index, 4);
    const Mask claimed = Batch([&](auto l) { return static_cast<double>(claimed_bytes[static_cast<int>(l)]); }) > zero;
    const kernel::Evaluated<Batch, Mask> e =
        kernel::contact_terms<Terms>(k, g, history, Batch(0.0), fresh, claimed, dt, b.advance_history);
    Batch stock = zero;
    if constexpr (ledger_bookkeeping) {
        const Batch booked(next.elastic_normal_booked + index, stdx::element_aligned);
        stock = law::select(fresh, b.advance_history ? zero : e.hertz_potential, booked);
        lanes.hertz_potential.add(law::select(real, e.hertz_potential, zero));
        lanes.elastic_tangential.add(law::select(real, e.elastic_tangential, zero));
        lanes.slip_dissipation.add(law::select(real, e.slip_dissipation, zero));
        lanes.normal_damping_dissipation.add(law::select(real, e.normal_damping_dissipation, zero));
        lanes.tangential_damping_dissipation.add(law::select(real, e.tangential_damping_dissipation, zero));
    }
    if constexpr (Attribute) put(next.slip_dissipation, index, e.slip_dissipation);
    // the largest overlap relative to the smaller radius
    const Mask larger = real && ratio > lanes.max_overlap;
    lanes.max_overlap = law::select(larger, ratio, lanes.max_overlap);
    lanes.max_overlap_contact = law::select(larger, contact, lanes.max_overlap_contact);
    // the new live contacts
    const AppliedTerms<Batch>& t = e.terms;
    put(next.tangential_x, index, t.tangential.x);
    put(next.tangential_y, index, t.tangential.y);
    put(next.tangential_z, index, t.tangential.z);
    put(next.elastic_normal_booked, index, stock);
    put(next.elastic_tangential, index, e.elastic_tangential);
    put(next.normal_x, index, t.normal.x);
    put(next.normal_y, index, t.normal.y);
    put(next.normal_z, index, t.normal.z);
    put(next.arm_i, index, t.arm_i);
    put(next.arm_j, index, t.arm_j);
    put(next.normal_elastic, index, t.normal_elastic);
    put(next.normal_damping, index, t.normal_damping);
    put(next.spring_stiffness, index, t.spring_stiffness);
    put(next.damping_x, index, t.damping.x);
    put(next.damping_y, index, t.damping.y);
    put(next.damping_z, index, t.damping.z);
    put(next.rolling_x, index, zero);
    put(next.rolling_y, index, zero);
    put(next.rolling_z, index, zero);
    const int sliding = _mm256_movemask_pd(raw(law::select(e.sliding, Batch(-1.0), zero)));
    std::memcpy(next.sliding + index, &packing.flag_bytes[sliding], 4);
    const int claims = _mm256_movemask_pd(raw(law::select(e.claims, Batch(-1.0), zero)));
    std::memcpy(next.separation_claimed + index, &packing.flag_bytes[claims], 4);
    std::memcpy(next.particle + index, who.i, sizeof who.i);
    std::memcpy(next.partner + index, who.j, sizeof who.j);
    // forces and torques on the spheres, contact after contact
    const kernel::Loads<Batch> loads = kernel::contact_loads(t);
    // the torques' fourth components count the live contacts (SphereLoad)
    const __m256d one = _mm256_set1_pd(1.0);
    __m256d force[4], torque_i[4];
    rows_of(loads.force, force);
    rows_of(g.arm_i * loads.moment, torque_i, one);
    if constexpr (Kind == particle_particle) {
        __m256d torque_j[4];
        rows_of(g.arm_j * loads.moment, torque_j, one);
        add_lane_loads(LaneLoads<2, 2>{{b.force, b.torque}, {force, torque_i}, {b.force, b.torque}, {force, torque_j},
                                       {true, false}},
                       who.i, who.j, valid);
    } else {
        add_lane_loads(LaneLoads<2, 0>{{b.force, b.torque}, {force, torque_i}, {}, {}, {}}, who.i, who.j, valid);
    }
}

template <class Terms, bool Attribute, int Kind>
CASCADE_FLATTEN void contact_block_avx2(const kernel::ContactBlock& b) {
    const kernel::Constants<Batch> k = kernel::Constants<Batch>::from(b.constants);
    const kernel::Columns previous(*b.previous), next(*b.next);
    SweepLanes<Batch> lanes = load(b.lanes);
    // the last batch of a sweep may be partly padding (the force stage padded the entries)
    const Batch first = Batch([](auto l) { return static_cast<double>(l); }) + Batch(static_cast<double>(b.first_index));
    const Mask all = first == first;
    Batch contact = first;
    // each pass folds its lanes' partial sums at the same contacts as the scalar reference
    for (std::size_t entry = b.begin; entry < b.end; entry += 4, contact = contact + Batch(4.0)) {
        const auto valid = static_cast<int>(std::min<std::size_t>(4, b.end - entry));
        booking_batch<Attribute, Kind>(b, previous, next, lanes, entry, valid == 4 ? all : real_lanes(valid));
        if ((b.first_index + (entry - b.begin) + 4) % kernel::fold_every == 0) lanes.fold_booking();
    }
    contact = first;
    for (std::size_t entry = b.begin; entry < b.end; entry += 4, contact = contact + Batch(4.0)) {
        const auto valid = static_cast<int>(std::min<std::size_t>(4, b.end - entry));
        law_batch<Terms, Attribute, Kind>(b, next, k, lanes, entry, valid, valid == 4 ? all : real_lanes(valid), contact);
        if ((b.first_index + (entry - b.begin) + 4) % kernel::fold_every == 0) lanes.fold_law();
    }
    store(lanes, b.lanes);
}

template <int Code>
void contact_block_code(const kernel::ContactBlock& b) {
    contact_block_avx2<kernel::TermsOf<Code>, (Code & 8) != 0, (Code & 16) != 0 ? particle_wall : particle_particle>(b);
}

template <int... Codes>
constexpr std::array<kernel::ContactBlockFunction, sizeof...(Codes)> contact_block_table(
    std::integer_sequence<int, Codes...>) {
    return {&contact_block_code<Codes>...};
}
constexpr auto contact_blocks = contact_block_table(std::make_integer_sequence<int, kernel::table1_kernel_codes>{});

void pack_doubles(double* to, __m256d v, int mask) {
    const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(packing.doubles[mask]));
    _mm256_storeu_pd(to, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(v), order)));
}
void pack_words(void* to, __m128i v, int mask) {
    const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(packing.words[mask]));
    const __m256i packed = _mm256_permutevar8x32_epi32(_mm256_castsi128_si256(v), order);
    _mm_storeu_si128(static_cast<__m128i*>(to), _mm256_castsi256_si128(packed));
}

void load_positions(const SpherePosition* positions, const std::uint32_t index[4], Vector& x, Batch& radius) {
    transpose(_mm256_load_pd(&positions[index[0]].x), _mm256_load_pd(&positions[index[1]].x),
              _mm256_load_pd(&positions[index[2]].x), _mm256_load_pd(&positions[index[3]].x), x.x, x.y, x.z, radius);
}

// The rolling pass (contact_forces.cpp, rolling_scalar, is the reference).
template <int Kind>
void rolling_batch(const kernel::RollingBlock& b, LiveContacts& c, std::size_t k) {
    const Batch dt(b.dt), friction(b.rolling_friction), zero(0.0);
    const int valid = static_cast<int>(std::min<std::size_t>(4, b.end - k));
    std::uint32_t i[4], j[4];
    for (int l = 0; l < 4; ++l) {
        i[l] = l < valid ? c.particle[k + static_cast<std::size_t>(l)] : 0;
        j[l] = l < valid ? c.partner[k + static_cast<std::size_t>(l)] : 0;
    }
    Batch count_i, inverse_inertia_i;
    Vector spin_i, torque_i;
    transpose(_mm256_load_pd(&b.spheres[i[0]].wx), _mm256_load_pd(&b.spheres[i[1]].wx),
              _mm256_load_pd(&b.spheres[i[2]].wx), _mm256_load_pd(&b.spheres[i[3]].wx), spin_i.x, spin_i.y, spin_i.z,
              inverse_inertia_i);
    transpose(_mm256_load_pd(&b.torque[i[0]].x), _mm256_load_pd(&b.torque[i[1]].x), _mm256_load_pd(&b.torque[i[2]].x),
              _mm256_load_pd(&b.torque[i[3]].x), torque_i.x, torque_i.y, torque_i.z, count_i);
    const Batch step_i = dt * inverse_inertia_i;
    Vector change = step_i * torque_i, spin = spin_i;
    Batch share = count_i * inverse_inertia_i;
    if constexpr (Kind == particle_particle) {
        Batch count_j, inverse_inertia_j;
        Vector spin_j, torque_j;
        transpose(_mm256_load_pd(&b.spheres[j[0]].wx), _mm256_load_pd(&b.spheres[j[1]].wx),
                  _mm256_load_pd(&b.spheres[j[2]].wx), _mm256_load_pd(&b.spheres[j[3]].wx), spin_j.x, spin_j.y,
                  spin_j.z, inverse_inertia_j);
        transpose(_mm256_load_pd(&b.torque[j[0]].x), _mm256_load_pd(&b.torque[j[1]].x),
                  _mm256_load_pd(&b.torque[j[2]].x), _mm256_load_pd(&b.torque[j[3]].x), torque_j.x, torque_j.y,
                  torque_j.z, count_j);
        const Batch step_j = dt * inverse_inertia_j;
        change = change - step_j * torque_j;
        share = share + count_j * inverse_inertia_j;
        spin = spin - spin_j;
    }
    const Batch normal_force(c.normal_elastic.data() + k, stdx::element_aligned);
    const Vector t = law::rolling_torque(friction, normal_force, spin, change, share, dt);
    put(c.rolling_x.data(), k, t.x);
    put(c.rolling_y.data(), k, t.y);
    put(c.rolling_z.data(), k, t.z);
    __m256d rows[4];
    rows_of(t, rows);
    if constexpr (Kind == particle_particle)
        add_lane_loads(LaneLoads<1, 1>{{b.rolling}, {rows}, {b.rolling}, {rows}, {true}}, i, j, valid);
    else
        add_lane_loads(LaneLoads<1, 0>{{b.rolling}, {rows}, {}, {}, {}}, i, j, valid);
}

CASCADE_FLATTEN void rolling_avx2(const kernel::RollingBlock& b) {
    LiveContacts& c = *b.live;
    for (std::size_t k = b.begin; k < b.end; k += 4) {
        if (b.kind == particle_particle)
            rolling_batch<particle_particle>(b, c, k);
        else
            rolling_batch<particle_wall>(b, c, k);
    }
}

}  // namespace

namespace kernel {
const ContactBlockFunction* avx2_contact_blocks() { return contact_blocks.data(); }

CASCADE_FLATTEN void avx2_search_pairs(SearchBlock& s, std::size_t c, std::size_t end) {
    ContactWork& w = *s.work;
    std::size_t count = w.count, begun = 0, ending = s.ending_count;
    const __m128i none = _mm_set1_epi32(-1);
    for (; c < end; c += 4) {
        std::uint32_t i[4], j[4];
        std::memcpy(i, s.owner + c, sizeof i);
        std::memcpy(j, s.partner + c, sizeof j);
        Vector xi, xj;
        Batch radius_i, radius_j;
        load_positions(s.positions, i, xi, radius_i);
        load_positions(s.positions, j, xj, radius_j);
        const Vector separation = xj - xi;
        const Batch distance2 = dot(separation, separation);
        const Batch reach = radius_i + radius_j;
        const int touching = _mm256_movemask_pd(_mm256_cmp_pd(raw(distance2), raw(reach * reach), _CMP_LT_OQ));
        const __m128i previous = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s.live + c));
        const int was_live = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(previous, none)));
        const int ended = was_live & ~touching;
        if (ended != 0) [[unlikely]] {
            std::int32_t p[4];
            _mm_storeu_si128(reinterpret_cast<__m128i*>(p), previous);
            for (int l = 0; l < 4; ++l)
                if (ended & (1 << l)) s.ending[ending++] = p[l];
        }
        // the new contacts' indices, -1 for the lanes that do not touch
        const __m128i rank = _mm_load_si128(reinterpret_cast<const __m128i*>(packing.rank[touching]));
        const __m128i index = _mm_add_epi32(_mm_set1_epi32(static_cast<std::int32_t>(s.first_index + count)), rank);
        const __m128i selected = _mm_load_si128(reinterpret_cast<const __m128i*>(packing.selected[touching]));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(s.live + c), _mm_blendv_epi8(none, index, selected));
        pack_words(w.particle.data() + count, _mm_loadu_si128(reinterpret_cast<const __m128i*>(i)), touching);
        pack_words(w.partner.data() + count, _mm_loadu_si128(reinterpret_cast<const __m128i*>(j)), touching);
        pack_words(w.previous.data() + count, previous, touching);
        pack_doubles(w.separation_x.data() + count, raw(separation.x), touching);
        pack_doubles(w.separation_y.data() + count, raw(separation.y), touching);
        pack_doubles(w.separation_z.data() + count, raw(separation.z), touching);
        pack_doubles(w.distance2.data() + count, raw(distance2), touching);
        count += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(touching)));
        begun += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(touching & ~was_live)));
    }
    w.count = count;
    s.begun += begun;
    s.ending_count = ending;
}

RollingFunction avx2_rolling() { return &rolling_avx2; }
}  // namespace kernel

}  // namespace cascade
