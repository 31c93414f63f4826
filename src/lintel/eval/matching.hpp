#pragma once
// Helpers shared by the evaluators: greedy one-to-one matching and medians.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace lintel::eval {

/// A possible pairing of detection `detected` with ground-truth element `truth` at `cost`.
struct MatchCandidate {
  double cost;
  std::size_t detected, truth;
};

/// Greedy one-to-one assignment by increasing cost; ties go to the lower indices, so the result
/// does not depend on the order of the candidates.
inline std::vector<std::pair<std::size_t, std::size_t>> greedyAssign(
    std::vector<MatchCandidate> candidates) {
  std::sort(candidates.begin(), candidates.end(),
            [](const MatchCandidate& a, const MatchCandidate& b) {
              return std::tie(a.cost, a.detected, a.truth) < std::tie(b.cost, b.detected, b.truth);
            });
  std::vector<bool> used_detected, used_truth;
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const MatchCandidate& c : candidates) {
    if (used_detected.size() <= c.detected) used_detected.resize(c.detected + 1, false);
    if (used_truth.size() <= c.truth) used_truth.resize(c.truth + 1, false);
    if (used_detected[c.detected] || used_truth[c.truth]) continue;
    used_detected[c.detected] = used_truth[c.truth] = true;
    out.emplace_back(c.detected, c.truth);
  }
  return out;
}

/// num / den; NaN (not measured, see kNotMeasured) when there is nothing to count: den == 0.
inline double ratio(int num, int den) {
  return den ? static_cast<double>(num) / den : std::numeric_limits<double>::quiet_NaN();
}

/// The median of `v`; NaN (not measured) when empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace lintel::eval
