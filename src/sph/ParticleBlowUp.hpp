#pragma once
// Raised by Scheme::step when a particle's state is non-finite or its density leaves the
// sanity bounds. The store then holds the last good state (the start of the failing step).
#include <array>
#include <cstdint>
#include <string>

#include "core/Error.hpp"

namespace sph {

class ParticleBlowUp : public FatalError {
 public:
  ParticleBlowUp(const std::string& message, std::uint64_t id, const std::array<double, 3>& position,
                 std::int64_t step)
      : FatalError(message), id_(id), position_(position), step_(step) {}
  std::uint64_t id() const { return id_; }
  const std::array<double, 3>& position() const { return position_; }  // where it went bad
  std::int64_t step() const { return step_; }

 private:
  std::uint64_t id_;
  std::array<double, 3> position_;
  std::int64_t step_;
};

}  // namespace sph
