# What `cosim --version`, the JSON summary and the JUnit properties say the
# build is, fixed at configure time:
#   COSIM_GIT_COMMIT        the source tree's commit (12 hex digits), "unknown"
#                           outside a git checkout; a later commit shows only
#                           after the next configure
#   COSIM_SIMAVR_VERSION    the Debian simavr source package the library is built from
#   COSIM_SIMAVR_PATCHES    the patch series: "<count> patches sha256:<12 hex>",
#                           the hash over each patch's name and content in order
# and writes them into <build>/generated/build_version.cpp (cosim::scenario).

find_package(Git QUIET)
set(COSIM_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" rev-parse --short=12 HEAD
                  RESULT_VARIABLE _git_rc OUTPUT_VARIABLE _git_out ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_git_rc EQUAL 0 AND _git_out MATCHES "^[0-9a-f]+$")
    set(COSIM_GIT_COMMIT "${_git_out}")
  endif()
endif()
# The git index changes with every commit: reconfigure then, so the id follows.
if(EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" rev-parse --absolute-git-dir
                  OUTPUT_VARIABLE _git_dir ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_git_dir AND EXISTS "${_git_dir}/logs/HEAD")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_git_dir}/logs/HEAD")
  endif()
endif()

file(STRINGS "${PROJECT_SOURCE_DIR}/scripts/build-simavr.sh" _simavr_version_line REGEX "^version=")
string(REGEX REPLACE "^version=" "" COSIM_SIMAVR_VERSION "${_simavr_version_line}")
if(NOT COSIM_SIMAVR_VERSION)
  message(FATAL_ERROR "no version= line in scripts/build-simavr.sh")
endif()

file(GLOB _series "${PROJECT_SOURCE_DIR}/patches/simavr/*.patch")
list(SORT _series)
list(LENGTH _series _series_count)
set(_series_text "")
foreach(p IN LISTS _series)
  get_filename_component(_name "${p}" NAME)
  file(SHA256 "${p}" _hash)
  string(APPEND _series_text "${_name} ${_hash}\n")
endforeach()
string(SHA256 _series_hash "${_series_text}")
string(SUBSTRING "${_series_hash}" 0 12 _series_hash)
set(COSIM_SIMAVR_PATCHES "${_series_count} patches sha256:${_series_hash}")

configure_file("${PROJECT_SOURCE_DIR}/cosim/scenario/src/build_version.cpp.in"
               "${PROJECT_BINARY_DIR}/generated/build_version.cpp" @ONLY)
