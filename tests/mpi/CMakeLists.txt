# MPI tests run under mpirun with 1, 2 and 4 processes (see issue on parallel).
file(GLOB MPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MPI_TEST_SOURCES)
  add_executable(mpiTests ${MPI_TEST_SOURCES})
  target_link_libraries(mpiTests PRIVATE sphbasin GTest::gtest)
  foreach(np 1 2 4)
    add_test(NAME mpi.np${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root
      ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:mpiTests>)
  endforeach()
endif()
