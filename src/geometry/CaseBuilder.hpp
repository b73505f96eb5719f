#pragma once
// Builds the initial particle set of a case from system/setupDict (what setupCase does):
// geometry entries applied in order, each as fluid, wall, structure, paddle or cut (see
// docs/geometry.md); hydrostatic initial density (formulas.md (e)); mass rho0·dx^dim; ids unique.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/PhysicalProperties.hpp"
#include "particles/ParticleStore.hpp"

namespace sph {

// One group of particles: an entry, or one plate of a paddle entry (3D: "<entry>_<k>").
struct GroupSummary {
  std::string name, role;
  std::size_t count = 0;
};

struct CaseBuildResult {
  ParticleStore particles;
  std::vector<GroupSummary> groups;
  Vec3 domainMin, domainMax;
  double c0 = 0, Hmax = 0, h = 0;
  std::size_t droppedNearWalls = 0;  // fluid points closer than minWallDistance·dx to a wall
  double minWallDistance = 0;        // in dx, as set or by default
  struct FluidLayers {
    std::string entry;
    int layers;
    std::size_t particles;
  };
  std::vector<FluidLayers> fluidLayered;  // the solid bodies with fluid fitted to them
  struct Relaxation {
    std::size_t moved;
    int iterations;
    double before, after, largestDisplacement;  // mean h |sum V grad W| first and last; in dx
  };
  std::optional<Relaxation> relaxation;  // the fluid relaxed beside bodies (relaxFluid)
  std::size_t droppedPeriodic = 0;       // points on another once wrapped into the period
  std::vector<std::string> warnings;     // what setupCase prints before the summary
};

// The domain box: setupDict's `domain { min; max; }`, else the bounding box of the particles
// grown by 10 % of its extent (and by its height upward, for splashes).
void domainBox(const Dictionary* setupDict, const ParticleStore& ps, Vec3& min, Vec3& max);

// Surfaces are read from caseDir/constant/geometry; an empty caseDir means the folder above
// the setupDict's system/ folder (or the current folder).
CaseBuildResult buildCase(const Dictionary& setupDict, const Dictionary& sphProperties,
                          const PhysicalProperties& phys, std::filesystem::path caseDir = {});

}  // namespace sph
