# Firmware-in-the-loop: the firmware ELF on libsimavr against the simulated world.
# Needs the firmware (firmware/CMakeLists.txt) and Debian's libsimavr-dev and libelf-dev.

# The peripheral models at the firmware's pins (HC-SR04, L293D, servos, UART0) need neither
# simavr nor an ELF: they are built, and tested (tests/fil), everywhere. Their headers are
# private to fil/ and its tests.
add_library(hribench_fil_models STATIC
  src/motor_driver_model.cpp
  src/servo_model.cpp
  src/sonar_model.cpp
  src/uart_model.cpp)
target_include_directories(hribench_fil_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hribench_fil_models PUBLIC hribench_controller)
target_compile_options(hribench_fil_models PRIVATE ${HRIBENCH_WARNINGS})

find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
# the static library runs about 15-20% faster than the shared one; it needs libelf
find_library(SIMAVR_LIBRARY NAMES libsimavr.a simavr)
find_library(LIBELF_LIBRARY NAMES elf)
if(NOT HRIBENCH_FIRMWARE_ELF OR NOT SIMAVR_INCLUDE_DIR OR NOT SIMAVR_LIBRARY OR NOT LIBELF_LIBRARY)
  message(STATUS "hribench: firmware, libsimavr-dev or libelf-dev missing: firmware-in-the-loop "
                 "(hribench fil) is skipped (run scripts/install-deps)")
  set(HRIBENCH_HAVE_FIL OFF CACHE INTERNAL "")
  return()
endif()
set(HRIBENCH_HAVE_FIL ON CACHE INTERNAL "")

# the ELF loader and the harness that wires the models to simavr and the world
add_library(hribench_fil STATIC src/elf_loader.cpp src/fil_runner.cpp src/pty_link.cpp)
target_include_directories(hribench_fil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR}/firmware/include)
# simavr's headers are C; SYSTEM keeps their warnings out of ours
target_include_directories(hribench_fil SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(hribench_fil PUBLIC hribench_core
  PRIVATE hribench_fil_models ${SIMAVR_LIBRARY} ${LIBELF_LIBRARY})
target_compile_options(hribench_fil PRIVATE ${HRIBENCH_WARNINGS})
