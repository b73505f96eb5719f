# Every folder below solvers/ and utilities/ is one program named after it.
file(GLOB SPH_APP_DIRS LIST_DIRECTORIES true
  ${CMAKE_CURRENT_SOURCE_DIR}/solvers/* ${CMAKE_CURRENT_SOURCE_DIR}/utilities/*)
foreach(dir ${SPH_APP_DIRS})
  get_filename_component(app ${dir} NAME)
  file(GLOB app_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(app_sources)
    add_executable(${app} ${app_sources})
    target_link_libraries(${app} PRIVATE sphbasin)
  endif()
endforeach()
