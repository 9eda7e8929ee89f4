"""scoursph.post.comparison: window statistics and agreement against hand values."""
import numpy as np
import pytest
import xarray as xr

from scoursph.post.comparison import bed_agreement, field_agreement, window_statistics


def grids(values_u, values_w, sediment=0.0):
    t = np.arange(len(values_u), dtype=float)
    shape = (len(t), 3, 4)
    u = np.broadcast_to(np.asarray(values_u, dtype=float)[:, None, None], shape)
    w = np.broadcast_to(np.asarray(values_w, dtype=float)[:, None, None], shape)
    return xr.Dataset({"u": (("time", "z", "x"), u), "w": (("time", "z", "x"), w),
                       "fraction_sediment": (("time", "z", "x"), np.full(shape, sediment))},
                      coords={"time": t, "z": [0.0, 0.01, 0.02], "x": [0.0, 0.1, 0.2, 0.3]})


def test_window_statistics_by_hand():
    """u = 1, 3 and w = 0, 2 over two snapshots: U = 2, W = 1, V = sqrt 5, alpha = 26.57 deg,
    var u = var w = 1, so U' = W' = 1 / U_c and K = 1 / U_c^2."""
    stats = window_statistics(grids([1.0, 3.0], [0.0, 2.0]), 0.0, 1.0, u_c=2.0)
    np.testing.assert_allclose(stats["V"].values, np.sqrt(5.0))
    np.testing.assert_allclose(stats["alpha"].values, np.degrees(np.arctan(0.5)))
    np.testing.assert_allclose(stats["U_prime"].values, 0.5)
    np.testing.assert_allclose(stats["K_norm"].values, 0.25)
    assert stats.attrs["snapshots"] == 2


def test_nodes_inside_the_bed_do_not_count():
    stats = window_statistics(grids([1.0, 3.0], [0.0, 2.0], sediment=0.9), 0.0, 1.0, u_c=2.0)
    assert np.isnan(stats["V"].values).all()
    window = {"x_min": 0.0, "x_max": 1.0, "z_min": 0.0, "z_max": 1.0}
    assert field_agreement(stats, stats, window)["V"]["n"] == 0


def test_bed_agreement_interpolates_the_model_at_the_reference_points():
    """Model z = -x on [0, 1]; reference points x = 0.25, 0.5, 0.75 at z = -0.25, -0.5, -0.5:
    P = (-0.25, -0.5, -0.75), O = (-0.25, -0.5, -0.5), mean O = -5/12."""
    p = np.array([-0.25, -0.5, -0.75])
    o = np.array([-0.25, -0.5, -0.5])
    expected = 1 - 0.0625 / np.sum((np.abs(p - o.mean()) + np.abs(o - o.mean())) ** 2)
    found = bed_agreement([0.0, 1.0], [0.0, -1.0], [0.25, 0.5, 0.75, 2.0], list(o) + [9.0],
                          (0.0, 1.0))
    assert found["willmott_index"] == pytest.approx(expected, rel=1e-12)
    assert found["n"] == 3
