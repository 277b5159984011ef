// Expansion sum, scaling and product with zero elimination (Shewchuk 1997: Fast-Expansion-Sum,
// Theorem 13, and Scale-Expansion, Theorem 19). Both keep strongly nonoverlapping inputs strongly
// nonoverlapping under round-to-nearest-even, which is what makes chaining them exact.
// Compiled with -ffp-contract=off (see lib/geom/CMakeLists.txt).
#include "geom/detail/expansion.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

namespace tetfront::detail {
namespace {

// h = e + f. Merges the components by increasing magnitude, then runs one pass of two_sum
// carrying the running approximation Q upwards; the roundoffs (non-zero ones only) are the
// output components, Q is the last one.
std::vector<double> fast_expansion_sum_zeroelim(const std::vector<double>& e, const std::vector<double>& f) {
  if (e.empty()) return f;
  if (f.empty()) return e;
  std::vector<double> merged;
  merged.reserve(e.size() + f.size());
  std::size_t i = 0, j = 0;
  while (i < e.size() && j < f.size()) {
    // Ties go to e; any order of equal magnitudes is valid for the theorem.
    if (std::fabs(f[j]) > std::fabs(e[i])) {
      merged.push_back(e[i++]);
    } else {
      merged.push_back(f[j++]);
    }
  }
  while (i < e.size()) merged.push_back(e[i++]);
  while (j < f.size()) merged.push_back(f[j++]);

  std::vector<double> h;
  h.reserve(merged.size());
  double q = merged[0];
  double q_new, hh;
  // The first step may use fast_two_sum: |merged[1]| >= |merged[0]|.
  fast_two_sum(merged[1], q, q_new, hh);
  q = q_new;
  if (hh != 0.0) h.push_back(hh);
  for (std::size_t k = 2; k < merged.size(); ++k) {
    two_sum(q, merged[k], q_new, hh);
    q = q_new;
    if (hh != 0.0) h.push_back(hh);
  }
  if (q != 0.0) h.push_back(q);
  return h;
}

// h = e * b.
std::vector<double> scale_expansion_zeroelim(const std::vector<double>& e, double b) {
  std::vector<double> h;
  if (e.empty() || b == 0.0) return h;
  h.reserve(2 * e.size());
  double b_hi, b_lo;
  split(b, b_hi, b_lo);
  double q, hh;
  two_product_presplit(e[0], b, b_hi, b_lo, q, hh);
  if (hh != 0.0) h.push_back(hh);
  for (std::size_t i = 1; i < e.size(); ++i) {
    double product_hi, product_lo, sum;
    two_product_presplit(e[i], b, b_hi, b_lo, product_hi, product_lo);
    two_sum(q, product_lo, sum, hh);
    if (hh != 0.0) h.push_back(hh);
    fast_two_sum(product_hi, sum, q, hh);
    if (hh != 0.0) h.push_back(hh);
  }
  if (q != 0.0) h.push_back(q);
  return h;
}

}  // namespace

Expansion Expansion::difference(double a, double b) {
  Expansion r;
  double x, y;
  two_diff(a, b, x, y);
  if (y != 0.0) r.terms_.push_back(y);
  if (x != 0.0) r.terms_.push_back(x);
  return r;
}

Expansion Expansion::product(double a, double b) {
  Expansion r;
  double x, y;
  two_product(a, b, x, y);
  if (y != 0.0) r.terms_.push_back(y);
  if (x != 0.0) r.terms_.push_back(x);
  return r;
}

Expansion operator+(const Expansion& e, const Expansion& f) {
  Expansion r;
  r.terms_ = fast_expansion_sum_zeroelim(e.terms_, f.terms_);
  return r;
}

Expansion operator-(const Expansion& e) {
  Expansion r = e;
  for (double& t : r.terms_) t = -t;
  return r;
}

Expansion operator-(const Expansion& e, const Expansion& f) { return e + (-f); }

Expansion operator*(const Expansion& e, double b) {
  Expansion r;
  r.terms_ = scale_expansion_zeroelim(e.terms_, b);
  return r;
}

// Sum of e scaled by each component of f, added pairwise (a balanced tree keeps the sums short
// while they are combined).
Expansion operator*(const Expansion& e, const Expansion& f) {
  if (e.terms_.empty() || f.terms_.empty()) return Expansion{};
  std::vector<Expansion> partial;
  partial.reserve(f.terms_.size());
  for (double b : f.terms_) partial.push_back(e * b);
  while (partial.size() > 1) {
    std::vector<Expansion> next;
    next.reserve((partial.size() + 1) / 2);
    for (std::size_t k = 0; k + 1 < partial.size(); k += 2) next.push_back(partial[k] + partial[k + 1]);
    if (partial.size() % 2 == 1) next.push_back(partial.back());
    partial = std::move(next);
  }
  return partial[0];
}

double Expansion::estimate() const {
  double s = 0.0;
  for (double t : terms_) s += t;
  return s;
}

}  // namespace tetfront::detail
