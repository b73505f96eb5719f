#pragma once
// Run-time selection (DESIGN §9, tier 1): a registry of factories keyed by the dictionary's
// `type` word. A model registers itself with one line in its own source file:
//   SPH_REGISTER(FunctionObject, Probes, "probes");
// An unknown word is an error listing the registered names.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Error.hpp"

namespace sph {

template <class Base, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(Args...)>;

  static Registry& instance() {
    static Registry r;
    return r;
  }
  bool add(const std::string& name, Factory f) {
    factories_[name] = std::move(f);
    return true;
  }
  bool has(const std::string& name) const { return factories_.count(name) != 0; }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& [k, v] : factories_) n.push_back(k);
    return n;
  }
  // `what` names the concern in messages, e.g. "function object".
  std::unique_ptr<Base> create(const std::string& name, const std::string& what, Args... args) const {
    auto it = factories_.find(name);
    if (it == factories_.end())
      throw FatalError("Unknown " + what + " '" + name + "'; valid: " + joinNames(names()));
    return it->second(std::forward<Args>(args)...);
  }

 private:
  std::map<std::string, Factory> factories_;
};

}  // namespace sph

#define SPH_REGISTRY_CAT2(a, b) a##b
#define SPH_REGISTRY_CAT(a, b) SPH_REGISTRY_CAT2(a, b)
// Registers Derived under `name` in Base's registry; Base::Registry must name the registry type.
#define SPH_REGISTER(Base, Derived, name)                                                      \
  static const bool SPH_REGISTRY_CAT(sphRegistered_, __LINE__) = Base::Selector::instance().add( \
      name, [](auto&&... a) -> std::unique_ptr<Base> {                                          \
        return std::make_unique<Derived>(std::forward<decltype(a)>(a)...);                       \
      })
