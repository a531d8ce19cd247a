#!/bin/sh
# The freestanding check (cmake/avr_freestanding_check.cmake) names the broken rule and
# the line: each case of freestanding/bad_cases.h must fail with its plain-words message,
# the file without a case must pass, and a user algorithm directory that uses new[]
# (freestanding/heap) must stop a build at controller_avr with that message.
# usage: freestanding_check_test.sh CMAKE SOURCE_DIR AVR_GXX STL_DIR WORK_DIR
set -u
cmake=$1 src=$2 avr=$3 stl=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
bad=tests/controller/freestanding/bad_cases.h

check() {  # case name (or "none"); prints the check's output
  "$cmake" -DAVR_GXX="$avr" -DSOURCE="$src/$bad" -DHEADER=ON -DOUTPUT="$work/$1.checked" \
    -DINCLUDES="$src/controller/include" -DRULES_DIR="$src/cmake/freestanding" \
    -DSTL_DIR="$stl" -DROOT="$src" -DDEFINES="CASE_$1" \
    -P "$src/cmake/avr_freestanding_check.cmake" 2>&1
}
expect() {  # case, line, message
  out=$(check "$1")
  rc=$?
  [ $rc -ne 0 ] || fail "$1: the check passed"
  echo "$out" | grep -qF "$bad: line $2: $3" ||
    fail "$1: no '$bad: line $2: $3' in: $out"
}
expect VECTOR_INCLUDE 10 "the Mega build has no C++ standard library (<vector>)"
expect STD_VECTOR 12 "the Mega build has no C++ standard library (std::)"
expect NEW 14 "the Mega build has no heap (new)"
expect NEW_ARRAY 16 "the Mega build has no heap (new[])"
expect DELETE 18 "the Mega build has no heap (delete)"
expect THROW 20 "the Mega build has no exceptions (throw, try)"
expect TRY 22 "the Mega build has no exceptions (throw, try)"
out=$(check NONE) || fail "the header without a bad case failed: $out"

# a whole build with a user algorithm that allocates: stops at controller_avr, saying why
"$cmake" -S "$src" -B "$work/heap-build" -DHRIBENCH_BUILD_TESTS=OFF \
  -DHRIBENCH_BUILD_BENCHMARKS=OFF \
  -DHRIBENCH_USER_ALGORITHMS=tests/controller/freestanding/heap >"$work/heap-configure.log" 2>&1 ||
  fail "configure with the heap algorithm: $(cat "$work/heap-configure.log")"
"$cmake" --build "$work/heap-build" --target controller_avr >"$work/heap-build.log" 2>&1 &&
  fail "controller_avr built an algorithm that uses new[]"
want="tests/controller/freestanding/heap/heap.h: line 17: the Mega build has no heap (new[])"
grep -qF "$want" "$work/heap-build.log" || fail "no '$want' in: $(cat "$work/heap-build.log")"

[ $status -eq 0 ] && echo "freestanding check: every broken rule named, with its line"
exit $status
