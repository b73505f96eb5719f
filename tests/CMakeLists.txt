find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: every .cpp under unit/ (mirrors src/).
file(GLOB_RECURSE UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unitTests ${UNIT_SOURCES})
target_link_libraries(unitTests PRIVATE sphbasin GTest::gtest GTest::gtest_main)
target_compile_definitions(unitTests PRIVATE
  SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPH_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SPH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Regression tests: small whole cases run through the programs (scripts).
file(GLOB REGRESSION_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.sh)
foreach(script ${REGRESSION_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME regression.${name} COMMAND bash ${script})
  set_tests_properties(regression.${name} PROPERTIES
    ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin;SPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};SPH_WORK=${CMAKE_BINARY_DIR}/regression"
    TIMEOUT 900)
endforeach()

# The validation suite's quick level (issue 8): coarse ladders of every case, loose bounds,
# the report with its plots in the build folder.
add_test(NAME validation.quick COMMAND bash -c "rm -rf '${CMAKE_BINARY_DIR}/validation-quick' && \
  '${PROJECT_SOURCE_DIR}/bin/validate' --quick --output '${CMAKE_BINARY_DIR}/validation-quick'")
set_tests_properties(validation.quick PROPERTIES
  ENVIRONMENT "SPH_BUILD_DIR=${CMAKE_BINARY_DIR};SPH_VALIDATION_DIR=${CMAKE_BINARY_DIR}/validation-quick"
  TIMEOUT 1200)

add_subdirectory(mpi)
