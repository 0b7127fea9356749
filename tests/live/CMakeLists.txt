# `cosim run --live`: the built binary as a child process, over loopback.
# live.browser drives Debian's headless chromium through chromedriver (W3C
# WebDriver, urllib only) and skips itself when they are not installed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_firmware "${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.elf")
add_test(NAME live.outputs_unchanged_by_the_view
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/live_outputs_test.py"
                 $<TARGET_FILE:cosim> "${_firmware}" "${CMAKE_CURRENT_BINARY_DIR}/outputs")
set_tests_properties(live.outputs_unchanged_by_the_view PROPERTIES TIMEOUT 180 LABELS live)
add_test(NAME live.browser
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/live_browser_test.py"
                 $<TARGET_FILE:cosim> "${_firmware}" "${CMAKE_CURRENT_BINARY_DIR}/browser")
set_tests_properties(live.browser PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 LABELS live)

file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(live_tests ${_tests})
target_link_libraries(live_tests PRIVATE cosim::live GTest::gtest_main)
gtest_discover_tests(live_tests DISCOVERY_TIMEOUT 60)
