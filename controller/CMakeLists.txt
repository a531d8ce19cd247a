# The freestanding controller library: C++14, no heap, no STL, no exceptions, no RTTI.
# It is built for the host here and, when avr-g++ is found, for the ATmega2560 as well.
set(HRIBENCH_CONTROLLER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/algorithms.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/inverse_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/paper_algorithms.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/potential_field.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/telemetry.cpp
  CACHE INTERNAL "controller sources")
# RTTI stays on for the host build: host classes derived from controller classes need the
# base's typeinfo. The AVR build below compiles with -fno-rtti and proves nothing needs it.
set(HRIBENCH_CONTROLLER_FLAGS -fno-exceptions -ffreestanding CACHE INTERNAL "")

# The robot's constants without the algorithms: the platform tables (platform.h) and the
# actuation facts the ports share (actuation.h), header-only. The simulator links only this.
add_library(hribench_platform INTERFACE)
target_include_directories(hribench_platform INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(hribench_controller STATIC ${HRIBENCH_CONTROLLER_SOURCES})
target_link_libraries(hribench_controller PUBLIC hribench_platform)
set_target_properties(hribench_controller PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(hribench_controller PRIVATE ${HRIBENCH_WARNINGS} ${HRIBENCH_CONTROLLER_FLAGS})

# Cross-check: the same sources with avr-g++ 5.4 for the Mega 2560. The firmware proper is
# built by firmware/; this target proves the library stays freestanding C++14.
find_program(AVR_GXX avr-g++)
if(AVR_GXX)
  set(avr_objects)
  foreach(src ${HRIBENCH_CONTROLLER_SOURCES})
    get_filename_component(stem ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/avr/${stem}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/avr
      COMMAND ${AVR_GXX} -mmcu=atmega2560 -std=gnu++14 -Os -Wall -Wextra -Werror
              -fno-exceptions -fno-rtti -fno-threadsafe-statics
              -I${CMAKE_CURRENT_SOURCE_DIR}/include -c ${src} -o ${obj}
      DEPENDS ${src}
      COMMENT "avr-g++ (atmega2560) ${stem}.cpp")
    list(APPEND avr_objects ${obj})
  endforeach()
  add_custom_target(controller_avr ALL DEPENDS ${avr_objects})
  set(HRIBENCH_HAVE_AVR ON CACHE INTERNAL "")
else()
  message(STATUS "avr-g++ not found: the ATmega2560 build of the controller is skipped")
  set(HRIBENCH_HAVE_AVR OFF CACHE INTERNAL "")
endif()
