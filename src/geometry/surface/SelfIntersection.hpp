#pragma once
// Pairs of triangles of a surface that cross each other (triangles sharing a corner are not
// tested: they touch by construction). A self-intersecting surface has no well-defined inside.
#include <vtkPolyData.h>

#include <cstddef>

namespace sph {

struct CrossingPair {
  std::size_t count = 0;              // crossing pairs found (the search stops at `limit`)
  long long first = -1, second = -1;  // the first pair's triangle indices (0-based)
};

CrossingPair findCrossingTriangles(vtkPolyData* surface, std::size_t limit = 100);

}  // namespace sph
