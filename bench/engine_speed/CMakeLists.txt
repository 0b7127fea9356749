# Emulated MHz of the paper firmware in the full co-simulation vs the same
# ELF in the same patched simavr with no parts attached, in one run:
#   cmake --build <build> --target engine_speed
add_executable(engine_speed_bench engine_speed_bench.cpp)
target_link_libraries(engine_speed_bench PRIVATE cosim::lockstep cosim::profile)
target_include_directories(engine_speed_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")  # paper_release_steps.h
target_compile_definitions(engine_speed_bench PRIVATE
  ENGINE_SPEED_ELF="${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.elf")
# --sample names functions with dladdr: export the executable's symbols
set_target_properties(engine_speed_bench PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(engine_speed_bench pendulum_firmware)
add_custom_target(engine_speed
  COMMAND engine_speed_bench
  DEPENDS engine_speed_bench
  USES_TERMINAL
  COMMENT "paper firmware, 10 simulated seconds: full cosim vs bare simavr")
