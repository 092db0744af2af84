#pragma once
// Order statistics the benches print.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace fais::bench {

/// The value at rank floor(p x n) of `v` sorted (p = 0.5: the median; 1: the largest); 0 if empty.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}
inline double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

}  // namespace fais::bench
