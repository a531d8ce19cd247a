# The lab: the real robot over its serial port. A recording (every byte received) becomes a
# run directory as `run` writes it, with the pose dead-reckoned through the motor model and,
# given a track file, the clearance metrics from tracked positions (docs/lab.md).
hribench_bench_library(lab PUBLIC hribench_core hribench_io hribench_controller
                       nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
