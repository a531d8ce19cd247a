hribench_bench_library(repro PUBLIC hribench_core hribench_plot PRIVATE fmt::fmt)

# Table III has one source, data/paper-table3.csv: configuring turns its rows into the
# initializer of repro::kPaperTable3 (drive.cpp), and runs again when the file changes.
set(HRIBENCH_TABLE3_CSV ${PROJECT_SOURCE_DIR}/data/paper-table3.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HRIBENCH_TABLE3_CSV})
file(STRINGS ${HRIBENCH_TABLE3_CSV} table3_lines)
set(table3_header "")
set(HRIBENCH_TABLE3_ROWS "")
foreach(line IN LISTS table3_lines)
  if(line MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(table3_header STREQUAL "")
    set(table3_header "${line}")
    if(NOT line MATCHES "^test,dt_ms,dd_cm(,|$)")
      message(FATAL_ERROR "${HRIBENCH_TABLE3_CSV}: the header must start test,dt_ms,dd_cm")
    endif()
  elseif(line MATCHES "^([0-9]+),([0-9]+(\\.[0-9]+)?),([0-9]+(\\.[0-9]+)?)(,|$)")
    string(APPEND HRIBENCH_TABLE3_ROWS
           "    {${CMAKE_MATCH_1}, ${CMAKE_MATCH_2}, ${CMAKE_MATCH_4}},\n")
  else()
    message(FATAL_ERROR "${HRIBENCH_TABLE3_CSV}: not a row of test,dt_ms,dd_cm: ${line}")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_table3_rows.inc
     CONTENT "// Generated from data/paper-table3.csv by bench/repro/CMakeLists.txt: edit the CSV.\n@HRIBENCH_TABLE3_ROWS@"
     @ONLY)
target_include_directories(hribench_repro PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
