// Basic value types shared by every stage.
#pragma once

#include <Eigen/Dense>  // Core plus Geometry (cross products)
#include <limits>

namespace cascade {

using Vec3 = Eigen::Vector3d;

// The ledger accumulates millions of small increments; it relies on long double being wider
// than double (x87 80-bit extended on x86-64: 64 mantissa bits against 53).
static_assert(std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits,
              "Cascade's energy ledger needs a long double wider than double");
using Energy = long double;

}  // namespace cascade
