# The Mega 2560 firmware is cross-compiled in its own CMake project (firmware/mega2560) with
# the AVR toolchain file; this file builds it as part of the host build when gcc-avr,
# avr-libc and Debian's Arduino core are installed (scripts/install-deps), and tells the
# rest of the build where the ELF lands (HRIBENCH_FIRMWARE_ELF).
set(HRIBENCH_ARDUINO_AVR_DIR /usr/share/arduino/hardware/arduino/avr CACHE PATH
    "Debian's Arduino AVR core (arduino-core-avr)")
# a firmware another build directory made (HRIBENCH_PREBUILT_FIRMWARE_ELF, top CMakeLists.txt)
if(HRIBENCH_PREBUILT_FIRMWARE_ELF)
  if(NOT EXISTS ${HRIBENCH_PREBUILT_FIRMWARE_ELF})
    message(FATAL_ERROR "HRIBENCH_PREBUILT_FIRMWARE_ELF: no such file ${HRIBENCH_PREBUILT_FIRMWARE_ELF}")
  endif()
  set(HRIBENCH_FIRMWARE_ELF ${HRIBENCH_PREBUILT_FIRMWARE_ELF} CACHE INTERNAL
      "The firmware ELF that firmware-in-the-loop tests run")
  message(STATUS "hribench: firmware-in-the-loop runs the prebuilt ${HRIBENCH_FIRMWARE_ELF}")
  return()
endif()
find_program(HRIBENCH_AVR_SIZE avr-size)
find_program(HRIBENCH_AVR_OBJCOPY avr-objcopy)
if(NOT HRIBENCH_HAVE_AVR OR NOT HRIBENCH_AVR_SIZE OR NOT HRIBENCH_AVR_OBJCOPY
   OR NOT EXISTS ${HRIBENCH_ARDUINO_AVR_DIR}/cores/arduino/Arduino.h)
  message(STATUS "hribench: gcc-avr, binutils-avr or arduino-core-avr missing: the firmware "
                 "and firmware-in-the-loop are skipped (run scripts/install-deps)")
  set(HRIBENCH_FIRMWARE_ELF "" CACHE INTERNAL "")
  return()
endif()

include(ExternalProject)
# hribench_firmware(TARGET BINARY_DIR USER_DIRS): the firmware project built into BINARY_DIR
# with the built-in algorithms and those of USER_DIRS (absolute directories, a list), as
# the target TARGET. The host build's own firmware is one call below; the test suite makes
# a second with examples/my-algorithm (tests/cli/CMakeLists.txt).
function(hribench_firmware target binary_dir user_dirs)
  # '|' between the directories: ExternalProject's list separator
  string(REPLACE ";" "|" user_algorithms "${user_dirs}")
  ExternalProject_Add(${target}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware/mega2560
    BINARY_DIR ${binary_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/avr-toolchain.cmake
               -DCMAKE_BUILD_TYPE=MinSizeRel
               -DARDUINO_AVR_DIR=${HRIBENCH_ARDUINO_AVR_DIR}
               -DHRIBENCH_USER_ALGORITHMS=${user_algorithms}
    LIST_SEPARATOR |
    # the freestanding check first: it says in plain words why an algorithm cannot run on
    # the Mega, where the firmware's link would only report an undefined symbol
    DEPENDS controller_avr
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${binary_dir}/hribench-firmware.elf ${binary_dir}/hribench-firmware.hex
    USES_TERMINAL_BUILD ON)
endfunction()

# the same algorithms as the host build
set(fw_binary_dir ${CMAKE_CURRENT_BINARY_DIR}/mega2560)
hribench_firmware(firmware ${fw_binary_dir} "${HRIBENCH_USER_ALGORITHM_DIRS}")
set(HRIBENCH_FIRMWARE_ELF ${fw_binary_dir}/hribench-firmware.elf CACHE INTERNAL
    "The firmware ELF that firmware-in-the-loop tests run")
message(STATUS "hribench: firmware for the ATmega2560 is built to ${HRIBENCH_FIRMWARE_ELF}")
