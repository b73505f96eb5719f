#pragma once
// What the scheme needs from a domain decomposition (DESIGN §6): the halo of ghosts that
// neighbours' particles stand for, kept up to date before each stage whose result a neighbour
// reads, and the reductions that make dt and the re-sort decision global. The MPI
// implementation is parallel/HaloExchange; a serial run has none.
//
// The plan (which owned particles go where) is built in rebuild(), apart from the data
// movement of the updates, in the manner of Cabana's Halo and Distributor.
#include <cstdint>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

class GhostExchange {
 public:
  virtual ~GhostExchange() = default;
  // Drops the ghosts, sends owned particles that left this subdomain to their new owner
  // (migration, all fields), then appends as ghosts (ps.ghosts) every other process's
  // particles within `width` of this subdomain.
  virtual void rebuild(ParticleStore& ps, double width) = 0;
  // After the store was re-sorted: new element i is old element order[i].
  virtual void reorder(const std::vector<std::uint32_t>& order) = 0;
  // Owners' positions, velocities and densities to the ghosts.
  virtual void updateKinematics(ParticleStore& ps) = 0;
  // Owners' pressures and densities to the ghosts (after the boundary pass of Eq. 13-15).
  virtual void updatePressure(ParticleStore& ps) = 0;
  // Owners' values of further per-particle arrays (a model's fields: correction matrices,
  // stresses, eddy viscosity) to the ghosts; each array has one entry per particle of ps.
  virtual void updateFields(ParticleStore& ps, const std::vector<std::vector<real>*>& fields) = 0;
  // In place over all processes.
  virtual void maxAll(double* values, int n) = 0;
  virtual std::uint64_t sumAll(std::uint64_t value) = 0;
  // Wall time spent communicating so far [s].
  virtual double seconds() const = 0;
};

}  // namespace sph
