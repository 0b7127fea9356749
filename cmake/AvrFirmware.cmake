# Builds Arduino Mega sketches with avr-gcc against Debian's Arduino AVR core.
#
# One CMake project cannot have two C++ compilers, so the AVR side is plain
# custom commands: the core is compiled once into an archive (as the Arduino
# IDE does with core.a) and every firmware links against it.
#
#   add_avr_firmware(<target> SOURCES <files...> [INCLUDE_DIRS <dirs...>]
#                    [LIBRARIES <Arduino library names...>] [OUTPUT_DIR <dir>]
#                    [MCU <mcu> VARIANT <variant>] [NO_ARDUINO_CORE]
#                    [DEFINITIONS <NAME=VALUE...>])
# MCU/VARIANT default to atmega2560/mega; another MCU exists only so tests can
# make a wrong-MCU ELF. NO_ARDUINO_CORE links bare avr-libc firmware (its own
# main(), no setup()/loop()) without building the core archive. DEFINITIONS
# become -D flags of the sketch's own sources (a build variant: another gain
# behind an #ifndef default), not of the shared core.
# produces <target>.elf, <target>.hex and <target>.map in OUTPUT_DIR (default:
# the current binary dir), prints flash/RAM use, and sets target properties ELF_FILE and HEX_FILE.
#
# Installed with cosim (lib/cmake/PendulumCosim/, beside PrintAvrSize.cmake):
# a firmware repository gets it with find_package(PendulumCosim COMPONENTS AvrFirmware).

set(_avr_firmware_module_dir "${CMAKE_CURRENT_LIST_DIR}")

find_program(AVR_GCC avr-gcc REQUIRED)
find_program(AVR_GXX avr-g++ REQUIRED)
find_program(AVR_AR avr-gcc-ar NAMES avr-gcc-ar avr-ar REQUIRED)
find_program(AVR_OBJCOPY avr-objcopy REQUIRED)
find_program(AVR_SIZE avr-size REQUIRED)

set(ARDUINO_AVR_ROOT "/usr/share/arduino/hardware/arduino/avr" CACHE PATH "Debian's Arduino AVR core")
if(NOT EXISTS "${ARDUINO_AVR_ROOT}/cores/arduino/Arduino.h")
  message(FATAL_ERROR "Arduino AVR core not found at ${ARDUINO_AVR_ROOT} (Debian package arduino-core-avr)")
endif()

set(AVR_MCU "atmega2560")
set(AVR_F_CPU "16000000L")
set(_avr_core_dir "${ARDUINO_AVR_ROOT}/cores/arduino")
set(_avr_variant_dir "${ARDUINO_AVR_ROOT}/variants/mega")
# The same flags the Arduino IDE passes for the Mega 2560 (platform.txt),
# plus DECIMAL_DIG: avr-gcc 5.4's float.h hides it from C++11 but
# WString.cpp needs it.
set(_avr_common_flags
  -DF_CPU=${AVR_F_CPU} -DARDUINO=10819 -DARDUINO_ARCH_AVR
  -Os -g -Wall -ffunction-sections -fdata-sections -flto -fno-fat-lto-objects
  -I${_avr_core_dir})
set(_avr_cxx_flags -std=gnu++11 -fpermissive -fno-exceptions -fno-threadsafe-statics
  -fno-rtti -Wno-error=narrowing -DDECIMAL_DIG=__DECIMAL_DIG__)
set(_avr_c_flags -std=gnu11 -fno-fat-lto-objects)
set(_avr_asm_flags -x assembler-with-cpp)

# Compiles one AVR source into OUT_VAR's object; picks the language by suffix.
function(_avr_board_flags mcu variant out_var)
  if(mcu STREQUAL "atmega2560")
    set(_board -DARDUINO_AVR_MEGA2560)
  else()
    string(TOUPPER "${mcu}" _u)
    set(_board -DARDUINO_AVR_${_u})
  endif()
  set(${out_var} -mmcu=${mcu} ${_board} -I${ARDUINO_AVR_ROOT}/variants/${variant} PARENT_SCOPE)
endfunction()

# Arguments after out_var are extra compiler flags (add_avr_firmware's DEFINITIONS as -D...).
function(_avr_compile src obj_dir extra_includes out_var)
  get_filename_component(_name "${src}" NAME)
  file(RELATIVE_PATH _rel "${CMAKE_SOURCE_DIR}" "${src}")
  string(MAKE_C_IDENTIFIER "${_rel}" _id)
  set(_obj "${obj_dir}/${_id}.o")
  set(_inc)
  foreach(d IN LISTS extra_includes)
    list(APPEND _inc "-I${d}")
  endforeach()
  if(_name MATCHES "\\.(cpp|cc|ino)$")
    set(_cmd ${AVR_GXX} ${_avr_board} ${_avr_common_flags} ${_avr_cxx_flags} ${_inc} -x c++)
  elseif(_name MATCHES "\\.c$")
    set(_cmd ${AVR_GCC} ${_avr_board} ${_avr_common_flags} ${_avr_c_flags} ${_inc})
  elseif(_name MATCHES "\\.S$")
    set(_cmd ${AVR_GCC} ${_avr_board} ${_avr_common_flags} ${_avr_asm_flags} ${_inc})
  else()
    message(FATAL_ERROR "add_avr_firmware: unknown source type ${src}")
  endif()
  add_custom_command(OUTPUT "${_obj}"
    COMMAND ${_cmd} ${ARGN} -MMD -MF "${_obj}.d" -c "${src}" -o "${_obj}"
    DEPENDS "${src}" DEPFILE "${_obj}.d"
    COMMENT "AVR ${_rel}" VERBATIM)
  set(${out_var} "${_obj}" PARENT_SCOPE)
