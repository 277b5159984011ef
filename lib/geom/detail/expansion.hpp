// Exact floating-point expansion arithmetic (Shewchuk 1997, "Adaptive precision floating-point
// arithmetic and fast robust geometric predicates", sections 2.4-2.8), used by the exact
// fallback paths of the predicates.
//
// An expansion is a sum of doubles x_0 + x_1 + ... + x_{n-1}, stored in increasing order of
// magnitude, nonoverlapping (and, as produced here, strongly nonoverlapping), with no zero
// components; its value is represented exactly and its sign is the sign of its largest
// (last) component. The empty expansion is zero.
//
// The error-free transformations below (two_sum, two_product with Dekker's split) are exact only
// when every operation is rounded on its own, round-to-nearest-even, and nothing overflows or
// underflows. Include this header only from translation units compiled with -ffp-contract=off
// (lib/geom does that); std::fma is deliberately not used.
//
// Cost: sum is O(m + n), scale is O(n), product is O(m n log) in the worst case; components are
// zero-eliminated, so inputs with few significant bits (integers, grid points) stay short.
#pragma once

#include <cstddef>
#include <vector>

namespace tetfront::detail {

// x + y == a + b exactly, x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  const double b_roundoff = b - b_virtual;
  const double a_roundoff = a - a_virtual;
  y = a_roundoff + b_roundoff;
}

// x + y == a + b exactly, requires |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  y = b - b_virtual;
}

// x + y == a - b exactly.
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  const double b_roundoff = b_virtual - b;
  const double a_roundoff = a - a_virtual;
  y = a_roundoff + b_roundoff;
}

// Dekker's split: a == hi + lo, each half has at most 26 significant bits.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1 for the 53-bit significand
  const double c = kSplitter * a;
  const double a_big = c - a;
  hi = c - a_big;
  lo = a - hi;
}

// x + y == a * b exactly, x = fl(a * b), with b already split into b_hi + b_lo.
inline void two_product_presplit(double a, double b, double b_hi, double b_lo, double& x, double& y) {
  x = a * b;
  double a_hi, a_lo;
  split(a, a_hi, a_lo);
  const double err1 = x - (a_hi * b_hi);
  const double err2 = err1 - (a_lo * b_hi);
  const double err3 = err2 - (a_hi * b_lo);
  y = (a_lo * b_lo) - err3;
}

// x + y == a * b exactly.
inline void two_product(double a, double b, double& x, double& y) {
  double b_hi, b_lo;
  split(b, b_hi, b_lo);
  two_product_presplit(a, b, b_hi, b_lo, x, y);
}

// Raw-array kernels on expansions (components in increasing magnitude, nonoverlapping). They are
// inline so that the fixed-size adaptive stages of the predicates compile to straight-line code
// on stack arrays; the caller provides the output room stated for each.

// h = e + f (Fast-Expansion-Sum with zero elimination, Shewchuk Theorem 13: strongly
// nonoverlapping inputs give a strongly nonoverlapping output). Room for n + m components.
inline int sum_zeroelim(const double* e, int n, const double* f, int m, double* h) {
  if (n == 0 || m == 0) {
    const double* src = n == 0 ? f : e;
    const int len = n == 0 ? m : n;
    for (int k = 0; k < len; ++k) h[k] = src[k];
    return len;
  }
  int i = 0, j = 0, len = 0;
  double enow = e[0], fnow = f[0];
  double q;
  // Take the smaller magnitude first (ties to f; any order of equal magnitudes is valid).
  if ((fnow > enow) == (fnow > -enow)) {
    q = enow;
    enow = ++i < n ? e[i] : 0.0;
  } else {
    q = fnow;
    fnow = ++j < m ? f[j] : 0.0;
  }
  double q_new, hh;
  if (i < n && j < m) {
    // The first step may use fast_two_sum: the next component is at least as large as q.
    if ((fnow > enow) == (fnow > -enow)) {
      fast_two_sum(enow, q, q_new, hh);
      enow = ++i < n ? e[i] : 0.0;
    } else {
      fast_two_sum(fnow, q, q_new, hh);
      fnow = ++j < m ? f[j] : 0.0;
    }
    q = q_new;
    if (hh != 0.0) h[len++] = hh;
    while (i < n && j < m) {
      if ((fnow > enow) == (fnow > -enow)) {
        two_sum(q, enow, q_new, hh);
        enow = ++i < n ? e[i] : 0.0;
      } else {
        two_sum(q, fnow, q_new, hh);
        fnow = ++j < m ? f[j] : 0.0;
      }
      q = q_new;
      if (hh != 0.0) h[len++] = hh;
    }
  }
  for (; i < n; ++i) {
    two_sum(q, e[i], q_new, hh);
    q = q_new;
    if (hh != 0.0) h[len++] = hh;
  }
  for (; j < m; ++j) {
    two_sum(q, f[j], q_new, hh);
    q = q_new;
    if (hh != 0.0) h[len++] = hh;
  }
  if (q != 0.0) h[len++] = q;
  return len;
}

