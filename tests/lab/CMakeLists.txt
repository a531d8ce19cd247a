# The lab library: the serial layer on an in-process pty pair, the frame stream, tracks and
# decoding recordings (the record/replay commands end to end are in tests/cli).
foreach(t serial_port_test recording_test track_test)
  hribench_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE hribench_lab)
endforeach()