endfunction()

# Builds an archive of the Arduino core (or of an Arduino library) once.
function(_avr_archive name dir_list out_var)
  set(_lib "${CMAKE_BINARY_DIR}/avr-core/lib${name}.a")
  if(NOT TARGET avr_archive_${name})
    set(_objs)
    foreach(dir IN LISTS dir_list)
      file(GLOB _srcs "${dir}/*.c" "${dir}/*.cpp" "${dir}/*.S")
      foreach(s IN LISTS _srcs)
        _avr_compile("${s}" "${CMAKE_BINARY_DIR}/avr-core/${name}" "${dir_list}" _o)
        list(APPEND _objs "${_o}")
      endforeach()
    endforeach()
    add_custom_command(OUTPUT "${_lib}"
      COMMAND ${CMAKE_COMMAND} -E rm -f "${_lib}"
      COMMAND ${AVR_AR} rcs "${_lib}" ${_objs}
      DEPENDS ${_objs} COMMENT "AVR archive lib${name}.a" VERBATIM)
    add_custom_target(avr_archive_${name} DEPENDS "${_lib}")
  endif()
  set(${out_var} "${_lib}" PARENT_SCOPE)
endfunction()

function(add_avr_firmware target)
  cmake_parse_arguments(FW "NO_ARDUINO_CORE" "OUTPUT_DIR;MCU;VARIANT" "SOURCES;INCLUDE_DIRS;LIBRARIES;DEFINITIONS;LINK_OPTIONS"
                        ${ARGN})
  if(NOT FW_MCU)
    set(FW_MCU ${AVR_MCU})
    set(FW_VARIANT mega)
  endif()
  _avr_board_flags(${FW_MCU} ${FW_VARIANT} _avr_board)
  set(_core_name arduino_core_${FW_MCU})
  if(NOT FW_OUTPUT_DIR)
    set(FW_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  if(NOT FW_SOURCES)
    message(FATAL_ERROR "add_avr_firmware(${target}): no SOURCES")
  endif()
  set(_core_lib)
  set(_lib_targets)
  if(NOT FW_NO_ARDUINO_CORE)
    _avr_archive(${_core_name} "${_avr_core_dir}" _core_lib)
    set(_lib_targets avr_archive_${_core_name})
  elseif(FW_LIBRARIES)
    message(FATAL_ERROR "add_avr_firmware(${target}): Arduino LIBRARIES need the Arduino core (drop NO_ARDUINO_CORE)")
  endif()

  set(_includes ${FW_INCLUDE_DIRS})
  foreach(s IN LISTS FW_SOURCES)
    get_filename_component(_abs "${s}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    get_filename_component(_dir "${_abs}" DIRECTORY)
    list(APPEND _includes "${_dir}")
  endforeach()
  list(REMOVE_DUPLICATES _includes)
  set(_libs)
  foreach(lib IN LISTS FW_LIBRARIES)
    set(_lib_dir "${ARDUINO_AVR_ROOT}/libraries/${lib}/src")
    if(NOT IS_DIRECTORY "${_lib_dir}")
      message(FATAL_ERROR "add_avr_firmware(${target}): Arduino library ${lib} not found in ${ARDUINO_AVR_ROOT}/libraries")
    endif()
    list(APPEND _includes "${_lib_dir}")
    _avr_archive(${lib}_${FW_MCU} "${_lib_dir};${_avr_core_dir}" _l)
    list(APPEND _libs "${_l}")
    list(APPEND _lib_targets avr_archive_${lib}_${FW_MCU})
  endforeach()

  # DEFINITIONS NAME=VALUE ... apply to the sketch's own sources (not the shared
  # Arduino core or libraries): a variant of a firmware, e.g. another gain.
  set(_defs)
  foreach(d IN LISTS FW_DEFINITIONS)
    list(APPEND _defs "-D${d}")
  endforeach()
  set(_obj_dir "${FW_OUTPUT_DIR}/${target}.dir")
  set(_objs)
  foreach(s IN LISTS FW_SOURCES)
    get_filename_component(_abs "${s}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    _avr_compile("${_abs}" "${_obj_dir}" "${_includes}" _o ${_defs})
    list(APPEND _objs "${_o}")
  endforeach()

  set(_elf "${FW_OUTPUT_DIR}/${target}.elf")
  set(_hex "${FW_OUTPUT_DIR}/${target}.hex")
  add_custom_command(OUTPUT "${_elf}" "${_hex}"
    COMMAND ${AVR_GCC} -mmcu=${FW_MCU} -Os -g -flto -fuse-linker-plugin -Wl,--gc-sections
            -Wl,-Map=${FW_OUTPUT_DIR}/${target}.map ${FW_LINK_OPTIONS}
            -o "${_elf}" ${_objs} ${_libs} ${_core_lib} -lm
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom "${_elf}" "${_hex}"
    COMMAND ${CMAKE_COMMAND} -DELF=${_elf} -DAVR_SIZE=${AVR_SIZE} -DNAME=${target} -DMCU=${FW_MCU}
            -P "${_avr_firmware_module_dir}/PrintAvrSize.cmake"
    DEPENDS ${_objs} ${_libs} ${_core_lib} ${_lib_targets}
    COMMENT "AVR link ${target}.elf" VERBATIM)
  add_custom_target(${target} ALL DEPENDS "${_elf}" "${_hex}")
  set_target_properties(${target} PROPERTIES ELF_FILE "${_elf}" HEX_FILE "${_hex}")
endfunction()
