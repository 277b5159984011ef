#include "pipeline/estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace tetfront {
namespace {

double gib(double bytes) { return bytes / (1024.0 * 1024.0 * 1024.0); }

// Area and volume of one shape.
std::pair<double, double> area_and_volume(const deck::ShapeItem& shape) {
  constexpr double pi = std::numbers::pi;
  if (const auto* box = std::get_if<deck::BoxShape>(&shape.geometry)) {
    const double a = box->max[0] - box->min[0], b = box->max[1] - box->min[1], c = box->max[2] - box->min[2];
    return {2.0 * (a * b + b * c + c * a), a * b * c};
  }
  if (const auto* sphere = std::get_if<deck::SphereShape>(&shape.geometry))
    return {4.0 * pi * sphere->radius * sphere->radius, 4.0 / 3.0 * pi * std::pow(sphere->radius, 3)};
  const auto& cylinder = std::get<deck::CylinderShape>(shape.geometry);
  const double length = std::hypot(cylinder.axis[0], cylinder.axis[1], cylinder.axis[2]);
  const double r = cylinder.radius;
  return {2.0 * pi * r * (r + length), pi * r * r * length};
}

}  // namespace

double SizeEstimate::bytes() const { return tets * kBytesPerTet + facets * kBytesPerFacet; }

std::uint64_t default_memory_limit_bytes() {
  std::uint64_t limit = 0;
  auto take = [&limit](std::uint64_t value) {
    if (value > 0) limit = limit == 0 ? value : std::min(limit, value);
  };
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) take(static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page));
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string text;
  if (cgroup >> text && text != "max") {
    try {
      take(std::stoull(text));
    } catch (const std::exception&) {
    }
  }
  rlimit address_space{};
  if (::getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY)
    take(static_cast<std::uint64_t>(address_space.rlim_cur));
  return limit;
}

SizeEstimate estimate_from_deck(const deck::Deck& deck) {
  SizeEstimate estimate;
  const auto* shapes = std::get_if<std::vector<deck::ShapeItem>>(&deck.domain.source);
  if (shapes == nullptr || !deck.sizing.default_spacing) return estimate;
  double h = *deck.sizing.default_spacing;
  if (deck.sizing.min_spacing) h = std::max(h, *deck.sizing.min_spacing);
  if (deck.sizing.max_spacing) h = std::min(h, *deck.sizing.max_spacing);
  double largest_volume = 0.0;
  for (const deck::ShapeItem& shape : *shapes) {
    const auto [area, volume] = area_and_volume(shape);
    const double surface_h = shape.spacing ? std::min(*shape.spacing, h) : h;
    estimate.facets += kFacetsPerSpacingSquared * area / (surface_h * surface_h);
    largest_volume = std::max(largest_volume, volume);  // the outer shape; cavities are inside it
  }
  estimate.tets = kTetsPerSpacingCubed * largest_volume / (h * h * h);
  return estimate;
}

SizeEstimate estimate_from_field(const OrderedSurface& surface, const SizingField& sizing) {
  SizeEstimate estimate;
  estimate.facets = static_cast<double>(surface.mesh.triangles.size());
  Box3 box;
  for (const Vec3& p : surface.mesh.points) box.add(p);
  constexpr int n = 24;
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 p{box.lo.x + (i + 0.5) / n * (box.hi.x - box.lo.x), box.lo.y + (j + 0.5) / n * (box.hi.y - box.lo.y),
                     box.lo.z + (k + 0.5) / n * (box.hi.z - box.lo.z)};
        sum += std::pow(sizing.spacing_at(p), -3.0);
      }
  estimate.tets = kTetsPerSpacingCubed * std::abs(enclosed_volume(surface)) * sum / (n * n * n);
  return estimate;
}

void check_memory(const deck::Deck& deck, const SizeEstimate& estimate, std::uint64_t limit_bytes,
                  const std::string& when) {
  if (limit_bytes == 0 || !(estimate.bytes() > static_cast<double>(limit_bytes))) return;
  std::string spacing = deck.sizing.default_spacing ? fmt::format("sizing.default {:g}", *deck.sizing.default_spacing)
                                                    : std::string("the surface's facets (sizing.default from_surface)");
  if (deck.sizing.min_spacing) spacing += fmt::format(", sizing.min {:g}", *deck.sizing.min_spacing);
  if (!deck.sizing.clustering.empty() || !deck.sizing.refine.empty())
    spacing += fmt::format(", {} clustering node(s) and {} refine region(s)", deck.sizing.clustering.size(),
                           deck.sizing.refine.size());
  throw InputError(location_in(deck.deck_file.string()),
                   fmt::format("the deck asks for about {:.3g} tets and {:.3g} surface facets ({}), about {:.3g} GiB, "
                               "more than the memory limit of {:.3g} GiB; nothing was meshed",
                               estimate.tets, estimate.facets, when, gib(estimate.bytes()),
                               gib(static_cast<double>(limit_bytes))),
                   fmt::format("the spacing comes from {}: make it coarser, or raise the limit with --max-memory GIB",
                               spacing));
}

}  // namespace tetfront
