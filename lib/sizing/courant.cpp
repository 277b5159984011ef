#include "sizing/courant.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace tetfront {

namespace {

void require_positive(double value, const char* name, const char* hint) {
  if (!(std::isfinite(value) && value > 0.0))
    throw InputError({}, std::string("clustering node: ") + name + " must be finite and > 0, got " +
                             std::to_string(value),
                     hint);
}

}  // namespace

double courant_spacing(double courant, double gravity, double depth, double time_step) {
  require_positive(courant, "Courant number C", "typical values are 0.5 to 10");
  require_positive(gravity, "gravity g (m/s^2)", "use 9.81");
  require_positive(depth, "water depth h (m)",
                   "the node must lie over water; move it or give its spacing directly");
  require_positive(time_step, "time step dt (s)", "");
  return std::sqrt(gravity * depth) * time_step / courant;
}

}  // namespace tetfront
