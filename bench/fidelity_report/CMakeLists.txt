# Before/after fidelity report: the same sources built once against stock
# and once against patched simavr (both define the same symbols, so one
# executable each); `fidelity_report` runs both and prints the table:
#   cmake --build <build> --target fidelity_report
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
set(_exes)
foreach(variant stock patched)
  set(_exe fidelity_report_${variant})
  add_executable(${_exe} ${_sources})
  target_link_libraries(${_exe} PRIVATE simavr::${variant})
  # header-only probes on simavr's C API, shared with tests/fidelity
  target_include_directories(${_exe} PRIVATE "${CMAKE_SOURCE_DIR}/tests/support")
  target_compile_definitions(${_exe} PRIVATE
    FIDELITY_REPORT_FIXTURES="${CMAKE_BINARY_DIR}/firmware/fixtures" FIDELITY_REPORT_VARIANT="${variant}"
    FIDELITY_REPORT_PAPER_ELF="${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.elf")
  foreach(fixture analog_write quadrature_input pulse_in serial_frames busy_sketch)
    add_dependencies(${_exe} fixture_${fixture})
  endforeach()
  list(APPEND _exes $<TARGET_FILE:${_exe}>)
endforeach()
add_custom_target(fidelity_report
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/compare.sh" ${_exes}
  DEPENDS fidelity_report_stock fidelity_report_patched
  USES_TERMINAL
  COMMENT "fixture sketches on stock vs patched simavr")
