# The replay page in a real browser: Debian's chromium driven by playwright-core, and the
# MCAP export read by @mcap/core (scripts/install-deps installs them; `npm ci` here). Skipped (77) only without node or
# chromium. Screenshots land in the build tree, tests/view/replay/screenshots/.
find_program(HRIBENCH_NODE node)
if(HRIBENCH_NODE)
  add_test(NAME view_replay_in_browser
    COMMAND ${HRIBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.mjs $<TARGET_FILE:hribench>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/replay)
  add_test(NAME view_replay_performance
    COMMAND ${HRIBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_performance.mjs
            $<TARGET_FILE:hribench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/performance)
  # slow: a browser against an ASan hribench, and a timing that means nothing there
  # (docs/testing.md, "Labels"); the native stage runs them
  set_tests_properties(view_replay_in_browser view_replay_performance PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS slow)
  # `hribench export --mcap` read back by @mcap/core, an independent reader
  add_test(NAME view_mcap_export_reads_back
    COMMAND ${HRIBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap_test.mjs $<TARGET_FILE:hribench>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mcap)
else()
  add_test(NAME view_replay_in_browser
    COMMAND sh -c "echo 'SKIP: node is not installed (scripts/install-deps installs it)'; exit 77")
  set_tests_properties(view_replay_in_browser PROPERTIES SKIP_RETURN_CODE 77)
endif()
