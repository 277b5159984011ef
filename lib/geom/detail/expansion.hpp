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
