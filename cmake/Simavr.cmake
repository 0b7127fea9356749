# simavr built from Debian's source package with our patch series, at
# configure time (it takes seconds and is cached in the build tree: the
# script skips all work when its stamp matches). Imported as simavr::<name>.
#
#   add_simavr_variant(<name> PATCH_DIR <dir>)
#
# COSIM_SIMAVR_CFLAGS (cache) adds compiler flags to every variant, e.g.
# the sanitizers of the asan preset; each flag set has its own cache
# directory, so a sanitized library never replaces the plain one.

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBELF REQUIRED IMPORTED_TARGET libelf)
set(COSIM_SIMAVR_CFLAGS "" CACHE STRING "Extra C flags for simavr (e.g. -fsanitize=address,undefined)")

function(add_simavr_variant name)
  cmake_parse_arguments(SV "" "PATCH_DIR" "" ${ARGN})
  set(_work "${CMAKE_BINARY_DIR}/_simavr/${name}")
  if(NOT COSIM_SIMAVR_CFLAGS STREQUAL "")
    string(MD5 _flags_hash "${CMAKE_C_COMPILER} ${COSIM_SIMAVR_CFLAGS}")
    string(SUBSTRING "${_flags_hash}" 0 8 _flags_hash)
    string(APPEND _work "-${_flags_hash}")
  endif()
  file(GLOB _patches CONFIGURE_DEPENDS "${SV_PATCH_DIR}/*.patch")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    "${CMAKE_SOURCE_DIR}/scripts/build-simavr.sh" ${_patches})
  execute_process(
    # The project's C compiler: a sanitizer runtime must match the one the
    # executables link.
    COMMAND ${CMAKE_COMMAND} -E env "CC=${CMAKE_C_COMPILER}"
            bash "${CMAKE_SOURCE_DIR}/scripts/build-simavr.sh" "${_work}" "${SV_PATCH_DIR}" "${COSIM_SIMAVR_CFLAGS}"
    RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "building simavr (${name}) failed")
  endif()
  add_library(simavr::${name} STATIC IMPORTED GLOBAL)
  set_target_properties(simavr::${name} PROPERTIES
    IMPORTED_LOCATION "${_work}/install/lib/libsimavr.a"
    INTERFACE_INCLUDE_DIRECTORIES "${_work}/install/include"
    INTERFACE_LINK_LIBRARIES "PkgConfig::LIBELF")
endfunction()