// h = e * b (Scale-Expansion with zero elimination, Theorem 19). Room for 2 n components.
inline int scale_zeroelim(const double* e, int n, double b, double* h) {
  if (n == 0 || b == 0.0) return 0;
  double b_hi, b_lo;
  split(b, b_hi, b_lo);
  double q, hh;
  int len = 0;
  two_product_presplit(e[0], b, b_hi, b_lo, q, hh);
  if (hh != 0.0) h[len++] = hh;
  for (int i = 1; i < n; ++i) {
    double product_hi, product_lo, sum;
    two_product_presplit(e[i], b, b_hi, b_lo, product_hi, product_lo);
    two_sum(q, product_lo, sum, hh);
    if (hh != 0.0) h[len++] = hh;
    fast_two_sum(product_hi, sum, q, hh);
    if (hh != 0.0) h[len++] = hh;
  }
  if (q != 0.0) h[len++] = q;
  return len;
}

// The same value in (usually far) fewer components (Shewchuk's Compress, Theorem 23): the
// output is nonadjacent, hence strongly nonoverlapping, with no zeros. h may alias e; room n.
inline int compress(const double* e, int n, double* h) {
  if (n == 0) return 0;
  int bottom = n - 1;
  double big = e[bottom];
  for (int k = n - 2; k >= 0; --k) {
    double big_new, small;
    fast_two_sum(big, e[k], big_new, small);
    if (small != 0.0) {
      h[bottom--] = big_new;
      big = small;
    } else {
      big = big_new;
    }
  }
  int top = 0;
  for (int k = bottom + 1; k < n; ++k) {
    double big_new, small;
    fast_two_sum(h[k], big, big_new, small);
    if (small != 0.0) h[top++] = small;
    big = big_new;
  }
  if (big != 0.0) h[top++] = big;
  return top;
}

// x == a * a exactly as x1 + x0 (one split instead of two).
inline void square(double a, double& x1, double& x0) {
  x1 = a * a;
  double a_hi, a_lo;
  split(a, a_hi, a_lo);
  const double err1 = x1 - (a_hi * a_hi);
  const double err3 = err1 - ((a_hi + a_hi) * a_lo);
  x0 = (a_lo * a_lo) - err3;
}

// h = a * b - c * d exactly: two error-free products and Shewchuk's Two-Two-Diff, four
// components (possibly zero; the kernels above accept zeros in their inputs).
inline void two_by_two_minor(double a, double b, double c, double d, double* h) {
  double p1, p0, q1, q0;
  two_product(a, b, p1, p0);
  two_product(c, d, q1, q0);
  double i, j, zero, x0;
  two_diff(p0, q0, i, x0);
  two_sum(p1, i, j, zero);
  h[0] = x0;
  double k;
  two_diff(zero, q1, k, h[1]);
  two_sum(j, k, h[3], h[2]);
}

// h = e * f: the sum of f scaled by each component of e, accumulated in h and `scratch` (each
// with room for 2 n m components). Put the shorter operand first: it sets the number of passes.
inline int product_zeroelim(const double* e, int n, const double* f, int m, double* h, double* scratch) {
  if (n == 0 || m == 0) return 0;
  double* acc = h;
  double* other = scratch;
  int len = scale_zeroelim(f, m, e[0], acc);
  for (int k = 1; k < n; ++k) {
    // The scaled copy sits in `other` just past where the sum may write: after consuming i
    // components of acc and j of scaled, sum_zeroelim has written at most i + j - 1 <= len + j - 1
    // outputs, short of scaled[j] at offset len + j, so no unread input is overwritten.
    double* scaled = other + len;
    const int scaled_len = scale_zeroelim(f, m, e[k], scaled);
    len = sum_zeroelim(acc, len, scaled, scaled_len, other);
    double* t = acc;
    acc = other;
    other = t;
  }
  if (acc != h)
    for (int k = 0; k < len; ++k) h[k] = acc[k];
  return len;
}

// Sign of an expansion (the sign of its largest component) and a double approximation.
inline int expansion_sign(const double* e, int n) { return n == 0 ? 0 : (e[n - 1] > 0.0 ? 1 : -1); }
inline double expansion_estimate(const double* e, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += e[k];
  return s;
}

// An exact value as an expansion. Value semantics. Components live in an inline buffer (no
// allocation for the sizes that near-degenerate input produces) and spill to the heap beyond.
class Expansion {
 public:
  Expansion() = default;
  explicit Expansion(double a) {
    if (a != 0.0) inline_[size_++] = a;
  }

  static Expansion difference(double a, double b);  // exactly a - b
  static Expansion product(double a, double b);     // exactly a * b

  friend Expansion operator+(const Expansion& e, const Expansion& f);
  friend Expansion operator-(const Expansion& e, const Expansion& f);
  friend Expansion operator-(const Expansion& e);
  friend Expansion operator*(const Expansion& e, double b);
  friend Expansion operator*(const Expansion& e, const Expansion& f);

  // -1, 0 or +1: the sign of the exact value.
  int sign() const { return size_ == 0 ? 0 : (data()[size_ - 1] > 0.0 ? 1 : -1); }
  // The components, smallest magnitude first.
  std::vector<double> terms() const { return {data(), data() + size_}; }
  std::size_t size() const { return size_; }
  // A double approximation (the sum of the components, largest last).
  double estimate() const;

 private:
  static constexpr std::size_t kInline = 40;

  const double* data() const { return heap_.empty() ? inline_ : heap_.data(); }
  double* data() { return heap_.empty() ? inline_ : heap_.data(); }
  // Room for n components in a fresh expansion.
  double* storage(std::size_t n) {
    if (n > kInline) heap_.resize(n);
    return data();
  }

  double inline_[kInline];
  std::vector<double> heap_;
  std::size_t size_ = 0;
};

}  // namespace tetfront::detail
