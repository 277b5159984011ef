// Expansion sum, scaling and product with zero elimination (Shewchuk 1997: Fast-Expansion-Sum,
// Theorem 13, and Scale-Expansion, Theorem 19). Both keep strongly nonoverlapping inputs strongly
// nonoverlapping under round-to-nearest-even, which is what makes chaining them exact.
// Compiled with -ffp-contract=off (see lib/geom/CMakeLists.txt).
#include "geom/detail/expansion.hpp"

#include <cmath>

namespace tetfront::detail {
namespace {

// h = e + f, h has room for n + m components; returns the length of h. The components of e
// and f are taken in increasing order of magnitude (a merge) and added into a running
// approximation q with two_sum; the non-zero roundoffs are the output, q is the last one.
std::size_t fast_expansion_sum_zeroelim(const double* e, std::size_t n, const double* f, std::size_t m, double* h) {
  std::size_t i = 0, j = 0, len = 0;
  auto next = [&]() {
    // Ties go to f; any order of equal magnitudes is valid for the theorem.
    if (j >= m || (i < n && std::fabs(f[j]) > std::fabs(e[i]))) return e[i++];
    return f[j++];
  };
  double q = next();
  double q_new, hh;
  // The first step may use fast_two_sum: the second component is at least as large.
  fast_two_sum(next(), q, q_new, hh);
  q = q_new;
  if (hh != 0.0) h[len++] = hh;
  while (i < n || j < m) {
    two_sum(q, next(), q_new, hh);
    q = q_new;
    if (hh != 0.0) h[len++] = hh;
  }
  if (q != 0.0) h[len++] = q;
  return len;
}

// h = e * b, h has room for 2 n components; returns the length of h.
std::size_t scale_expansion_zeroelim(const double* e, std::size_t n, double b, double* h) {
  double b_hi, b_lo;
  split(b, b_hi, b_lo);
  double q, hh;
  std::size_t len = 0;
  two_product_presplit(e[0], b, b_hi, b_lo, q, hh);
  if (hh != 0.0) h[len++] = hh;
  for (std::size_t i = 1; i < n; ++i) {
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

}  // namespace

Expansion Expansion::difference(double a, double b) {
  Expansion r;
  double x, y;
  two_diff(a, b, x, y);
  if (y != 0.0) r.inline_[r.size_++] = y;
  if (x != 0.0) r.inline_[r.size_++] = x;
  return r;
}

Expansion Expansion::product(double a, double b) {
  Expansion r;
  double x, y;
  two_product(a, b, x, y);
  if (y != 0.0) r.inline_[r.size_++] = y;
  if (x != 0.0) r.inline_[r.size_++] = x;
  return r;
}

Expansion operator+(const Expansion& e, const Expansion& f) {
  if (e.size_ == 0) return f;
  if (f.size_ == 0) return e;
  Expansion r;
  double* h = r.storage(e.size_ + f.size_);
  r.size_ = fast_expansion_sum_zeroelim(e.data(), e.size_, f.data(), f.size_, h);
  return r;
}

Expansion operator-(const Expansion& e) {
  Expansion r = e;
  double* h = r.data();
  for (std::size_t k = 0; k < r.size_; ++k) h[k] = -h[k];
  return r;
}

Expansion operator-(const Expansion& e, const Expansion& f) { return e + (-f); }

Expansion operator*(const Expansion& e, double b) {
  Expansion r;
  if (e.size_ == 0 || b == 0.0) return r;
  double* h = r.storage(2 * e.size_);
  r.size_ = scale_expansion_zeroelim(e.data(), e.size_, b, h);
  return r;
}

// The sum of e scaled by each component of f, the shorter operand being the one split up.
Expansion operator*(const Expansion& e, const Expansion& f) {
  const Expansion& longer = e.size_ >= f.size_ ? e : f;
  const Expansion& shorter = e.size_ >= f.size_ ? f : e;
  Expansion sum;
  const double* s = shorter.data();
  for (std::size_t k = 0; k < shorter.size_; ++k) sum = sum + longer * s[k];
  return sum;
}

double Expansion::estimate() const {
  double s = 0.0;
  const double* h = data();
  for (std::size_t k = 0; k < size_; ++k) s += h[k];
  return s;
}

}  // namespace tetfront::detail
