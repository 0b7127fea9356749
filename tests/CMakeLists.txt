add_subdirectory(support)
# Every area with a CMakeLists.txt is one test executable (GoogleTest, or the
# CLI's and the fuzzers' CTest scripts). COSIM_TEST_AREAS limits a build to
# some of them (the sanitizer build in CI: the engine, the scenarios, the CLI).
set(COSIM_TEST_AREAS "" CACHE STRING "Test areas to build (empty: all)")
file(GLOB _areas LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS _areas)
  get_filename_component(name "${dir}" NAME)
  if(COSIM_TEST_AREAS AND NOT name IN_LIST COSIM_TEST_AREAS)
    continue()
  endif()
  if(IS_DIRECTORY "${dir}" AND NOT name STREQUAL "support" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory(${name})
  endif()
endforeach()
