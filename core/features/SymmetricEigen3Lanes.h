#pragma once
// The solver of SymmetricEigen3.h written once over a lane type V: double (one matrix) or a
// four-double AVX2 vector (four matrices). Branches are selects, so every lane runs the same
// operations and both paths give the same bits. Included by SymmetricEigen3.cpp and
// SymmetricEigen3Avx2.cpp only.
//
// V provides + - * /, comparisons giving a mask M, and the free functions
// sqrtOf(V), absOf(V), minOf(V, V), maxOf(V, V), select(M, V, V) (a where M, else b), V(double).

namespace lidarscope::core::lanes {

template <typename V>
struct Vec3 {
  V x, y, z;
};

template <typename V>
Vec3<V> cross(const Vec3<V>& a, const Vec3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <typename V>
V dot(const Vec3<V>& a, const Vec3<V>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <typename V, typename M>
Vec3<V> select3(const M& m, const Vec3<V>& a, const Vec3<V>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

template <typename V>
Vec3<V> scaled(const Vec3<V>& a, const V& s) {
  return {a.x * s, a.y * s, a.z * s};
}

template <typename V>
struct Matrix {
  V xx, xy, xz, yy, yz, zz;
  Vec3<V> apply(const Vec3<V>& v) const {
    return {xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z,
            xz * v.x + yz * v.y + zz * v.z};
  }
};

template <typename V>
struct Result {
  V values[3];
  Vec3<V> e0, e2;
};

/// 2 cos(acos(r) / 3) for r in [0, 1], the largest root of x^3 - 3x - 2r = 0, in [sqrt 3, 2]: a
/// quadratic start (error below 2e-3), then two Halley steps (cubic convergence).
template <typename V>
V largestRoot(const V& r) {
  V x = V(1.7320508075688772) + r * (V(1.0 / 3.0) - V(0.0653841409022105) * r);
  for (int step = 0; step < 2; ++step) {
    const V x2 = x * x;
    const V f = (x2 - V(3.0)) * x - V(2.0) * r;
    const V d1 = V(3.0) * (x2 - V(1.0));
    x = x - V(2.0) * f * d1 / (V(2.0) * d1 * d1 - V(6.0) * x * f);
  }
  return x;
}

/// Unit v with (A - l I) v = 0 for a simple eigenvalue l: the longest cross product of two rows
/// of A - l I (the x axis when all vanish).
template <typename V>
Vec3<V> kernelOf(const Matrix<V>& a, const V& l) {
  const Vec3<V> r0{a.xx - l, a.xy, a.xz};
  const Vec3<V> r1{a.xy, a.yy - l, a.yz};
  const Vec3<V> r2{a.xz, a.yz, a.zz - l};
  const Vec3<V> c01 = cross(r0, r1);
  const Vec3<V> c02 = cross(r0, r2);
  const Vec3<V> c12 = cross(r1, r2);
  const V n01 = dot(c01, c01);
  const V n02 = dot(c02, c02);
  const V n12 = dot(c12, c12);
  const auto take02 = n02 > n01;
  Vec3<V> best = select3(take02, c02, c01);
  V norm2 = select(take02, n02, n01);
  const auto take12 = n12 > norm2;
  best = select3(take12, c12, best);
  norm2 = select(take12, n12, norm2);
  const auto found = norm2 > V(0.0);
  const V scale = V(1.0) / sqrtOf(select(found, norm2, V(1.0)));
  return select3(found, scaled(best, scale), Vec3<V>{V(1.0), V(0.0), V(0.0)});
}

/// A unit vector orthogonal to the unit vector v.
template <typename V>
Vec3<V> orthogonalTo(const Vec3<V>& v) {
  const auto useXy = absOf(v.x) > absOf(v.z);
  const V a = select(useXy, v.x, v.y);  // (-b, a) in the chosen coordinate pair
  const V b = select(useXy, v.y, v.z);
  const V scale = V(1.0) / sqrtOf(a * a + b * b);
  const V first = V(0.0) - b * scale;
  const V second = a * scale;
  return {select(useXy, first, V(0.0)), select(useXy, second, first),
          select(useXy, V(0.0), second)};
}

/// The shifted, scaled problem: A = q I + p B with B's eigenvalues the roots x0 >= x1 >= x2 of
/// x^3 - 3x - 2r = 0; spread is false when A = q I (then p and the roots are placeholders).
template <typename V, typename M>
struct Cubic {
  V q, p, x0, x1, x2;
  M spread;
  M firstSeparated;  ///< x0 is farther from x1 than x2 is (else x2 is the separated root)
};

template <typename V>
auto cubicOf(const Matrix<V>& a) {
  const V q = (a.xx + a.yy + a.zz) / V(3.0);
  const V b0 = a.xx - q;
  const V b1 = a.yy - q;
  const V b2 = a.zz - q;
  const V p2 =
      (b0 * b0 + b1 * b1 + b2 * b2 + V(2.0) * (a.xy * a.xy + a.xz * a.xz + a.yz * a.yz)) / V(6.0);
  const auto spread = p2 > V(0.0);
  const V safeP2 = select(spread, p2, V(1.0));
  const V p = sqrtOf(safeP2);
  const V det = b0 * (b1 * b2 - a.yz * a.yz) - a.xy * (a.xy * b2 - a.yz * a.xz) +
                a.xz * (a.xy * a.yz - b1 * a.xz);
  const V r = minOf(V(1.0), maxOf(V(-1.0), det / (V(2.0) * safeP2 * p)));
  // The root far from the other two is simple and converges fast; which end it is follows from
  // the sign of r. The other two come from the quadratic left after dividing it out.
  const V y = largestRoot(absOf(r));
  const V s = sqrtOf(maxOf(V(0.0), V(12.0) - V(3.0) * y * y));
  const auto positive = r >= V(0.0);
  const V x0 = select(positive, y, V(0.5) * (y + s));
  const V x1 = select(positive, V(0.5) * (s - y), V(0.5) * (y - s));
  const V x2 = select(positive, V(0.0) - V(0.5) * (s + y), V(0.0) - y);
  return Cubic<V, decltype(spread)>{q, p, x0, x1, x2, spread, (x0 - x1) >= (x1 - x2)};
}

/// The smallest eigenvalue alone, from the cubic: exact to rounding when it is the separated
/// one; else a deflated root, as accurate as Eigen's closed form (about 1e-9 of l0 at worst).
template <typename V>
V smallestValue(const Matrix<V>& a) {
  const auto c = cubicOf(a);
  return select(c.spread, c.q + c.p * c.x2, c.q);
}

template <typename V>
Result<V> decompose(const Matrix<V>& a) {
  Result<V> out;
  const auto c = cubicOf(a);
  const V& q = c.q;
  const auto& spread = c.spread;
  const auto& firstSeparated = c.firstSeparated;
  const V separated = q + c.p * select(firstSeparated, c.x0, c.x2);
  const Vec3<V> v = kernelOf(a, separated);
  // The other two from A restricted to the plane orthogonal to v (basis u, w).
  const Vec3<V> u = orthogonalTo(v);
  const Vec3<V> w = cross(v, u);
  const Vec3<V> au = a.apply(u);
  const Vec3<V> aw = a.apply(w);
  const V m00 = dot(u, au);
  const V m01 = dot(u, aw);
  const V m11 = dot(w, aw);
  const V half = V(0.5) * (m00 - m11);
  const V radius = sqrtOf(half * half + m01 * m01);
  const V mid = V(0.5) * (m00 + m11);
  const V larger = mid + radius;
  const V smaller = mid - radius;
  // The plane's eigenvector for mu: (m01, mu - m00) or (mu - m11, m01), the longer.
  const V mu = select(firstSeparated, smaller, larger);
  const V c0a = m01;
  const V c1a = mu - m00;
  const V c0b = mu - m11;
  const V c1b = m01;
  const auto takeB = (c0a * c0a + c1a * c1a) < (c0b * c0b + c1b * c1b);
  V c0 = select(takeB, c0b, c0a);
  V c1 = select(takeB, c1b, c1a);
  const V n2 = c0 * c0 + c1 * c1;
  const auto defined = n2 > V(0.0);  // else the plane is an eigenspace: any direction in it
  const V cs = V(1.0) / sqrtOf(select(defined, n2, V(1.0)));
  c0 = select(defined, c0 * cs, V(1.0));
  c1 = select(defined, c1 * cs, V(0.0));
  const Vec3<V> inPlane{c0 * u.x + c1 * w.x, c0 * u.y + c1 * w.y, c0 * u.z + c1 * w.z};

  out.values[0] = select(firstSeparated, separated, larger);
  out.values[1] = select(firstSeparated, minOf(larger, separated), maxOf(smaller, separated));
  out.values[2] = select(firstSeparated, smaller, separated);
  out.e0 = select3(firstSeparated, v, inPlane);
  out.e2 = select3(firstSeparated, inPlane, v);
  // A = q I: every direction is an eigenvector.
  for (auto& value : out.values) value = select(spread, value, q);
  out.e0 = select3(spread, out.e0, Vec3<V>{V(1.0), V(0.0), V(0.0)});
  out.e2 = select3(spread, out.e2, Vec3<V>{V(0.0), V(0.0), V(1.0)});
  return out;
}

}  // namespace lidarscope::core::lanes
