# The freestanding controller library: C++14, no heap, no STL, no exceptions, no RTTI.
# It is built for the host here and, when avr-g++ is found, for the ATmega2560 as well.
#
# The algorithms are not listed here: controller/algorithms.cmake registers the built-ins,
# HRIBENCH_USER_ALGORITHMS (a list of directories, each with an algorithm.cmake) adds a
# user's, and cmake/algorithm_registry.cmake generates the list header from both.
set(HRIBENCH_USER_ALGORITHMS "" CACHE STRING
    "Directories of out-of-tree algorithms, each with an algorithm.cmake (docs/algorithms.md)")
include(${PROJECT_SOURCE_DIR}/cmake/algorithm_registry.cmake)
set(generated_include ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
hribench_collect_algorithms(${PROJECT_SOURCE_DIR} "${HRIBENCH_USER_ALGORITHMS}"
                            ${generated_include})
set(HRIBENCH_USER_ALGORITHM_DIRS ${HRIBENCH_USER_ALGORITHM_DIRS} CACHE INTERNAL
    "HRIBENCH_USER_ALGORITHMS, absolute")

set(HRIBENCH_CONTROLLER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/algorithms.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sweep.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/inverse_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/telemetry.cpp
  ${HRIBENCH_ALGORITHM_SOURCES}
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
# the generated list (algorithm_list.h), for algorithm_set.h
target_include_directories(hribench_controller PUBLIC ${generated_include})
set_target_properties(hribench_controller PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(hribench_controller PRIVATE ${HRIBENCH_WARNINGS} ${HRIBENCH_CONTROLLER_FLAGS})

# Cross-check: every source and every header on its own (built-in and the user's) with
# avr-g++ 5.4 for the Mega 2560, under the freestanding rules (cmake/freestanding/rules.h,
# the C++ library's headers replaced by ones that stop with a reason); a broken rule fails
# the build with "FILE: line N: the Mega build has no heap (new[]): ..."
# (cmake/avr_freestanding_check.cmake). The firmware proper is built by firmware/.
find_program(AVR_GXX avr-g++)
if(AVR_GXX)
  set(stl_dir ${CMAKE_CURRENT_BINARY_DIR}/freestanding-stl)
  foreach(h algorithm any array atomic bitset cassert cctype cmath cstddef cstdint cstdio
            cstdlib cstring deque exception forward_list fstream functional initializer_list
            iomanip iostream istream iterator limits list map memory mutex new numeric
            optional ostream queue random regex set sstream stack stdexcept string
            string_view thread tuple type_traits typeinfo unordered_map unordered_set
            utility valarray variant vector)
    if(NOT EXISTS ${stl_dir}/${h})
      file(WRITE ${stl_dir}/${h}
           "#error HRIBENCH_NO_STL <${h}>: the Mega build has no C++ standard library\n")
    endif()
  endforeach()
  set(avr_includes ${CMAKE_CURRENT_SOURCE_DIR}/include ${generated_include})
  string(REPLACE ";" "|" avr_includes_arg "${avr_includes}")
  set(check ${CMAKE_COMMAND} -DAVR_GXX=${AVR_GXX} -DINCLUDES=${avr_includes_arg}
            -DRULES_DIR=${PROJECT_SOURCE_DIR}/cmake/freestanding -DSTL_DIR=${stl_dir}
            -DROOT=${PROJECT_SOURCE_DIR})
  set(check_script ${PROJECT_SOURCE_DIR}/cmake/avr_freestanding_check.cmake)
  set(check_deps ${check_script} ${PROJECT_SOURCE_DIR}/cmake/freestanding/rules.h)
  set(avr_outputs)
  set(n 0)
  foreach(src ${HRIBENCH_CONTROLLER_SOURCES})
    get_filename_component(stem ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/avr/${n}_${stem}.o)
    math(EXPR n "${n} + 1")
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/avr
      COMMAND ${check} -DSOURCE=${src} -DOUTPUT=${obj} -P ${check_script}
      DEPENDS ${src} ${check_deps}
      IMPLICIT_DEPENDS CXX ${src}
      COMMENT "avr-g++ (atmega2560) ${stem}.cpp" VERBATIM)
    list(APPEND avr_outputs ${obj})
  endforeach()
  # every header alone: controller/include and each user directory's headers
  file(GLOB avr_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/hribench/controller/*.h)
  foreach(dir ${HRIBENCH_USER_ALGORITHM_DIRS})
    file(GLOB_RECURSE user_headers CONFIGURE_DEPENDS ${dir}/*.h)
    list(APPEND avr_headers ${user_headers})
  endforeach()
  list(APPEND avr_headers ${HRIBENCH_ALGORITHM_HEADERS})
  list(REMOVE_DUPLICATES avr_headers)
  foreach(h ${avr_headers})
    get_filename_component(name ${h} NAME_WE)
    set(stamp ${CMAKE_CURRENT_BINARY_DIR}/avr/${n}_${name}.h.checked)
    math(EXPR n "${n} + 1")
    add_custom_command(OUTPUT ${stamp}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/avr
      COMMAND ${check} -DSOURCE=${h} -DOUTPUT=${stamp} -DHEADER=ON -P ${check_script}
      DEPENDS ${h} ${check_deps}
      IMPLICIT_DEPENDS CXX ${h}
      COMMENT "avr-g++ (atmega2560) ${name}.h alone" VERBATIM)
    list(APPEND avr_outputs ${stamp})
  endforeach()
  add_custom_target(controller_avr ALL DEPENDS ${avr_outputs})
  set(HRIBENCH_HAVE_AVR ON CACHE INTERNAL "")
else()
  message(STATUS "avr-g++ not found: the ATmega2560 build of the controller is skipped")
  set(HRIBENCH_HAVE_AVR OFF CACHE INTERNAL "")
endif()
