"""Sequent depths from a run directory: a synthetic moving jump built to satisfy Belanger in
its own frame (scoursph.post.sequent)."""
import json

import numpy as np
import pytest

from scoursph.io.snapshots import SnapshotWriter
from scoursph.post.depth import belanger_ratio
from scoursph.post.sequent import sequent_depth_table

G, DX = 9.81, 0.005
H1, U1, SPEED = 0.03, 1.9, -0.04        # inflow depth [m], velocity [m/s], toe speed [m/s]


def column_lattice(x_start, x_end, depth, velocity):
    """Particle centres of a water column of the given depth (a multiple of DX) [m, m/s]."""
    xs = np.arange(x_start + DX / 2, x_end, DX)
    zs = (np.arange(int(round(depth / DX))) + 0.5) * DX
    x, z = (a.ravel() for a in np.meshgrid(xs, zs))
    return x, z, np.full(x.size, velocity)


RAMP = 0.15   # [m]: the depth rises linearly from h1 to h2 over this length, toe at its middle


def write_run(path, times, h2):
    config = {"name": "synthetic_jump", "resolution": {"dx": DX, "h_over_dx": 1.5}}
    writer = SnapshotWriter(path, {"config": json.dumps(config)})
    for step, t in enumerate(times):
        start = 0.5 + SPEED * t - 0.5 * RAMP        # ramp start [m]
        parts = [column_lattice(0.0, start, H1, U1)]
        for x0 in np.arange(start, start + RAMP, DX):                  # one column per DX
            depth = DX * round((H1 + (h2 - H1) * (x0 - start) / RAMP) / DX)
            parts.append(column_lattice(x0 - DX / 2, x0 + DX / 2 - 1e-12, depth, U1 * H1 / depth))
        parts.append(column_lattice(start + RAMP, 2.0, h2, U1 * H1 / h2))
        x, z, u = (np.concatenate(a) for a in zip(*parts))
        n = x.size
        writer.write(t, step, dict(x=x, z=z, u=u, w=np.zeros(n), rho=np.full(n, 1000.0),
                                   p=np.zeros(n), mass=np.full(n, 1000.0 * DX * DX),
                                   phase=np.zeros(n, np.int8), kind=np.zeros(n, np.int8),
                                   pid=np.arange(n)))
    writer.finish("complete", {})


def test_moving_jump_matches_belanger_in_its_own_frame(tmp_path):
    # h2 from Belanger with the jump-frame Froude number (U1 - c) / sqrt(g h1), rounded to the
    # lattice (DX / 2 = 2.5 mm): the jump-frame ratio is 1 within that rounding, the fixed
    # frame misses it by the toe speed's share
    exact = H1 * belanger_ratio((U1 - SPEED) / np.sqrt(G * H1))
    h2 = DX * round(exact / DX)
    write_run(tmp_path, np.arange(0.0, 3.01, 0.25), h2)
    table = sequent_depth_table(tmp_path, H1, h2, 2.0, start_up=1.0)
    assert len(table) == 9                                   # t = 1.0 ... 3.0 s
    # the toe (mid-depth crossing) is interpolated between 0.05 m bins; with the binned toe
    # the median speed here was -0.06 m/s for -0.04 (about 1 % in the jump-frame ratio)
    assert table.toe_speed_m_s.median() == pytest.approx(SPEED, abs=0.005)
    assert table.h1_m.to_numpy() == pytest.approx(H1, rel=1e-12)
    assert table.h2_m.to_numpy() == pytest.approx(h2, rel=1e-12)
    assert table.ratio_jump_frame.median() == pytest.approx(h2 / exact, rel=0.02)
    fixed = (h2 / H1) / belanger_ratio(U1 / np.sqrt(G * H1))
    assert table.ratio_fixed_frame.median() == pytest.approx(fixed, rel=1e-9)
