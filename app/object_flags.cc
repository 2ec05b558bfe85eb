#include "app/object_flags.h"

#include <stdexcept>

#include "objects/catalogue.h"

namespace nasgrasp::app {

ObjectSpec ObjectFromFlags(const std::string& object, const std::string& size, double scale,
                           double mass_kg) {
  if (mass_kg < 0.0) throw std::invalid_argument("--mass must be positive (kg)");
  if (scale < 0.0) throw std::invalid_argument("--scale must be positive");
  ObjectSpec spec = ResolveObject(object, scale, mass_kg);
  if (!size.empty()) {
    if (!spec.primitive) throw std::invalid_argument("--size applies to box, cylinder, sphere only");
    ApplySizeFlag(size, &*spec.primitive);
    spec.grasp_hint->p_OT.z() = RestHeight(*spec.primitive);  // grasp at the new mid-height
  }
  return spec;
}

}  // namespace nasgrasp::app
