#pragma once
// The compiled pair-loop combinations (listed in BuiltSchemes.cpp, the one place to add one).
#include <memory>
#include <string>
#include <vector>

#include "sph/ForceModel.hpp"

namespace sph {

// Names as SchemeSettings::combinationName() spells them, in build order.
std::vector<std::string> builtForceModelNames();
// nullptr when `name` is not built.
std::unique_ptr<ForceModel> makeForceModel(const std::string& name, const PairParams& params);

}  // namespace sph
