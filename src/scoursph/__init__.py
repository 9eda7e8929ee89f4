"""scoursph: 2-D weakly compressible multi-phase SPH for local scour downstream of bed sills.

Reproduces De Padova, Ben Meftah, Mossa & Sibilla (2022), Adv. Water Resour. 159:104097.
"""
import os
from importlib.metadata import PackageNotFoundError, version as _version

# numba's OpenMP threads (GNU libgomp) spin for GOMP_SPINCOUNT = 5000 turns after a parallel
# region, then sleep, so that the next region of the same step finds them awake. Measured on
# the 2-core development machine (dam break, 2 threads, million particle-steps/s at 12.5k /
# 45k / 97k particles): sleeping at once (OMP_WAIT_POLICY=PASSIVE) 2.6 / 3.3 / 3.1; 5000 turns
# 3.7 / 3.5 / 3.4; 20000 turns 3.8 / 3.6 / 3.5. With two runs sharing the two cores, spinning
# costs: 5000 turns 1.74 each against 1.93 passive, 20000 turns 1.42, libgomp's default
# (300000) 0.47. Set OMP_WAIT_POLICY or GOMP_SPINCOUNT to override.
if "OMP_WAIT_POLICY" not in os.environ and "GOMP_SPINCOUNT" not in os.environ:
    os.environ["GOMP_SPINCOUNT"] = "5000"

try:
    __version__ = _version("scoursph")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"
