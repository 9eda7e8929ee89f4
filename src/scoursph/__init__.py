"""scoursph: 2-D weakly compressible multi-phase SPH for local scour downstream of bed sills.

Reproduces De Padova, Ben Meftah, Mossa & Sibilla (2022), Adv. Water Resour. 159:104097.
"""
import os
from importlib.metadata import PackageNotFoundError, version as _version

# numba's OpenMP threads (GNU libgomp) spin for GOMP_SPINCOUNT = 30000 turns after a parallel
# region, then sleep, so that the next region of the same step finds them awake; a step has
# about 25 regions with Python and serial work between them. Measured on the 2-core
# development machine, T21 scene at dx = 12.5 mm (2 500 particles, developed flow, 2 threads,
# steps/s, medians of 5 runs; 1 thread: 334): 5000 turns 402, 30000 turns 490, libgomp's
# default (300000) 493. Dam break, 2 threads, million particle-steps/s at 12.5k / 45k / 97k:
# sleeping at once (OMP_WAIT_POLICY=PASSIVE) 2.6 / 3.3 / 3.1; 5000 turns 3.7 / 3.5 / 3.4;
# 20000 turns 3.8 / 3.6 / 3.5. Spinning costs where runs share the cores with more threads
# than there are cores: two 2-thread runs on 2 cores ran 1.74 M particle-steps/s each at 5000
# turns, 1.93 passive, 1.42 at 20000 (the pipeline gives each job its own threads, so its jobs
# never do this). Set OMP_WAIT_POLICY or GOMP_SPINCOUNT to override.
if "OMP_WAIT_POLICY" not in os.environ and "GOMP_SPINCOUNT" not in os.environ:
    os.environ["GOMP_SPINCOUNT"] = "30000"

try:
    __version__ = _version("scoursph")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"
