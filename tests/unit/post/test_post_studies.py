"""The measures of the studies: Pareto front, dam-break errors, pressure noise, run classes."""
import numpy as np
import pandas as pd

from scoursph.post.dam_break_accuracy import front_and_height_errors
from scoursph.post.pareto import pareto_front
from scoursph.post.stability import classify, column_scatter, pressure_noise

from ...conftest import REFERENCE


def test_pareto_front_keeps_only_the_undominated_points():
    # (cost, error): (1, 5) and (2, 3) and (4, 1) trade off; (3, 4) is beaten by (2, 3);
    # a NaN error (a failed run) is never on the front
    cost = [1.0, 2.0, 3.0, 4.0, 0.5]
    error = [5.0, 3.0, 4.0, 1.0, np.nan]
    assert pareto_front(cost, error).tolist() == [True, True, False, True, False]


def test_a_run_that_follows_interfoam_exactly_has_zero_front_error():
    """The interFoam series itself as the 'run': its error against interFoam is 0 (exact up
    to interpolation at the same times)."""
    foam = pd.read_csv(REFERENCE / "interfoam_dam_break_front.csv", comment="#")
    series = pd.DataFrame({"T": foam["T"], "Z": foam["Z_slip_a40"],
                           "tau": foam["T"] / np.sqrt(2.0), "H": np.ones(len(foam))})
    errors = front_and_height_errors(series, REFERENCE)
    assert errors["front_rms_interfoam"] < 1e-12


def test_a_run_that_stops_early_has_no_front_error():
    series = pd.DataFrame({"T": [0.0, 1.0], "Z": [1.0, 1.5], "tau": [0.0, 0.7], "H": [1.0, 0.9]})
    errors = front_and_height_errors(series, REFERENCE)
    assert np.isnan(errors["front_rms_interfoam"]) and np.isnan(errors["height_max_error"])


def test_pressure_noise_is_the_ringing_about_the_running_mean():
    """A sensor that jumps to 1000 Pa and rings with +-100 Pa every other sample, 0.01 s
    apart: the running mean over 0.05 s (5 samples) of that ringing is +-20 Pa, so the
    departure from it is +-80 Pa in the interior (a little less in the partial windows at the
    end), 0.08 of a scale of 1000 Pa; the impact is the first sample above 5 % of the scale."""
    t = np.arange(400) * 0.01
    p = np.where(t < 0.1, 0.0, 1000.0 + 100.0 * (-1.0) ** np.arange(400))
    impact, noise = pressure_noise(pd.DataFrame({"t_s": t, "p_Pa": p}), 1000.0)
    assert abs(impact - 0.1) < 1e-9
    assert abs(noise - 0.08) < 0.001


def test_pressure_noise_of_a_sensor_never_hit_is_nan():
    series = pd.DataFrame({"t_s": [0.0, 0.1], "p_Pa": [0.0, 1.0]})
    assert all(np.isnan(pressure_noise(series, 1000.0)))


def test_classes():
    assert classify("unstable", 0.0, 0.0) == "failed"
    assert classify("complete", 0.02, 0.01) == "inaccurate"       # density error above 1 %
    assert classify("complete", 0.005, 0.12) == "inaccurate"      # front 12 % off
    assert classify("complete", 0.005, float("nan")) == "inaccurate"
    assert classify("complete", 0.005, 0.05) == "stable"


def test_bed_scatter_is_the_departure_from_the_hydrostatic_line():
    """Two columns of 10 particles (0.01 m apart in z), p = 5000 - 19 500 z [Pa] (a bed's
    linear pressure) plus a pattern +10, -10, -10, +10, ... on the 8 particles below the top
    two rows: a pattern orthogonal to a constant and to z, so the fitted line is the linear
    part and the scatter is exactly 10 Pa in each column; the top two rows are left out
    (there they carry 1000 Pa)."""
    dx = 0.01
    z_col = np.arange(10) * dx
    pattern = 10.0 * np.array([1, -1, -1, 1, 1, -1, -1, 1])
    x, z, p = [], [], []
    for column in range(2):
        x += [column * 2 * dx + 0.005] * 10
        z += list(z_col)
        p += list(5000.0 - 19500.0 * z_col[:8] + pattern) + [1000.0, 1000.0]
    scatter = column_scatter(np.array(x), np.array(z), np.array(p), dx)
    assert len(scatter) == 2
    assert np.allclose(scatter, 10.0, atol=1e-9)
