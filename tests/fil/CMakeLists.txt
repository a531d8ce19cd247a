# Tests of the firmware build and firmware-in-the-loop runs.
