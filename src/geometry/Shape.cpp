#include "geometry/Shape.hpp"

namespace sph {

std::unique_ptr<Shape> Shape::create(const Dictionary& d, const LatticeContext& ctx) {
  const std::string type = d.getWord("type");
  if (!Selector::instance().has(type))
    d.error("type",
            "Unknown geometry type '" + type + "'; valid: " + joinNames(Selector::instance().names()));
  return Selector::instance().create(type, "geometry type", d, ctx);
}

}  // namespace sph
