# Emulation speed of the busy sketch with stock and patched simavr, measured
# in one run. Both libraries define the same symbols, so the one source is
# built twice, once against each, and `fidelity_speed` runs both and prints
# the two figures and their ratio:
#   cmake --build <build> --target fidelity_speed
find_package(benchmark REQUIRED)
set(_elf "${CMAKE_BINARY_DIR}/firmware/fixtures/busy_sketch/fixture_busy_sketch.elf")
set(_exes)
foreach(variant patched stock)
  set(_exe fidelity_speed_bench_${variant})
  add_executable(${_exe} fidelity_speed_bench.cpp)
  target_link_libraries(${_exe} PRIVATE simavr::${variant} benchmark::benchmark)
  # header-only probes on simavr's C API, shared with tests/fidelity
  target_include_directories(${_exe} PRIVATE "${CMAKE_SOURCE_DIR}/tests/support")
  target_compile_definitions(${_exe} PRIVATE
    FIDELITY_SPEED_ELF="${_elf}" FIDELITY_SPEED_VARIANT="${variant}")
  add_dependencies(${_exe} fixture_busy_sketch)
  list(APPEND _exes $<TARGET_FILE:${_exe}>)
endforeach()
add_custom_target(fidelity_speed
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/compare.sh" ${_exes}
  DEPENDS fidelity_speed_bench_patched fidelity_speed_bench_stock
  USES_TERMINAL
  COMMENT "busy sketch, 10 simulated seconds: stock vs patched simavr")
