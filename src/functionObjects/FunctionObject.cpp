#include "functionObjects/FunctionObject.hpp"

#include <cmath>

namespace sph {

FunctionObject::FunctionObject(const std::string& name, const Dictionary& dict,
                               const FunctionObjectContext& ctx)
    : name_(name), ctx_(ctx) {
  interval_ = dict.getScalarOr("writeInterval", 0.0);
  if (interval_ < 0) dict.error("writeInterval", "expected a sampling interval >= 0 [s] (0: every step)");
}

bool FunctionObject::due(double time) const {
  return time + 1e-12 * std::max(1.0, std::abs(time)) >= nextTime_;
}

void FunctionObject::step(const ParticleStore& ps, double time) {
  if (!due(time)) return;
  sample(ps, time);
  if (interval_ > 0) nextTime_ = (std::floor(time / interval_ + 1e-9) + 1) * interval_;
}

std::filesystem::path FunctionObject::outputDir() const {
  const auto dir = ctx_.caseRoot / "postProcessing" / name_ / ctx_.startTimeName;
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<std::unique_ptr<FunctionObject>> FunctionObject::readAll(const Dictionary& controlDict,
                                                                     const FunctionObjectContext& ctx) {
  std::vector<std::unique_ptr<FunctionObject>> all;
  const Dictionary* fns = controlDict.isDict("functions") ? controlDict.subDictPtr("functions") : nullptr;
  if (!fns) return all;
  for (const std::string& key : fns->keys()) {
    if (!fns->isDict(key)) fns->error(key, "expected a function object dictionary { type TYPE; ... }");
    const Dictionary& d = fns->subDict(key);
    if (!d.getBoolOr("enabled", true)) continue;  // as OpenFOAM: kept for postProcess -func
    const std::string type = d.getWord("type");
    if (!Selector::instance().has(type))
      d.error("type",
              "Unknown function object '" + type + "'; valid: " + joinNames(Selector::instance().names()));
    all.push_back(Selector::instance().create(type, "function object", key, d, ctx));
  }
  return all;
}

}  // namespace sph
