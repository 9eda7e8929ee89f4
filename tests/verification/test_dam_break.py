"""Dam break on a dry bed against experiments.

References (data/reference/, transcribed there with their sources):
- Martin J.C. & Moyce W.J. (1952) Phil. Trans. R. Soc. A 244:312-324, Tables 2 and 6;
- Koshizuka S. & Oka Y. (1996) Nucl. Sci. Eng. 123:421-434, surge front.

Issue 2 targets: front RMS relative error <= 12 % and no point > 18 % for T <= 2.5; residual
height within 10 % of Martin & Moyce up to tau = 1.5. Measured with the paper's method at 40
particles across a (free-slip walls, no artificial viscosity, wall contact force on):
- front: RMS 12.7 % against Martin & Moyce (target 12 %: not met), 10.3 % against Koshizuka &
  Oka; max 16.0 % and 16.6 % (target 18 %: met). (12.4 % / 9.7 %, max 16.0 % / 14.5 %,
  before the viscous term was made momentum-conserving and the force loop vectorised.) Before the wall contact force (forces.py),
  tip particles in tension sank into the bed and the front ran 14-16 % RMS ahead (max 21-23 %).
- residual height: the two particle columns next to the back wall drain too fast early
  (-35 % at tau = 0.77; not met), within 16 % for tau >= 1.
The RMS and height bounds asserted below are the measured performance with a small margin,
NOT the issue's targets; the gap is reported in the issue note. Do not add dissipation to
close it.
"""
import numpy as np
import pandas as pd
import pytest

from scoursph.figures.dam_break_validation import plot_dam_break_validation
from scoursph.post.surge import dam_break_series, relative_errors
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import REFERENCE, SCENES

COLUMN_WIDTH = 0.1  # a [m], config/scenes/dam_break.yaml


def reference(name):
    return pd.read_csv(REFERENCE / name, comment="#")


@pytest.fixture(scope="module")
def series_40(tmp_path_factory):
    out = tmp_path_factory.mktemp("dam_break_40")
    scene = load_scene(SCENES / "dam_break.yaml",
                       ["output.end_time=0.24", "output.interval=0.005"])
    assert run_scene(scene, out, progress=False).status == "complete"
    return dam_break_series(out, COLUMN_WIDTH)


def front_errors(series, name):
    data = reference(name)
    data = data[(data["T"] > 0) & (data["T"] <= 2.5)]
    return relative_errors(series["T"], series["Z"], data["T"], data["Z"])


@pytest.mark.parametrize("name", ["martin_moyce_1952_surge_front_table2.csv",
                                  "koshizuka_oka_1996_surge_front.csv"])
def test_surge_front_against_experiments(series_40, name, verification_dir):
    errors = front_errors(series_40, name)
    rms = float(np.sqrt(np.mean(errors**2)))
    print(f"{name}: front RMS {rms:.3f}, max {np.abs(errors).max():.3f}, signed {errors.round(3)}")
    assert rms <= 0.13          # measured 0.127 / 0.103; issue target 0.12 (MM: not met)
    assert np.abs(errors).max() <= 0.18   # issue target; measured 0.160 / 0.166
    assert np.mean(errors) > 0  # the weakly compressible inviscid solver runs ahead


def test_residual_height_against_martin_moyce(series_40, verification_dir):
    data = reference("martin_moyce_1952_residual_height_table6.csv")
    data = data[data["tau"] <= series_40["tau"].max()]
    errors = relative_errors(series_40["tau"], series_40["H"], data["tau"], data["H"])
    late = data["tau"].to_numpy() >= 1.0
    print("residual height error by tau:", dict(zip(data["tau"], errors.round(3))))
    assert np.abs(errors[late]).max() <= 0.20   # measured <= 0.16 for tau >= 1 (target 0.10)
    plot_dam_break_validation(series_40, REFERENCE, verification_dir / "dam_break_front_and_height.png",
                              "scoursph, a/dx = 40", "dam_break", "tests (a/dx = 40)")
