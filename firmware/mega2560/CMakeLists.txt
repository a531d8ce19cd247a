# The Mega 2560 firmware, cross-compiled with cmake/avr-toolchain.cmake. Built from the top
# level as an external project (firmware/CMakeLists.txt); can also be configured alone:
#   cmake -S firmware/mega2560 -B build-avr -DCMAKE_TOOLCHAIN_FILE=cmake/avr-toolchain.cmake
cmake_minimum_required(VERSION 3.25)
project(hribench_firmware LANGUAGES C CXX)

get_filename_component(HRIBENCH_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
# Debian's arduino-core-avr
set(ARDUINO_AVR_DIR /usr/share/arduino/hardware/arduino/avr CACHE PATH "Arduino AVR core")
set(ARDUINO_CORE_DIR ${ARDUINO_AVR_DIR}/cores/arduino)
if(NOT EXISTS ${ARDUINO_CORE_DIR}/Arduino.h)
  message(FATAL_ERROR "Arduino AVR core not found in ${ARDUINO_AVR_DIR}: run scripts/install-deps")
endif()
# every controller source and every registered algorithm's, the user's
# (HRIBENCH_USER_ALGORITHMS, directories) included: the firmware holds every algorithm
set(HRIBENCH_USER_ALGORITHMS "" CACHE STRING "Directories of out-of-tree algorithms")
include(${HRIBENCH_ROOT}/cmake/algorithm_registry.cmake)
set(generated_include ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
hribench_collect_algorithms(${HRIBENCH_ROOT} "${HRIBENCH_USER_ALGORITHMS}" ${generated_include})
file(GLOB HRIBENCH_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${HRIBENCH_ROOT}/controller/src/*.cpp)
list(APPEND HRIBENCH_CONTROLLER_SOURCES ${HRIBENCH_ALGORITHM_SOURCES})
list(REMOVE_DUPLICATES HRIBENCH_CONTROLLER_SOURCES)

set(CMAKE_C_STANDARD 11)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_C_EXTENSIONS ON)
set(CMAKE_CXX_EXTENSIONS ON)
set(common_flags -Os -ffunction-sections -fdata-sections)
set(cxx_flags -fno-exceptions -fno-rtti -fno-threadsafe-statics)
# the Arduino core's defines; DECIMAL_DIG works around Debian's core with gcc-avr 5.4
set(arduino_defs ARDUINO=10807 ARDUINO_AVR_MEGA2560 ARDUINO_ARCH_AVR
    DECIMAL_DIG=__DECIMAL_DIG__)

# the few Arduino core sources the firmware needs: start-up, Timer0 time base, Serial
add_library(arduino_core STATIC
  ${ARDUINO_CORE_DIR}/main.cpp
  ${ARDUINO_CORE_DIR}/wiring.c
  ${ARDUINO_CORE_DIR}/hooks.c
  ${ARDUINO_CORE_DIR}/abi.cpp
  ${ARDUINO_CORE_DIR}/HardwareSerial.cpp
  ${ARDUINO_CORE_DIR}/HardwareSerial0.cpp
  ${ARDUINO_CORE_DIR}/Print.cpp)
# not SYSTEM: avr-gcc wraps system headers in an implicit extern "C"
target_include_directories(arduino_core PUBLIC ${ARDUINO_CORE_DIR}
  ${ARDUINO_AVR_DIR}/variants/mega)
target_compile_definitions(arduino_core PUBLIC ${arduino_defs})
target_compile_options(arduino_core PRIVATE ${common_flags} -w
  $<$<COMPILE_LANGUAGE:CXX>:${cxx_flags}>)

add_executable(hribench-firmware.elf
  ${HRIBENCH_ROOT}/firmware/src/main.cpp
  ${HRIBENCH_ROOT}/firmware/src/mega_board.cpp
  ${HRIBENCH_CONTROLLER_SOURCES})
target_include_directories(hribench-firmware.elf PRIVATE ${HRIBENCH_ROOT}/firmware/include
  ${HRIBENCH_ROOT}/controller/include ${generated_include})
target_compile_options(hribench-firmware.elf PRIVATE ${common_flags} ${cxx_flags}
  -Wall -Wextra -Wpedantic)
target_link_libraries(hribench-firmware.elf PRIVATE arduino_core)
target_link_options(hribench-firmware.elf PRIVATE -Os -Wl,--gc-sections)

# .hex for avrdude, the size report, and the ATmega2560's limits
add_custom_command(TARGET hribench-firmware.elf POST_BUILD
  COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom hribench-firmware.elf hribench-firmware.hex
  COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DELF=hribench-firmware.elf
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "hribench-firmware.hex and size check")
