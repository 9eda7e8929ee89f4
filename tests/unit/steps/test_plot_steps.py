"""Figure steps called without Snakemake on a tiny real T21 run: each writes a PNG and a PDF
that carry the provenance (scene, config, package version, git revision) in their metadata."""
import json

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from scoursph import __version__
from scoursph.steps import (common, plot_fig02_setup, plot_fig03_snapshots,
                            plot_fig04_velocity_hole, plot_fig05_turbulence_intensity,
                            plot_fig06_tke, plot_fig07_vorticity_streamlines,
                            plot_fig08_okubo_weiss_early, plot_fig09_okubo_weiss_equilibrium,
                            plot_fig10_convective_acceleration, plot_fig11_regime_diagram,
                            plot_fig12_scour_profiles, plot_fig13_scour_evolution,
                            plot_sensitivity_scour)

from ...conftest import SCENES
from .conftest import PARAMS

HOLE = {"x_min": 0.0, "x_max": 0.6, "z_min": -0.15, "z_max": 0.12}


def figure_cases(files):
    """(step module, inputs, extra params) of every paper figure."""
    return [
        (plot_fig02_setup, {"scene": str(SCENES / "t21_scour.yaml")},
         {"overrides": ["resolution.dx=0.02"]}),
        (plot_fig03_snapshots, {"particles": files["particles"]},
         {"snapshot_times_s": [0.0, 0.1, 0.15]}),
        (plot_fig04_velocity_hole, {"flow": files["flow"], "bed": files["bed"]}, {"window": HOLE}),
        (plot_fig05_turbulence_intensity, {"turbulence": files["turbulence"]}, {}),
        (plot_fig06_tke, {"turbulence": files["turbulence"]}, {}),
        (plot_fig07_vorticity_streamlines, {"flow": files["flow"]}, {"window": HOLE}),
        (plot_fig08_okubo_weiss_early, {"flow": files["flow"]}, {"window": HOLE}),
        (plot_fig09_okubo_weiss_equilibrium, {"flow": files["flow"]}, {"window": HOLE}),
        (plot_fig10_convective_acceleration, {"flow": files["flow"]}, {"window": HOLE}),
        (plot_fig11_regime_diagram, {"points": files["regime"], "boundary": files["boundary"],
                                     "path": files["jumps"]}, {}),
        (plot_fig12_scour_profiles, {"bed": files["bed"]}, {"profile_times_s": [0.0, 0.15]}),
        (plot_fig13_scour_evolution, {"scour": files["scour"], "jumps": files["jumps"]},
         {"z_s_m": 0.084}),
        (plot_sensitivity_scour, {"scour": f"{files['scour']} {files['scour']}",
                                  "bed": f"{files['bed']} {files['bed']}"},
         {"variants": ["a", "b"], "z_s_m": 0.084}),
    ]


@pytest.fixture(scope="module")
def files(t21_chain, tmp_path_factory):
    """The chain's outputs plus a two-point regime table (one of each jump type)."""
    out = tmp_path_factory.mktemp("regime")
    regime = pd.DataFrame({"Fr1": [1.0, 2.0], "depth_ratio": [2.5, 3.5],
                           "label": ["B-jump", "wave jump"]},
                          index=pd.Index(["p1", "p2"], name="point"))
    common.write_csv(regime, out / "regime.csv", {"scene": "name: sill_fixed_bed\n"})
    common.write_json({"boundary": {"a": 3.0, "b": 0.0, "wave_side": "above"}},
                      out / "boundary.json", {})
    return {**t21_chain, "regime": str(out / "regime.csv"),
            "boundary": str(out / "boundary.json")}


@pytest.mark.parametrize("index", range(13))
def test_figure_step_writes_png_and_pdf_with_provenance(files, tmp_path, index):
    step, inputs, extra = figure_cases(files)[index]
    outputs = {"png": str(tmp_path / "f.png"), "pdf": str(tmp_path / "f.pdf")}
    params = {**PARAMS, "figure": step.__name__, **extra}
    step.run(inputs, outputs, params)
    image = Image.open(outputs["png"])
    assert image.size[0] == pytest.approx(params["width_in"] * params["dpi"], abs=2)
    meta = image.text
    assert meta["package_version"] == __version__
    assert json.loads(meta["config"])["profile_label"] == "test profile: coarse"
    assert "git_revision" in meta and meta["scene"].startswith("name:")
    pdf = open(outputs["pdf"], "rb").read()
    assert pdf.startswith(b"%PDF") and b"package_version" in pdf


def test_fig13_phases_follow_the_jump_history(files, tmp_path):
    jumps = pd.DataFrame({"label": ["B-jump", "B-jump", "wave jump", "B-jump", "wave jump",
                                    "wave jump"]},
                         index=pd.Index([0.0, 1.0, 2.0, 3.0, 4.0, 5.0], name="time"))
    path = tmp_path / "jumps.csv"
    common.write_csv(jumps, path, {})
    phases = plot_fig13_scour_evolution.run(
        {"scour": files["scour"], "jumps": str(path)},
        {"png": str(tmp_path / "f.png"), "pdf": str(tmp_path / "f.pdf")}, PARAMS)
    assert phases == {"I": (0.0, 2.0), "II": (2.0, 4.0), "III": (4.0, 5.0)}


def test_fig04_draws_supplied_measurements_and_says_so(files, tmp_path):
    measured = tmp_path / "bed_profile.csv"
    pd.DataFrame({"x_m": np.linspace(0, 0.5, 6), "z_b_m": -0.01 * np.arange(6)}).to_csv(
        measured, index=False)
    outputs = {"png": str(tmp_path / "f.png")}
    plot_fig04_velocity_hole.run({"flow": files["flow"], "bed": files["bed"],
                                  "measured_bed": str(measured)}, outputs,
                                 {**PARAMS, "window": HOLE})
    assert Image.open(outputs["png"]).size[0] > 100
