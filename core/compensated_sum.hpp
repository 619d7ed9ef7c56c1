// A running sum of doubles carried as an unevaluated pair (sum + error), each addition exact up
// to the rounding of the error term (Knuth's TwoSum; Ogita, Rump & Oishi 2005, "Accurate sum
// and dot product", SIAM J. Sci. Comput. 26, Algorithm 4.4 "Sum2"): the result is as accurate
// as if summed in twice the working precision, about 106 bits, which is more than the ledger's
// long double (64). It runs in SSE registers, where a long double accumulator costs an x87
// load and store per addition; the force and ledger sweeps use it to add thousands of
// per-contact and per-particle amounts per step and convert to Energy once per sweep.
// Value-safe arithmetic only (the build forbids contraction and -ffast-math, CMakeLists.txt).
#pragma once

#include "core/types.hpp"

namespace cascade {

struct CompensatedSum {
    double sum = 0;
    double error = 0;  // the exact rounding errors of the additions so far, summed in double

    void add(double x) {
        const double s = sum + x;
        const double x_virtual = s - sum;
        const double sum_virtual = s - x_virtual;
        error += (sum - sum_virtual) + (x - x_virtual);
        sum = s;
    }
    CompensatedSum& operator+=(double x) {
        add(x);
        return *this;
    }
    Energy value() const { return static_cast<Energy>(sum) + static_cast<Energy>(error); }
};

}  // namespace cascade
