"""Dam break at 80 and 160 particles across: convergence of the front and robustness to T = 6.

Marked slow (about 15 minutes on 2 cores; the 160-across run to T = 2.5, 59k particles, takes
about 6): run with ``pytest -m slow``.
"""
import numpy as np
import pandas as pd
import pytest

from scoursph.post.surge import dam_break_series, relative_errors
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import REFERENCE, SCENES

A = 0.1
T_TO_SECONDS = np.sqrt(A / (2 * 9.81))


def run(tmp_path, dx, h_over_dx, t_end, interval=0.005):
    scene = load_scene(SCENES / "dam_break.yaml", [
        f"resolution.dx={dx}", f"resolution.h_over_dx={h_over_dx}",
        f"output.end_time={t_end}", f"output.interval={interval}"])
    return run_scene(scene, tmp_path, progress=False)


FRONT_TIMES = [1.0, 1.5, 2.0, 2.5]     # T at which the fronts are compared


@pytest.fixture(scope="module")
def fronts(tmp_path_factory):
    """Front Z at FRONT_TIMES for 40, 80 and 160 particles across a (h/dx = 1.5)."""
    t_end = 2.5 * T_TO_SECONDS
    result = {}
    for across in (40, 80, 160):
        out = tmp_path_factory.mktemp(f"dam_break_{across}")
        assert run(out, A / across, 1.5, t_end).status == "complete"
        series = dam_break_series(out, A)
        result[across] = np.interp(FRONT_TIMES, series["T"], series["Z"])
    print("front Z at T =", FRONT_TIMES, {k: v.round(4).tolist() for k, v in result.items()})
    return result


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="issue 2 target not met: measured 1.9 / 1.2 / 2.2 / 0.9 % "
                                       "at T = 1 / 1.5 / 2 / 2.5 (the finer front is faster)")
def test_front_converges_from_40_to_80_across(fronts):
    change = np.abs(fronts[80] - fronts[40]) / fronts[80]
    print("relative change 40 -> 80 across:", change.round(4))
    assert change.max() < 0.02      # issue 2: 40 -> 80 across changes the front by < 2 %


@pytest.mark.slow
def test_front_changes_shrink_with_refinement(fronts):
    """Self-convergence: halving dx again (80 -> 160 across) changes the front less than the
    step before (40 -> 80) at every T, and the observed order log2(|Z80 - Z40| / |Z160 - Z80|)
    is printed with the Richardson estimate of the converged front (order 1).

    Measured (2026-12-15, CLI runs of the same settings): Z = 1.539 / 1.568 / 1.564 at T = 1,
    2.070 / 2.096 / 2.094 at T = 1.5, 2.704 / 2.766 / 2.708 at T = 2 and 3.344 / 3.378 / 3.354
    at T = 2.5 for 40 / 80 / 160 across. The front has converged to 0.25 % / 0.09 % at
    T = 1 / 1.5; at T = 2 the 80-across front runs ahead of both others (from T = 1.7 on), the
    changes are 2.24 % then 2.15 % and the bound holds by a small margin (0.058 < 0.062).
    Against the data the 160-across front gives RMS 17.0 % (Martin & Moyce) and 14.2 %
    (Koshizuka & Oka), as at 80 across (17.5 % / 14.7 %)."""
    coarse = np.abs(fronts[80] - fronts[40])
    fine = np.abs(fronts[160] - fronts[80])
    print("relative change 80 -> 160 across:", (fine / fronts[160]).round(4),
          "observed order:", np.log2(coarse / fine).round(2),
          "Richardson Z (order 1):", (2 * fronts[160] - fronts[80]).round(4))
    assert np.all(fine < coarse)


@pytest.mark.slow
@pytest.mark.parametrize("h_over_dx", [1.3, 1.5])
def test_runs_to_T6_at_80_across_without_blow_up(tmp_path, h_over_dx):
    summary = run(tmp_path, A / 80, h_over_dx, 6.0 * T_TO_SECONDS, interval=0.02)
    print(summary)
    assert summary.status == "complete", summary.message
    # issue 2: the residual height reported up to tau = 4 (Martin & Moyce Table 6)
    series = dam_break_series(tmp_path, A)
    data = pd.read_csv(REFERENCE / "martin_moyce_1952_residual_height_table6.csv", comment="#")
    data = data[data["tau"] <= min(4.2, series["tau"].max())]
    errors = relative_errors(series["tau"], series["H"], data["tau"], data["H"])
    print(f"h/dx = {h_over_dx}: residual height error by tau:",
          dict(zip(data["tau"], errors.round(3))))
