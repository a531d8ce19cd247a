# The algorithm registry: every algorithm, built-in or the user's, is one
# hribench_algorithm() call, and this file turns the calls into the one generated header
# that holds the list (hribench/controller/algorithm_list.h in the build directory).
#
#   hribench_algorithm(CLASS ArmFirst NAME arm-first
#                      HEADER include/hribench/controller/paper_algorithms.h
#                      SOURCES src/paper_algorithms.cpp
#                      DOC "Algorithm 1: tilt the arm away, then move the base")
#
# CLASS is the C++ class (qualify it, my::MyAlgorithm, when it is not in
# hribench::controller); NAME its name in scenarios and on the command line; HEADER the
# header that declares it and SOURCES its .cpp files, relative to the file with the call;
# DOC one line for `hribench algorithms`. The order of the calls is the order of the ids:
# controller/algorithms.cmake first (the paper's two are ids 0 and 1), then each directory
# of HRIBENCH_USER_ALGORITHMS in the order given.
#
# Only the generated header names the algorithms' headers, and only the registry
# (controller/src/algorithms.cpp) and the few files that make instances
# (hribench/controller/algorithm_set.h) include it, so editing an algorithm rebuilds those
# and nothing else. The file is rewritten only when the list changes.
# Used by the host build (controller/CMakeLists.txt) and the firmware's own project.
include_guard(GLOBAL)

