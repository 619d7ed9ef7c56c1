#include "core/gas/gas_predictor.hpp"

namespace cascade {

bool updated_face(const GasGrid& g, int axis, int i, int j, int k) {
    const int along = axis == 0 ? i : axis == 1 ? j : k;
    if (along > 0 && along < g.n[axis]) return true;
    return axis == 2 && along == g.n[2];  // outlet
}

namespace {

// Component `axis` of the velocity at face (i, j, k) of its full array, with ghost values
// across the boundaries (see gas_predictor.hpp), and the gas volume flux ε u there (a ghost
// face takes the porosity of the face it mirrors).
struct FaceVelocity {
    const GasState& gas;
    const bool* free_slip;  // by wall axis, x and y
    // The face of the full array that (i, j, k) stands for, and the sign of its velocity there.
    std::size_t resolve(int axis, int i, int j, int k, double& sign) const {
        const GasGrid& g = gas.grid;
        int idx[3] = {i, j, k};
        sign = 1;
        for (int b = 0; b < 3; ++b) {
            if (b == axis) {
                if (idx[b] > g.n[b]) idx[b] = g.n[b];  // beyond the outlet: zero gradient
                if (idx[b] < 0) idx[b] = 0;
                continue;
            }
            if (idx[b] < 0) {
                idx[b] = 0;
                sign *= (b == 2 || !free_slip[b]) ? -1.0 : 1.0;  // distributor, or a no-slip wall
            } else if (idx[b] >= g.n[b]) {
                idx[b] = g.n[b] - 1;
                sign *= (b == 2 || free_slip[b]) ? 1.0 : -1.0;  // outlet, or a free-slip wall
            }
        }
        return g.face(axis, idx[0], idx[1], idx[2]);
    }
    double operator()(int axis, int i, int j, int k) const {
        double sign;
        const std::size_t f = resolve(axis, i, j, k, sign);
        return sign * gas.velocity[static_cast<std::size_t>(axis)][f];
    }
    double flux(int axis, int i, int j, int k) const {
        double sign;
        const std::size_t f = resolve(axis, i, j, k, sign);
        const auto a = static_cast<std::size_t>(axis);
        return sign * gas.face_porosity[a][f] * gas.velocity[a][f];
    }
};

// The control volume of a computed face: its volume and its extent along each axis (an outlet
// face's reaches from the top cells' centres to the outlet, half a cell) [m³, m].
struct ControlVolume {
    double volume;
    double length[3];
};
ControlVolume control_volume(const GasGrid& g, int axis, const int idx[3]) {
    ControlVolume c{g.cell_volume(), {g.h[0], g.h[1], g.h[2]}};
    if (axis == 2 && idx[2] == g.n[2]) {
        c.volume *= 0.5;
        c.length[2] *= 0.5;
    }
    return c;
}

// The gas volume flux εu through the -b and +b sides of a face's control volume: at the cell
// centres on either side (b = axis), the mean of the two faces there; at the edges (b ≠ axis),
// the mean of the two b-faces of the cells on either side of the face [m/s].
void control_volume_fluxes(const FaceVelocity& u, int axis, const int idx[3], double minus[3], double plus[3]) {
    for (int b = 0; b < 3; ++b) {
        if (b == axis) {
            int up[3] = {idx[0], idx[1], idx[2]}, down[3] = {idx[0], idx[1], idx[2]};
            up[b] += 1;
            down[b] -= 1;
            const double here = u.flux(axis, idx[0], idx[1], idx[2]);
            plus[b] = 0.5 * (here + u.flux(axis, up[0], up[1], up[2]));
            minus[b] = 0.5 * (u.flux(axis, down[0], down[1], down[2]) + here);
            continue;
        }
        minus[b] = plus[b] = 0;
        for (int da = -1; da <= 0; ++da) {
            int q[3] = {idx[0], idx[1], idx[2]};
            q[axis] += da;
            minus[b] += 0.5 * u.flux(b, q[0], q[1], q[2]);
            q[b] += 1;
            plus[b] += 0.5 * u.flux(b, q[0], q[1], q[2]);
        }
    }
}

// Whether the face one step along ±b from face (axis; idx) is a computed face (else it is a
// boundary face, whose velocity is prescribed, or a ghost beyond the boundary).
bool neighbour_is_computed(const GasGrid& g, int axis, const int idx[3], int b, int step) {
    int q[3] = {idx[0], idx[1], idx[2]};
    q[b] += step;
    if (b != axis && (q[b] < 0 || q[b] >= g.n[b])) return false;
    if (b == axis && (q[b] < 0 || q[b] > g.n[b])) return false;
    return updated_face(g, axis, q[0], q[1], q[2]);
}

// The skew-symmetric convective acceleration at face (axis; idx) (gas_predictor.hpp), `centre`
// its velocity and `porosity_rate` ∂ε_f/∂t [m/s²].
double skew_symmetric_convection(const GasGrid& g, const FaceVelocity& u, int axis, const int idx[3], double centre,
                                 double porosity, double porosity_rate) {
    double minus[3], plus[3];
    control_volume_fluxes(u, axis, idx, minus, plus);
    const ControlVolume cv = control_volume(g, axis, idx);
    double transport = 0, divergence = 0;
    for (int b = 0; b < 3; ++b) {
        int up[3] = {idx[0], idx[1], idx[2]}, down[3] = {idx[0], idx[1], idx[2]};
        up[b] += 1;
        down[b] -= 1;
        const double u_plus = u(axis, up[0], up[1], up[2]), u_minus = u(axis, down[0], down[1], down[2]);
        transport += (plus[b] * (u_plus - centre) - minus[b] * (u_minus - centre)) / (2 * cv.length[b]);
        divergence += (plus[b] - minus[b]) / cv.length[b];
    }
    return -(transport + 0.5 * centre * (porosity_rate + divergence)) / porosity;
}

// The kinetic energy the convective term carries into the face's control volume through its
// sides on the boundary, per time: -Σ ρ_f A F_out u_f u_g / 2 over the sides whose neighbour g
// is not a computed face (with the skew-symmetric form, exactly what the term does to the
// kinetic energy besides the interior exchange) [W].
double boundary_kinetic_power(const GasGrid& g, const FaceVelocity& u, double density, int axis, const int idx[3],
                              double centre) {
    bool on_boundary = false;
    for (int b = 0; b < 3; ++b)
        for (int step : {-1, 1}) on_boundary = on_boundary || !neighbour_is_computed(g, axis, idx, b, step);
    if (!on_boundary) return 0;
    double minus[3], plus[3];
    control_volume_fluxes(u, axis, idx, minus, plus);
    const ControlVolume cv = control_volume(g, axis, idx);
    double power = 0;
    for (int b = 0; b < 3; ++b)
        for (int step : {-1, 1}) {
            if (neighbour_is_computed(g, axis, idx, b, step)) continue;
            int q[3] = {idx[0], idx[1], idx[2]};
            q[b] += step;
            const double outward = step > 0 ? plus[b] : -minus[b];
            const double area = cv.volume / cv.length[b];
            power -= 0.5 * density * area * outward * centre * u(axis, q[0], q[1], q[2]);
        }
    return power;
}

}  // namespace

void momentum_terms(const GasState& gas, const GasSettings& settings, int axis,
                    const std::vector<double>& previous_face_porosity, double gas_dt, std::vector<double>& advection,
                    std::vector<double>& viscous, double& boundary_power) {
    const GasGrid& g = gas.grid;
    boundary_power = 0;
    advection.assign(g.face_count(axis), 0.0);
    viscous.assign(g.face_count(axis), 0.0);
    const FaceVelocity u{gas, settings.free_slip};
    const double nu = settings.viscosity / settings.density;
    const bool advective = settings.convection == ConvectiveForm::advective;
    const int extent[3] = {g.n[0] + (axis == 0), g.n[1] + (axis == 1), g.n[2] + (axis == 2)};
    for (int k = 0; k < extent[2]; ++k)
        for (int j = 0; j < extent[1]; ++j)
            for (int i = 0; i < extent[0]; ++i) {
                if (!updated_face(g, axis, i, j, k)) continue;
                const int idx[3] = {i, j, k};
                const double centre = u(axis, i, j, k);
                double convection = 0, laplacian = 0;
                for (int b = 0; b < 3; ++b) {
                    int plus[3] = {i, j, k}, minus[3] = {i, j, k};
                    plus[b] += 1;
                    minus[b] -= 1;
                    const double up = u(axis, plus[0], plus[1], plus[2]), down = u(axis, minus[0], minus[1], minus[2]);
                    laplacian += (up - 2 * centre + down) / (g.h[b] * g.h[b]);
                    if (!advective) continue;
                    // the b-velocity at this face: the mean of the four b-faces around it
                    double carrier = centre;
                    if (b != axis) {
                        carrier = 0;
                        for (int da = -1; da <= 0; ++da)
                            for (int db = 0; db <= 1; ++db) {
                                int q[3] = {idx[0], idx[1], idx[2]};
                                q[axis] += da;
                                q[b] += db;
                                carrier += 0.25 * u(b, q[0], q[1], q[2]);
                            }
                    }
                    convection += carrier * (up - down) / (2 * g.h[b]);
                }
                const std::size_t f = g.face(axis, i, j, k);
                const double porosity = gas.face_porosity[static_cast<std::size_t>(axis)][f];
                advection[f] = advective ? -convection
                                         : skew_symmetric_convection(g, u, axis, idx, centre, porosity,
                                                                     (porosity - previous_face_porosity[f]) / gas_dt);
                boundary_power += boundary_kinetic_power(g, u, settings.density, axis, idx, centre);
                viscous[f] = nu * laplacian;
            }
}

void apply_velocity_boundaries(GasState& gas, double superficial_velocity) {
    const GasGrid& g = gas.grid;
    for (int a = 0; a < 2; ++a)  // side walls: no penetration
        for (int k = 0; k < g.n[2]; ++k)
            for (int j = 0; j < g.n[1]; ++j)
                for (int i = 0; i < g.n[0]; ++i) {
                    int far[3] = {i, j, k};
                    far[a] = g.n[a];
                    int near[3] = {i, j, k};
                    near[a] = 0;
                    gas.velocity[static_cast<std::size_t>(a)][g.face(a, near[0], near[1], near[2])] = 0;
                    gas.velocity[static_cast<std::size_t>(a)][g.face(a, far[0], far[1], far[2])] = 0;
                }
    for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
            const std::size_t f = g.face(2, i, j, 0);
            gas.velocity[2][f] = superficial_velocity / gas.face_porosity[2][f];
        }
}

}  // namespace cascade
