# Tests of sweeps, statistics, shards, merge and the Slurm job array.
