#pragma once
// What decomposeCase reports: particles, load and halo size per subdomain.
#include <ostream>
#include <vector>

#include "io/CaseDirectory.hpp"
#include "parallel/Subdomains.hpp"
#include "particles/ParticleStore.hpp"

namespace sph {

// The owning subdomain of every particle (FatalError if a particle has none).
std::vector<int> ownersOf(const ParticleStore& ps, const Subdomains& sub);
// Halo width the solver will use: 2h + skin, from the file's h and sphProperties' neighbourSkin.
double haloWidthEstimate(const CaseDirectory& cd, const ParticleStore& ps);
void printDecompositionReport(std::ostream& os, const ParticleStore& ps, const Subdomains& sub,
                              const std::vector<int>& owner, double haloWidth);

}  // namespace sph
