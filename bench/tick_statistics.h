#pragma once
// Order statistics of a series of tick times.

#include <vector>

namespace wbc::bench {

struct TickStatistics {
  int count = 0;
  double median = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0, mean = 0.0;  // same unit as the samples
};

// Nearest-rank percentiles (p-th: the ceil(p/100 * n)-th smallest sample),
// the maximum and the mean of `samples`. An empty series gives all zeros.
TickStatistics Summarize(std::vector<double> samples);

}  // namespace wbc::bench
