# The fast core (cosim/emulator fast_core.h) proven against simavr's
# interpreter: every opcode (opcode_oracle), every fixture and the paper's
# firmware in lockstep (firmware_oracle_test), and a broken core caught.
add_executable(fast_core_opcode_tests opcode_oracle.cpp opcode_oracle_test.cpp spm_test.cpp)
target_link_libraries(fast_core_opcode_tests PRIVATE cosim::emulator GTest::gtest_main)
gtest_discover_tests(fast_core_opcode_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The same fuzzer over a core built with its deliberate bug (test-only flag).
set(_core_src "${CMAKE_SOURCE_DIR}/cosim/emulator/src")
add_executable(fast_core_mutant_tests opcode_oracle.cpp mutant_test.cpp "${_core_src}/fast_core.cpp"
                                      "${_core_src}/fast_core_decode.cpp")
target_include_directories(fast_core_mutant_tests PRIVATE "${CMAKE_SOURCE_DIR}/cosim/emulator/include"
                                                          "${CMAKE_SOURCE_DIR}/cosim/base/include")
target_compile_definitions(fast_core_mutant_tests PRIVATE COSIM_FAST_CORE_MUTANT)
target_link_libraries(fast_core_mutant_tests PRIVATE simavr::patched GTest::gtest_main)
gtest_discover_tests(fast_core_mutant_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

file(GLOB _firmware_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*firmware*_test.cpp")
if(_firmware_tests)
  add_executable(fast_core_firmware_tests ${_firmware_tests})
  target_link_libraries(fast_core_firmware_tests PRIVATE cosim::lockstep cosim::scenario cosim_test_support
                                                         GTest::gtest_main)
  add_dependencies(fast_core_firmware_tests avr_fixtures pendulum_firmware)
  gtest_discover_tests(fast_core_firmware_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
