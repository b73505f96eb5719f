# One shared library: self-registering models (run-time selection) are never
# dropped by the linker, which can happen with static libraries.
file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphbasin SHARED ${SPH_SOURCES})
target_include_directories(sphbasin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sphbasin PUBLIC SPH_REAL=${SPH_REAL})
target_link_libraries(sphbasin PUBLIC
  MPI::MPI_CXX OpenMP::OpenMP_CXX Eigen3::Eigen
  ${HDF5_C_LIBRARIES} ${VTK_LIBRARIES})
target_include_directories(sphbasin SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
vtk_module_autoinit(TARGETS sphbasin MODULES ${VTK_LIBRARIES})

# The pair loops (the one file that instantiates them): no errno from sqrt, and approximate
# reciprocal / reciprocal square root with a Newton step in single precision (-mrecip), so
# the per-pair divide and square root vectorise cheaply. Only this file: NaN checks elsewhere
# keep IEEE semantics.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sph/BuiltSchemes.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-funsafe-math-optimizations;-ffinite-math-only;-mrecip")
# The sponge's pair pass: the same, for its vectorised square root and divides.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/waves/sponge/SpongeLayer.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-funsafe-math-optimizations;-ffinite-math-only;-mrecip")
