"""numba's on-disk cache works from the installed package: a second process compiles nothing,
and the code it loads from the cache computes what the freshly compiled code computed, bit for
bit (with fastmath the two rounded differently and T21's record depended on the cache)."""
import json
import os
import subprocess
import sys

from ..conftest import SCENES

SCRIPT = f"""
import json
from numba.core import event
from scoursph.scene import load_scene
from scoursph.run import prepare
with event.install_recorder("numba:compile") as recorder:
    for name, dx in (("dam_break", 0.02), ("hydraulic_jump", 0.01)):
        scene = load_scene("{SCENES}/" + name + ".yaml", [f"resolution.dx={{dx}}"])
        state, model = prepare(scene)
        for _ in range(2):
            model.step(state)
print(json.dumps(len(recorder.buffer)))
"""


def compilations() -> int:
    out = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                         timeout=600, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_second_process_compiles_nothing():
    compilations()                 # fills the cache if this is the first use
    assert compilations() == 0


STEPS = f"""
import hashlib
import numpy as np
from scoursph.scene import load_scene
from scoursph.run import prepare
scene = load_scene("{SCENES}/hydraulic_jump.yaml", ["resolution.dx=0.01"])
state, model = prepare(scene)
for _ in range(300):
    model.step(state)
digest = hashlib.sha256()
for name in ("x", "z", "u", "w", "rho"):
    digest.update(np.ascontiguousarray(getattr(state, name)[:state.n]).tobytes())
print(digest.hexdigest())
"""


def state_digest(cache_dir) -> str:
    """SHA-256 of x, z, u, w, rho after 300 steps of the hydraulic jump at dx = 10 mm, one
    thread, numba's cache in ``cache_dir``."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache_dir), "NUMBA_NUM_THREADS": "1"}
    out = subprocess.run([sys.executable, "-c", STEPS], capture_output=True, text=True,
                         timeout=900, check=True, env=env).stdout
    return out.strip().splitlines()[-1]


def test_code_loaded_from_the_cache_repeats_the_freshly_compiled_run_bit_for_bit(tmp_path):
    # measured with fastmath in the five sweeps: the two digests differed (the T21 run's dt
    # from step 200 on in the last digit, z_s at 165 s 37.5 against 62.2 mm)
    fresh = state_digest(tmp_path / "numba_cache")       # an empty cache: compiles all
    cached = state_digest(tmp_path / "numba_cache")      # loads all of it
    assert fresh == cached
