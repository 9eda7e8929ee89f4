"""The unit and verification tests under NUMBA_BOUNDSCHECK=1: no compiled loop indexes outside
its arrays.

numba does not check indices by default, so an out-of-bounds read goes unnoticed (it read
active_walls[-1] of an empty array in ``walls.fill_wall_blocks``, a read that numba's parfor
pass had hoisted out of the prange). With NUMBA_BOUNDSCHECK=1 every index is checked and a bad
one raises IndexError. The suite runs in a subprocess with a numba cache of its own (a
bounds-checked build must not land in the normal cache) and ``-m "not slow"`` (it does not run
itself). Marked slow (the whole fast suite, compiled anew with checks): run with ``pytest -m slow``.
"""
import os
import subprocess
import sys

import pytest

from ..conftest import REPO

TIMEOUT = 4 * 3600      # [s] the fast suite, recompiled with bounds checks, on 2 cores


@pytest.mark.slow
def test_unit_and_verification_tests_pass_with_bounds_checks(tmp_path):
    env = dict(os.environ, NUMBA_BOUNDSCHECK="1", NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-m", "not slow",
         str(REPO / "tests" / "unit"), str(REPO / "tests" / "verification")],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=TIMEOUT)
    output = result.stdout + result.stderr
    assert output.count("IndexError") == 0, output[-5000:]
    assert result.returncode == 0, output[-5000:]
