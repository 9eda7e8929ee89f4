"""Start-delay diagnostic of the dam-break front (post.surge.best_start_delay)."""
import numpy as np
import pytest

from scoursph.post.surge import best_start_delay


def test_best_start_delay_recovers_a_known_delay():
    # a front Z(T) = 1 + 1.3 T measured by an experiment that started 0.23 late
    simulated_t = np.linspace(0.0, 3.0, 301)
    measured_t = np.linspace(0.4, 2.5, 12)
    measured_z = 1.0 + 1.3 * (measured_t - 0.23)
    delay, rms = best_start_delay(simulated_t, 1.0 + 1.3 * simulated_t, measured_t,
                                  measured_z, max_delay=0.5)
    assert delay == pytest.approx(0.23, abs=1e-9)      # on the 0.01 grid
    assert rms < 1e-12                                  # linear interpolation of a line
    none, rms_none = best_start_delay(simulated_t, 1.0 + 1.3 * simulated_t, measured_t,
                                      1.0 + 1.3 * measured_t, max_delay=0.5)
    assert none == 0.0 and rms_none < 1e-12
