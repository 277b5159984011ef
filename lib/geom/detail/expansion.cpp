// The Expansion value type on top of the raw kernels of expansion.hpp (sum_zeroelim:
// Fast-Expansion-Sum, Theorem 13; scale_zeroelim: Scale-Expansion, Theorem 19). Both keep strongly
// nonoverlapping inputs strongly nonoverlapping under round-to-nearest-even, which is what makes
// chaining them exact.
// Compiled with -ffp-contract=off (see lib/geom/CMakeLists.txt).
#include "geom/detail/expansion.hpp"

#include <cmath>

namespace tetfront::detail {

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
  r.size_ = static_cast<std::size_t>(
      sum_zeroelim(e.data(), static_cast<int>(e.size_), f.data(), static_cast<int>(f.size_), h));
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
  r.size_ = static_cast<std::size_t>(scale_zeroelim(e.data(), static_cast<int>(e.size_), b, h));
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
