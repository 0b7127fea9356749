# cosim::steps first: the core's engine and the scenario's model runner share it.
add_subdirectory(steps)

# cosim::core: the Avr wrapper, the parts, the lockstep engine, recording.
file(GLOB _core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(cosim_core STATIC ${_core_sources})
add_library(cosim::core ALIAS cosim_core)
target_include_directories(cosim_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_core PUBLIC simavr::patched cosim::plant cosim::steps)

foreach(dir compare scenario bridge live app)
  add_subdirectory(${dir})
endforeach()
