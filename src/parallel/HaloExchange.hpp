#pragma once
// The halo and the migration of a decomposed run over Open MPI (DESIGN §6), and the ghost
// images of periodic boundaries (also in a serial run: one process, no MPI), implementing
// the scheme's GhostExchange. rebuild() builds the plans (who sends which owned particles where:
// the export lists), then moves whole particles; the updates reuse the plans and move only
// the fields a stage changed, in one sparse exchange with the neighbouring processes.
//
// Re-balancing: at a rebuild, if the largest particle count passes rebalanceThreshold times
// the mean, the boxes are cut anew (the decomposition method of decomposeParDict) and the
// log says so.
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "boundary/Periodicity.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/DecompositionMethod.hpp"
#include "parallel/Subdomains.hpp"
#include "sph/GhostExchange.hpp"

namespace sph {

class HaloExchange final : public GhostExchange {
 public:
  HaloExchange(const Communicator& comm, Subdomains boxes, const DecompositionSettings& settings,
               std::unique_ptr<DecompositionMethod> method, const Periodicity& periodic = {});

  void rebuild(ParticleStore& ps, double width) override;
  void reorder(const std::vector<std::uint32_t>& order) override;
  void updateKinematics(ParticleStore& ps) override;
  void updatePressure(ParticleStore& ps) override;
  void updateFields(ParticleStore& ps, const std::vector<std::vector<real>*>& fields) override;
  void maxAll(double* v, int n) override;
  std::uint64_t sumAll(std::uint64_t v) override;
  double seconds() const override { return seconds_; }

  const Subdomains& subdomains() const { return sub_; }
  std::uint64_t bytesSent() const { return bytesSent_; }    // halo updates and rebuilds, this process
  std::uint64_t rebalances() const { return rebalances_; }  // times the boxes were cut anew
  std::uint64_t migrated() const { return migrated_; }      // particles sent away by migration

 private:
  void migrate(ParticleStore& ps);
  void maybeRebalance(ParticleStore& ps);
  template <class Pack, class Unpack>
  void update(const ParticleStore& ps, Pack&& pack, Unpack&& unpack, std::size_t bytesPerParticle);

  Communicator comm_;
  Subdomains sub_;
  DecompositionSettings settings_;
  std::unique_ptr<DecompositionMethod> method_;
  // Box r clipped to the period in periodic directions (the boxes tile all space).
  Box clipped(int r) const;
  // Adds the periodic image shifts to the positions of a message (array-major x, y, z blocks
  // of n entries, or whole records of rb bytes when rb > 0).
  void shiftPositions(std::size_t r, char* data, std::size_t rb) const;

  Periodicity periodic_;
  std::vector<Vec3> shifts_;                          // image shifts, zero first
  std::vector<std::vector<std::uint8_t>> sendShift_;  // per process: the shift of each export
  std::vector<std::vector<std::uint32_t>> sendIdx_;   // per process: owned particles it sees
  std::vector<std::vector<std::uint32_t>> recvIdx_;   // per process: where its ghosts are here
  std::vector<std::uint32_t> inverse_;
  std::vector<std::vector<char>> sendBuffers_;  // update(): per process, reused
  std::vector<std::uint64_t> expectedBytes_;
  std::size_t ghosts_ = 0;  // ghosts the plan put in the store
  double seconds_ = 0;
  std::uint64_t bytesSent_ = 0, rebalances_ = 0, migrated_ = 0;
};

}  // namespace sph
