# Emulation speed, one interleaved table: stock simavr 1.6 bare, our patched
# simavr bare on the reference interpreter and on the fast core, and the full
# co-simulation on each core, for the paper firmware and the busy sketch.
# Stock and patched simavr define the same symbols, so the stock row is its
# own executable; compare.sh runs both round-robin and prints the table:
#   cmake --build <build> --target core_speed
set(_paper_elf "${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.elf")
set(_busy_elf "${CMAKE_BINARY_DIR}/firmware/fixtures/busy_sketch/fixture_busy_sketch.elf")

add_executable(core_speed_stock core_speed_stock.cpp)
target_link_libraries(core_speed_stock PRIVATE simavr::stock)
# header-only probes on simavr's C API (ELF loading, no pacing), shared with tests/fidelity
target_include_directories(core_speed_stock PRIVATE "${CMAKE_SOURCE_DIR}/tests/support")

add_executable(core_speed_cosim core_speed_cosim.cpp)
target_link_libraries(core_speed_cosim PRIVATE cosim::lockstep)
target_include_directories(core_speed_cosim PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")  # paper_release_steps.h

foreach(_exe core_speed_stock core_speed_cosim)
  add_dependencies(${_exe} pendulum_firmware fixture_busy_sketch)
endforeach()

add_custom_target(core_speed
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/compare.sh"
          $<TARGET_FILE:core_speed_stock> $<TARGET_FILE:core_speed_cosim> "${_paper_elf}" "${_busy_elf}"
  DEPENDS core_speed_stock core_speed_cosim
  USES_TERMINAL
  COMMENT "stock / reference / fast simavr, bare and full cosim, paper firmware and busy sketch, interleaved")
