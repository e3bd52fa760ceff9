#include "bench/tick_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace wbc::bench {
namespace {

double NearestRank(const std::vector<double>& sorted, double percent) {
  const int n = static_cast<int>(sorted.size());
  const int rank = static_cast<int>(std::ceil(percent / 100.0 * n));
  return sorted[std::clamp(rank, 1, n) - 1];
}

}  // namespace

TickStatistics Summarize(std::vector<double> samples) {
  TickStatistics s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  s.count = static_cast<int>(samples.size());
  s.median = NearestRank(samples, 50.0);
  s.p90 = NearestRank(samples, 90.0);
  s.p99 = NearestRank(samples, 99.0);
  s.max = samples.back();
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / s.count;
  return s;
}

}  // namespace wbc::bench
