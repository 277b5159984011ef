#include "front/detail/chebyshev.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tetfront::front_detail {

Chebyshev chebyshev_centre(const std::vector<Vec3>& normals, const std::vector<double>& offsets, const Box3& box) {
  const std::size_t planes = normals.size();
  const std::size_t rows = planes + 3;  // the planes, then x_j <= hi_j - lo_j
  const Vec3 lo = box.lo, span = box.hi - box.lo;
  double shift = 0.0;  // M: t = s - M makes (x, s) = 0 feasible
  for (std::size_t k = 0; k < planes; ++k) shift = std::max(shift, dot(normals[k], lo) - offsets[k]);
  shift += 1.0;
  // Dictionary: basic_r = b_r - sum_j a_rj nonbasic_j; z = z0 + sum_j c_j nonbasic_j.
  std::vector<std::array<double, 4>> a(rows);
  std::vector<double> b(rows);
  std::vector<std::size_t> basic(rows);
  std::array<std::size_t, 4> nonbasic{0, 1, 2, 3};  // variables 0-2: x, 3: s, 4 + r: slack r
  for (std::size_t k = 0; k < planes; ++k) {
    a[k] = {normals[k].x, normals[k].y, normals[k].z, 1.0};
    b[k] = offsets[k] - dot(normals[k], lo) + shift;
  }
  const double spans[3] = {span.x, span.y, span.z};
  for (int j = 0; j < 3; ++j) {
    a[planes + j] = {0.0, 0.0, 0.0, 0.0};
    a[planes + j][j] = 1.0;
    b[planes + j] = spans[j];
  }
  for (std::size_t r = 0; r < rows; ++r) basic[r] = 4 + r;
  std::array<double, 4> c{0.0, 0.0, 0.0, 1.0};
  double z = 0.0;
  constexpr double kEps = 1e-12;
  for (int pivot = 0; pivot < 1000; ++pivot) {
    int enter = -1;
    for (int j = 0; j < 4; ++j)
      if (c[j] > kEps && (enter < 0 || nonbasic[j] < nonbasic[enter])) enter = j;
    if (enter < 0) break;  // optimal
    std::size_t leave = rows;
    double ratio = HUGE_VAL;
    for (std::size_t r = 0; r < rows; ++r) {
      if (a[r][enter] <= kEps) continue;
      const double q = b[r] / a[r][enter];
      if (q < ratio || (q == ratio && leave < rows && basic[r] < basic[leave])) {
        ratio = q;
        leave = r;
      }
    }
    if (leave == rows) return {};  // unbounded: cannot happen with the box, but be safe
    // Pivot: nonbasic[enter] becomes basic in row `leave`.
    const double piv = a[leave][enter];
    std::array<double, 4> row = a[leave];
    const double rb = b[leave] / piv;
    for (int j = 0; j < 4; ++j) row[j] = j == enter ? 1.0 / piv : row[j] / piv;
    for (std::size_t r = 0; r < rows; ++r) {
      if (r == leave) continue;
      const double f = a[r][enter];
      if (f == 0.0) continue;
      for (int j = 0; j < 4; ++j) a[r][j] = j == enter ? -f * row[j] : a[r][j] - f * row[j];
      b[r] -= f * rb;
    }
    const double fc = c[enter];
    for (int j = 0; j < 4; ++j) c[j] = j == enter ? -fc * row[j] : c[j] - fc * row[j];
    z += fc * rb;
    a[leave] = row;
    b[leave] = rb;
    std::swap(basic[leave], nonbasic[enter]);
  }
  double x[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t r = 0; r < rows; ++r)
    if (basic[r] < 4) x[basic[r]] = b[r];
  return {lo + Vec3{x[0], x[1], x[2]}, z - shift};
}

}  // namespace tetfront::front_detail
