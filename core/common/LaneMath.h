#pragma once
// Functions written once over a lane type (core/common/Lane1.h, Lane4Avx2.h) so that the scalar
// and the four-lane paths give the same bits: the libm ones differ between a scalar call and a
// vector one, and a classifier that runs four voxels at a time must give each the bits it would
// get alone.

namespace lidarscope::core::lanes {

/// e^d for d in [-700, 0], within 2 ulp of the exact value: d = n ln 2 + r with |r| <= ln 2 / 2
/// (ln 2 in two parts, so n ln2Hi is exact), e^r by its Taylor series to r^13 / 13! (the next
/// term is below 4e-18 relative), times 2^n.
template <typename V>
V expNonPositive(V d) {
  constexpr double kLog2E = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 32 significant bits
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const V n = roundOf(d * V(kLog2E));
  const V r = (d - n * V(kLn2Hi)) - n * V(kLn2Lo);
  constexpr double kInverseFactorial[14] = {1.0,
                                            1.0,
                                            1.0 / 2,
                                            1.0 / 6,
                                            1.0 / 24,
                                            1.0 / 120,
                                            1.0 / 720,
                                            1.0 / 5040,
                                            1.0 / 40320,
                                            1.0 / 362880,
                                            1.0 / 3628800,
                                            1.0 / 39916800,
                                            1.0 / 479001600,
                                            1.0 / 6227020800};
  V p = V(kInverseFactorial[13]);
  for (int k = 12; k >= 0; --k) {
    p = p * r + V(kInverseFactorial[k]);
  }
  return p * powerOfTwo(n);
}

}  // namespace lidarscope::core::lanes
