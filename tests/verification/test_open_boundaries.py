"""Inflow and outflow buffers on the fixed-bed sill scene (T21 geometry, paper Sect. 2), with
both integrators (numerics.integrator: two_stage, the paper's; lagged_predictor, whose
predictor reuses the last step's rates and holds an inflow particle released into the flow
at its buffer's motion until it has rates of its own)."""
import numpy as np
import pytest

from scoursph.io import read_log
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import SCENES

RHO, U_C, H1 = 1000.0, 0.686, 0.048     # config/scenes/sill_fixed_bed.yaml (Table 1)
TARGET = RHO * U_C * H1                  # 32.93 kg/m/s per unit width
REMOVED = ("removed_mass_kg_per_m", "backflow_mass_kg_per_m", "escaped_mass_kg_per_m")


@pytest.fixture(scope="module", params=["two_stage", "lagged_predictor"])
def log(tmp_path_factory, request):
    out = tmp_path_factory.mktemp("sill")
    scene = load_scene(SCENES / "sill_fixed_bed.yaml",
                       ["output.end_time=3.0", "output.interval=1.0", "output.log_every=10",
                        f"numerics.integrator={request.param}"])
    summary = run_scene(scene, out, progress=False)
    assert summary.status == "complete", summary.message
    return read_log(out)


def test_mass_balance_closes(log):
    """stored(t) - stored(0) = created - removed (outlet, backflow over the inlet, splashes):
    no particle appears or vanishes elsewhere. Tolerance 1 % of the inflow (issue 4);
    particle accounting makes it round-off."""
    stored = log["stored_mass_kg_per_m"] - log["stored_mass_kg_per_m"].iloc[0]
    created = log["created_mass_kg_per_m"] - log["created_mass_kg_per_m"].iloc[0]
    removed = sum(log[key] - log[key].iloc[0] for key in REMOVED)
    inflow = log["entered_mass_kg_per_m"].iloc[-1]
    imbalance = np.abs(stored - (created - removed)).max()
    assert imbalance < 0.01 * inflow
    assert imbalance < 1e-9 * inflow     # in fact exact up to round-off


def test_inflow_rate_in_every_one_second_window(log):
    """Mass entering the domain per 1 s window after a 1 s start-up: within 1 % of rho U_c h1."""
    t = log["t"].to_numpy()
    entered = log["entered_mass_kg_per_m"].to_numpy()
    for start in (1.0, 2.0):
        a, b = np.interp([start, start + 1.0], t, entered)
        rate = b - a
        print(f"window {start:.0f}-{start + 1:.0f} s: {rate:.3f} kg/m/s, target {TARGET:.3f}")
        assert abs(rate / TARGET - 1.0) < 0.01


def test_buffer_counts_are_logged(log):
    assert (log["n_inflow"] > 0).all() and (log["n_outflow"] > 0).iloc[-1]
    assert log["n_removed"].iloc[-1] > 0


def test_the_lagged_predictor_evaluates_the_rates_once_per_step(log, request):
    """Lagged predictor: one evaluation of the rates at the start and one per step, whatever
    the sorts, the inflow's releases, the outlet's removals and the passages into the outflow
    buffer did in between (the rates follow the particles; an entrant keeps its buffer's
    motion for the predictor's half step). The two-stage scheme: two per step."""
    last = log.iloc[-1]
    steps, evaluations = int(last["step"]), int(last["n_evaluations"])
    print(f"{steps} steps, {evaluations} evaluations, {int(last['n_entered'])} particles entered")
    lagged = request.node.callspec.params["log"] == "lagged_predictor"
    assert evaluations == 1 + (1 if lagged else 2) * steps
