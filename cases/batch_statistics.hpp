// Statistics of a time series that the cases report with their results: the mean, the sample
// standard deviation, and the standard error of the time mean by the method of batch means
// (consecutive batches long enough to be nearly independent; Flyvbjerg & Petersen 1989,
// J. Chem. Phys. 91, 461). Units are those of the samples.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace cascade {

inline double mean(const std::vector<double>& x) {
    double sum = 0;
    for (double v : x) sum += v;
    return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
}

// sqrt(sum (x - mean)^2 / (n - 1)); 0 for fewer than two samples
inline double standard_deviation(const std::vector<double>& x) {
    if (x.size() < 2) return 0;
    const double m = mean(x);
    double sum = 0;
    for (double v : x) sum += (v - m) * (v - m);
    return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

// The standard error of a mean from `means`, the means of independent batches:
// standard_deviation(means) / sqrt(batches); NaN for fewer than two batches.
inline double standard_error_from_batches(const std::vector<double>& means) {
    return means.size() > 1 ? standard_deviation(means) / std::sqrt(static_cast<double>(means.size())) : std::nan("");
}

// The standard error of the time mean of the evenly spaced samples x from the means of `batches`
// consecutive batches (batch b holds samples b n / batches to (b + 1) n / batches); NaN when a batch
// would hold fewer than two samples.
inline double batch_standard_error(const std::vector<double>& x, std::size_t batches) {
    if (batches < 2 || x.size() < 2 * batches) return std::nan("");
    std::vector<double> means;
    for (std::size_t b = 0; b < batches; ++b) {
        const std::size_t from = b * x.size() / batches, to = (b + 1) * x.size() / batches;
        double sum = 0;
        for (std::size_t k = from; k < to; ++k) sum += x[k];
        means.push_back(sum / static_cast<double>(to - from));
    }
    return standard_error_from_batches(means);
}

}  // namespace cascade
