#pragma once
// The class posterior of a mixture classifier from its component terms, written once over a
// lane type V (double-like scalar lane or four-double AVX2 lane) so that four voxels at a time
// give each the bits it gets alone. Included by MixtureClassifier.cpp and MixtureAvx2.cpp only.

#include <cstddef>
#include <limits>

#include "core/common/LaneMath.h"

namespace lidarscope::core::lanes {

/// term(t) = log prior_c + log w_cm N_cm(x) as a lane, class by class: class c's components are
/// [classStart[c], classStart[c + 1]) (read twice, so a cheap load). With T the largest term, class
/// c scores the sum of e^(t - T) over its components (its prior times likelihood, over e^T); `best`
/// is the first class of the highest score (as a lane value) and `confidence` that score over their
/// total. One exp per component and no log. Terms more than 40 below T (e^-40 = 4e-18) add nothing
/// a double could hold, so they add zero.
template <typename V, typename Term>
void classPosterior(Term&& term, const std::size_t* classStart, std::size_t classes, V& best,
                    V& confidence) {
  V top = V(-std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < classStart[classes]; ++t) {
    const V value = term(t);
    top = select(top < value, value, top);  // std::max(top, t), NaN kept out alike
  }
  V bestScore = V(0.0);
  V total = V(0.0);
  best = V(0.0);
  for (std::size_t c = 0; c < classes; ++c) {
    V score = V(0.0);
    for (std::size_t t = classStart[c]; t < classStart[c + 1]; ++t) {
      const V d = term(t) - top;
      // The clamp keeps exp's argument in its domain (-inf, NaN); those lanes add zero.
      score = score + select(d > V(-40.0), expNonPositive(maxOf(d, V(-41.0))), V(0.0));
    }
    total = total + score;
    if (c == 0) {
      bestScore = score;
    } else {
      const auto better = score > bestScore;
      bestScore = select(better, score, bestScore);
      best = select(better, V(static_cast<double>(c)), best);
    }
  }
  confidence = bestScore / total;
}

}  // namespace lidarscope::core::lanes
