# The firmware-in-the-loop benchmark (needs the firmware and libsimavr). bench_fil links the
# static libsimavr as hribench_fil does; bench_fil_shared the same code with the shared
# library, to keep the difference between the two measured (docs/fil.md).
if(NOT HRIBENCH_HAVE_FIL)
  return()
endif()
foreach(variant static shared)
  set(name bench_fil)
  if(variant STREQUAL shared)
    set(name bench_fil_shared)
  endif()
  add_executable(${name} ${CMAKE_CURRENT_LIST_DIR}/fil_benchmark.cpp)
  target_compile_options(${name} PRIVATE ${HRIBENCH_WARNINGS})
  target_compile_definitions(${name} PRIVATE HRIBENCH_FIRMWARE_ELF="${HRIBENCH_FIRMWARE_ELF}"
                                             HRIBENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  if(TARGET firmware)
    add_dependencies(${name} firmware)
  endif()
endforeach()
target_link_libraries(bench_fil PRIVATE hribench_fil benchmark::benchmark)

find_library(SIMAVR_SHARED_LIBRARY NAMES libsimavr.so)
add_library(hribench_fil_shared STATIC EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/fil/src/elf_loader.cpp
  ${PROJECT_SOURCE_DIR}/fil/src/fil_runner.cpp ${PROJECT_SOURCE_DIR}/fil/src/pty_link.cpp)
target_include_directories(hribench_fil_shared PUBLIC ${PROJECT_SOURCE_DIR}/fil/include
  PRIVATE ${PROJECT_SOURCE_DIR}/firmware/include)
target_include_directories(hribench_fil_shared SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(hribench_fil_shared PUBLIC hribench_core
  PRIVATE hribench_fil_models ${SIMAVR_SHARED_LIBRARY} ${LIBELF_LIBRARY})
target_link_libraries(bench_fil_shared PRIVATE hribench_fil_shared benchmark::benchmark)