function(hribench_algorithm)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "CLASS;NAME;HEADER;DOC" "SOURCES")
  set(where ${CMAKE_CURRENT_LIST_FILE})
  foreach(key CLASS NAME HEADER DOC SOURCES)
    if(NOT arg_${key})
      message(FATAL_ERROR "${where}: hribench_algorithm() needs ${key} (see "
                          "cmake/algorithm_registry.cmake)")
    endif()
  endforeach()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "${where}: hribench_algorithm(): unknown arguments "
                        "'${arg_UNPARSED_ARGUMENTS}' (CLASS, NAME, HEADER, SOURCES, DOC)")
  endif()
  if(NOT arg_NAME MATCHES "^[a-z0-9][a-z0-9-]*$")
    message(FATAL_ERROR "${where}: algorithm name '${arg_NAME}': use lower-case letters, "
                        "digits and '-' (it is a scenario value and a command-line word)")
  endif()
  get_property(names GLOBAL PROPERTY HRIBENCH_ALGORITHM_NAMES)
  if(arg_NAME IN_LIST names)
    message(FATAL_ERROR "${where}: an algorithm called '${arg_NAME}' is registered already")
  endif()
  set(dir ${CMAKE_CURRENT_LIST_DIR})
  get_filename_component(header ${arg_HEADER} ABSOLUTE BASE_DIR ${dir})
  if(NOT EXISTS ${header})
    message(FATAL_ERROR "${where}: HEADER ${arg_HEADER} not found (relative to ${dir})")
  endif()
  foreach(src ${arg_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${dir})
    if(NOT EXISTS ${abs})
      message(FATAL_ERROR "${where}: source ${src} not found (relative to ${dir})")
    endif()
    set_property(GLOBAL APPEND PROPERTY HRIBENCH_ALGORITHM_SOURCES ${abs})
  endforeach()
  # the description is a C string literal in the generated header
  string(REPLACE "\\" "\\\\" doc "${arg_DOC}")
  string(REPLACE "\"" "\\\"" doc "${doc}")
  get_property(rows GLOBAL PROPERTY HRIBENCH_ALGORITHM_ROWS)
  list(LENGTH rows index)
  set_property(GLOBAL APPEND PROPERTY HRIBENCH_ALGORITHM_ROWS
               "  X(${index}, ${arg_CLASS}, \"${arg_NAME}\", \"${doc}\")")
  set_property(GLOBAL APPEND PROPERTY HRIBENCH_ALGORITHM_NAMES ${arg_NAME})
  set_property(GLOBAL APPEND PROPERTY HRIBENCH_ALGORITHM_HEADERS ${header})
  set_property(GLOBAL APPEND PROPERTY HRIBENCH_ALGORITHM_DIRS ${dir})
endfunction()

# Reads controller/algorithms.cmake and every directory's algorithm.cmake in `user_dirs`
# (a list; relative paths are taken from the top of the source tree), writes
# ${out_dir}/hribench/controller/algorithm_list.h, and sets in the caller
# HRIBENCH_ALGORITHM_SOURCES (every algorithm's .cpp files, each once),
# HRIBENCH_ALGORITHM_HEADERS (each header once) and HRIBENCH_USER_ALGORITHM_DIRS (the
# user directories, absolute).
# It may be called more than once in one configure (the test suite builds a second list
# with examples/my-algorithm): each call starts from an empty list.
function(hribench_collect_algorithms root user_dirs out_dir)
  foreach(p ROWS NAMES HEADERS SOURCES DIRS)
    set_property(GLOBAL PROPERTY HRIBENCH_ALGORITHM_${p} "")
  endforeach()
  include(${root}/controller/algorithms.cmake)
  set(abs_dirs)
  foreach(d ${user_dirs})
    get_filename_component(d ${d} ABSOLUTE BASE_DIR ${root})
    if(NOT EXISTS ${d}/algorithm.cmake)
      message(FATAL_ERROR "HRIBENCH_USER_ALGORITHMS: ${d} has no algorithm.cmake (a line "
                          "hribench_algorithm(CLASS ... NAME ... HEADER ... SOURCES ... "
                          "DOC ...); examples/my-algorithm shows one)")
    endif()
    include(${d}/algorithm.cmake)
    list(APPEND abs_dirs ${d})
  endforeach()
  get_property(rows GLOBAL PROPERTY HRIBENCH_ALGORITHM_ROWS)
  get_property(headers GLOBAL PROPERTY HRIBENCH_ALGORITHM_HEADERS)
  get_property(sources GLOBAL PROPERTY HRIBENCH_ALGORITHM_SOURCES)
  get_property(names GLOBAL PROPERTY HRIBENCH_ALGORITHM_NAMES)
  list(REMOVE_DUPLICATES headers)
  list(REMOVE_DUPLICATES sources)
  list(LENGTH rows count)
  list(GET names 0 first)
  list(GET names 1 second)
  if(NOT first STREQUAL "arm-first" OR NOT second STREQUAL "base-first")
    message(FATAL_ERROR "controller/algorithms.cmake: the paper's arm-first and base-first "
                        "must stay the first two (AlgorithmId::kArmFirst = 0, kBaseFirst = 1)")
  endif()
  set(text "// Generated by cmake/algorithm_registry.cmake from controller/algorithms.cmake")
  string(APPEND text " and\n// HRIBENCH_USER_ALGORITHMS: do not edit. Included only by the registry")
  string(APPEND text " (algorithms.cpp)\n// and algorithm_set.h.\n")
  string(APPEND text "#ifndef HRIBENCH_CONTROLLER_ALGORITHM_LIST_H_\n")
  string(APPEND text "#define HRIBENCH_CONTROLLER_ALGORITHM_LIST_H_\n\n")
  foreach(h ${headers})
    string(APPEND text "#include \"${h}\"\n")
  endforeach()
  string(APPEND text "\n/// How many algorithms HRIBENCH_ALGORITHMS lists.\n")
  string(APPEND text "#define HRIBENCH_ALGORITHM_COUNT ${count}\n\n")
  string(APPEND text "/// X(index, Class, \"name\", \"description\"), in id order.\n")
  string(APPEND text "#define HRIBENCH_ALGORITHMS(X) \\\n")
  list(JOIN rows " \\\n" body)
  string(APPEND text "${body}\n\n#endif  // HRIBENCH_CONTROLLER_ALGORITHM_LIST_H_\n")
  set(out ${out_dir}/hribench/controller/algorithm_list.h)
  # rewritten only when it changes, so a reconfigure rebuilds nothing by itself
  set(old "")
  if(EXISTS ${out})
    file(READ ${out} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${out} "${text}")
  endif()
  set(HRIBENCH_ALGORITHM_SOURCES ${sources} PARENT_SCOPE)
  set(HRIBENCH_ALGORITHM_HEADERS ${headers} PARENT_SCOPE)
  # quoted: an empty list must set the variable to "", not unset it, or the parent reads the
  # previous configure's cached directories again and the firmware keeps a removed algorithm
  set(HRIBENCH_USER_ALGORITHM_DIRS "${abs_dirs}" PARENT_SCOPE)
endfunction()
