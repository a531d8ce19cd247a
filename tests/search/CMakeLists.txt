# Tests of searches: the file, the space and its plausibility checks, the cross-entropy
# method, determinism, resume and the blind spot it must find (the command end to end is in
# tests/cli).
foreach(t search_spec_test search_space_test search_run_test)
  hribench_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE hribench_search)
endforeach()
