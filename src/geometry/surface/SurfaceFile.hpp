#pragma once
// Reads a surface (STL ascii or binary, OBJ, PLY, VTP) with VTK and refuses one that would give
// a wrong particle set: a missing or empty file, no triangles, degenerate (zero-area)
// triangles, open (boundary) edges, non-manifold edges, crossing triangles. Errors are
// FatalError messages that name the file and what is wrong.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>

namespace sph {

// The closed, triangulated surface with coincident points merged.
vtkSmartPointer<vtkPolyData> readClosedSurface(const std::filesystem::path& file);

}  // namespace sph
