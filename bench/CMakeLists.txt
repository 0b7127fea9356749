# Benchmarks report ratios measured in one run; they are not tests.
find_package(benchmark REQUIRED)
file(GLOB _benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src IN LISTS _benches)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark cosim::lockstep cosim::profile cosim::plant cosim_test_support)
endforeach()

# Benchmarks with their own build rules (e.g. one source linked against two
# simavr variants) live in a sub-folder with a CMakeLists.txt.
file(GLOB _bench_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS _bench_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
