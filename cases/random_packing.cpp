#include "cases/random_packing.hpp"

#include <cmath>
#include <string>
#include <unordered_map>

#include "cases/case.hpp"

namespace cascade {

std::vector<Vec3> random_sequential_positions(const std::vector<double>& diameters, const Vec3& box, gsl_rng* rng) {
    std::vector<Vec3> placed;
    if (diameters.empty()) return placed;
    const std::string count = std::to_string(diameters.size());
    double r_max = 0, volume = 0;
    for (double d : diameters) {
        r_max = std::max(r_max, 0.5 * d);
        volume += M_PI / 6 * d * d * d;
    }
    for (int d = 0; d < 3; ++d)
        if (box[d] <= 2 * r_max)
            throw InputError("the box (" + std::to_string(box[0]) + " x " + std::to_string(box[1]) + " x " +
                             std::to_string(box[2]) + " m) is narrower than the largest sphere, " +
                             std::to_string(2 * r_max) + " m: enlarge the box or reduce --diameter");
    const double fraction = volume / (box[0] * box[1] * box[2]);
    if (fraction > 0.3)
        throw InputError("--particles = " + count + " spheres fill " + std::to_string(fraction) +
                         " of the space they are poured from, more than random insertion can place (0.3): "
                         "enlarge it (--box-z, --column-height) or use fewer particles");
    const double cell = 2 * r_max;
    auto key = [&](const Vec3& p) {
        const auto ix = static_cast<long long>(std::floor(p.x() / cell)),
                   iy = static_cast<long long>(std::floor(p.y() / cell)),
                   iz = static_cast<long long>(std::floor(p.z() / cell));
        return (iz * 1000003LL + iy) * 1000003LL + ix;
    };
    std::unordered_map<long long, std::vector<std::size_t>> grid;
    const long long max_attempts = 1000LL * static_cast<long long>(diameters.size()) + 100000;
    long long attempts = 0;
    while (placed.size() < diameters.size()) {
        if (++attempts > max_attempts)
            throw InputError("could place only " + std::to_string(placed.size()) + " of --particles = " + count +
                             " spheres without overlap: enlarge the box");
        const double r = 0.5 * diameters[placed.size()];
        // one draw per statement, z first: the order fixed by the scenes' stored results (the
        // order of a constructor's arguments' evaluation is the compiler's choice)
        const double uz = gsl_rng_uniform(rng), uy = gsl_rng_uniform(rng), ux = gsl_rng_uniform(rng);
        const Vec3 p(r + (box[0] - 2 * r) * ux, r + (box[1] - 2 * r) * uy, r + (box[2] - 2 * r) * uz);
        bool free = true;
        for (int dz = -1; dz <= 1 && free; ++dz)
            for (int dy = -1; dy <= 1 && free; ++dy)
                for (int dx = -1; dx <= 1 && free; ++dx) {
                    auto it = grid.find(key(p + cell * Vec3(dx, dy, dz)));
                    if (it == grid.end()) continue;
                    for (std::size_t k : it->second) {
                        const double reach = r + 0.5 * diameters[k];
                        if ((placed[k] - p).squaredNorm() < reach * reach) {
                            free = false;
                            break;
                        }
                    }
                }
        if (!free) continue;
        grid[key(p)].push_back(placed.size());
        placed.push_back(p);
    }
    return placed;
}

}  // namespace cascade
