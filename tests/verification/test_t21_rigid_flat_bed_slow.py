"""The hydraulics of T21 on a rigid flat bed (config/scenes/t21_rigid_flat_bed.yaml, issue 23):
critical inflow q = 0.0329 m^2/s over the crest, the bed slope S0 = 0.0086 as a tilted
gravity, the outflow buffer holding h2 (velocity: hold_depth) and the inlet regulating the net
discharge (regulation: net_discharge). References: the imposed h2 = 0.056 m (paper Sect. 3.1)
and q = U_c h_c (Table 1). Targets of issue 23, Sect. 1: over every 5 s window after the first
10 s, the water depth over x = 1.0-1.15 m (mean of the dx-wide bins' top of the water column
above the original bed, snapshots every 0.25 s) within 5 % of h2, and entered minus backflow
within 1 % of rho q. Both are measured by scoursph.post.open_channel.
Measured at dx = 12.5 mm over 0-30 s: see docs/t21_scour.md ("The channel's hydraulics").
Marked slow (a few minutes on one thread): ``pytest -m slow -k rigid_flat_bed``.
"""
import pytest

from scoursph.io import read_log
from scoursph.post.open_channel import depth_windows, discharge_windows, windows
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import SCENES

H2 = 0.056                  # [m] outlet depth (paper Sect. 3.1)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("t21_rigid_flat_bed")
    scene = load_scene(SCENES / "t21_rigid_flat_bed.yaml", ["resolution.dx=0.0125"])
    summary = run_scene(scene, out, progress=False)
    assert summary.status == "complete", summary.message
    # the windows end at the log's last line (a few steps before the end time), where the
    # discharge counters were last written
    return out, windows(10.0, float(read_log(out)["t"].iloc[-1]), 5.0)


@pytest.mark.slow
def test_outlet_holds_h2_over_every_5_s_window(run):
    out, spans = run
    table = depth_windows(out, (1.0, 1.15), spans)
    print(table.to_string(index=False))
    assert len(table) == 4
    assert (abs(table["depth_m"] / H2 - 1.0) < 0.05).all()


@pytest.mark.slow
def test_net_discharge_is_q_over_every_5_s_window(run):
    out, spans = run
    table = discharge_windows(out, spans)
    print(table.to_string(index=False))
    assert (abs(table["net_error"]) < 0.01).all()
