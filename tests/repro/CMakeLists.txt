# Tests of the paper reproduction: demo, figures, drive, calibrate, coverage, theory.
