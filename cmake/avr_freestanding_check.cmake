# One file of the controller_avr check: compiles SOURCE (a .cpp, or a header on its own)
# with avr-g++ for the ATmega2560 and the freestanding rules (cmake/freestanding/rules.h
# forced in, the C++ library's headers replaced by ones that stop with a reason), and when
# that fails, adds to the compiler's own messages one line per broken rule, in plain words:
#   controller/src/x.cpp: line 12: the Mega build has no heap (new[]): ...
# Run with cmake -P and -DAVR_GXX=... -DSOURCE=... -DOUTPUT=... -DINCLUDES=a|b
# -DRULES_DIR=... -DSTL_DIR=... -DROOT=... [-DHEADER=ON: syntax only, OUTPUT is a stamp]
# [-DDEFINES=A|B=1].
string(REPLACE "|" ";" includes "${INCLUDES}")
set(flags -mmcu=atmega2560 -std=gnu++14 -Os -Wall -Wextra -Werror
          -Werror=deprecated-declarations -fno-exceptions -fno-rtti -fno-threadsafe-statics
          # so that `delete p` names the operator delete(void*) rules.h marks
          -fno-sized-deallocation
          -include ${RULES_DIR}/rules.h -I${STL_DIR})
foreach(dir ${includes})
  list(APPEND flags -I${dir})
endforeach()
# DEFINES=A|B=1 (optional): for the check's own tests
string(REPLACE "|" ";" defines "${DEFINES}")
foreach(d ${defines})
  list(APPEND flags -D${d})
endforeach()
if(HEADER)
  set(what -x c++ -fsyntax-only ${SOURCE})
else()
  set(what -c ${SOURCE} -o ${OUTPUT})
endif()
# LC_ALL=C: plain ASCII quotes in the messages read below
execute_process(COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C ${AVR_GXX} ${flags} ${what} RESULT_VARIABLE rc ERROR_VARIABLE err
                OUTPUT_VARIABLE out)
if(rc EQUAL 0)
  if(HEADER)
    file(TOUCH ${OUTPUT})
  endif()
  return()
endif()

# the rules, by the diagnostic each one gives
set(no_heap "keep the storage in a fixed-size member or a static array")
set(no_stl "the controller is freestanding C++14 (only <stdint.h>-style C headers of avr-libc); use a fixed-size array and a count")
set(no_exceptions "report failure through a return value or a state")
set(no_rtti "use a virtual function or a kind field instead")
string(REPLACE "\n" ";" lines "${err}")
set(plain "")
set(includer "")
foreach(line IN LISTS lines)
  if(line MATCHES "^In file included from ([^:]+):([0-9]+)")
    # the innermost includer comes first
    if(includer STREQUAL "")
      set(includer "${CMAKE_MATCH_1}:${CMAKE_MATCH_2}")
    endif()
    continue()
  endif()
  if(NOT line MATCHES "^([^: ][^:]*):([0-9]+):[0-9]+: (fatal )?error: (.*)$")
    if(NOT line MATCHES "^ ")
      set(includer "")
    endif()
    continue()
  endif()
  set(file ${CMAKE_MATCH_1})
  set(lineno ${CMAKE_MATCH_2})
  set(text "${CMAKE_MATCH_4}")
  set(rule "")
  if(text MATCHES "no heap \\((new\\[\\]|new|delete\\[\\]|delete)\\)")
    set(rule "the Mega build has no heap (${CMAKE_MATCH_1}): ${no_heap}")
  elseif(text MATCHES "HRIBENCH_NO_STL <([a-z_]+)>")
    set(rule "the Mega build has no C++ standard library (<${CMAKE_MATCH_1}>): ${no_stl}")
    # the error is in the stand-in header: the line to blame is the #include
    if(includer MATCHES "^(.*):([0-9]+)$")
      set(file ${CMAKE_MATCH_1})
      set(lineno ${CMAKE_MATCH_2})
    endif()
  elseif(text MATCHES "in namespace .std. does not name|.std. has not been declared|.std::")
    set(rule "the Mega build has no C++ standard library (std::): ${no_stl}")
  elseif(text MATCHES "exception handling disabled")
    set(rule "the Mega build has no exceptions (throw, try): ${no_exceptions}")
  elseif(text MATCHES "-fno-rtti")
    set(rule "the Mega build has no RTTI (dynamic_cast, typeid): ${no_rtti}")
  endif()
  set(includer "")
  if(rule STREQUAL "")
    continue()
  endif()
  if(DEFINED ROOT AND IS_ABSOLUTE "${file}")
    file(RELATIVE_PATH rel ${ROOT} ${file})
    if(NOT rel MATCHES "^\\.\\./")
      set(file ${rel})
    endif()
  endif()
  string(APPEND plain "${file}: line ${lineno}: ${rule}\n")
endforeach()
message("${err}")
if(plain STREQUAL "")
  message(FATAL_ERROR "avr-g++ (atmega2560) failed on ${SOURCE}")
endif()
# NOTICE, not FATAL_ERROR, for the plain lines: CMake would re-wrap them
message(NOTICE "the controller must build for the Mega 2560 (freestanding C++14: no heap, "
               "no STL, no exceptions, no RTTI):\n${plain}")
message(FATAL_ERROR "avr-g++ (atmega2560) failed on ${SOURCE}: the rules broken are above")
