"""Figure helpers: snapshot choice, probe masking, provenance names and saved metadata."""
import json

import numpy as np
import xarray as xr
from PIL import Image

from scoursph.figures.fig03_snapshots import nearest_indices
from scoursph.figures.fig05_06_turbulence import in_the_flow
from scoursph.figures.style import add_provenance, figure, save_figure, scene_names


def test_nearest_indices_pick_each_snapshot_once_in_time_order():
    times = [0.0, 0.5, 1.0, 1.5, 2.0]
    assert nearest_indices(times, [1.9, 0.1, 0.2, 1.1]) == [0, 2, 4]


def test_probes_at_rest_inside_the_bed_are_left_out():
    stats = xr.Dataset({"U": ("probe", [0.0, 0.2, 0.0]), "U_prime": ("probe", [0.0, 0.1, 0.05]),
                        "W_prime": ("probe", [0.0, 0.05, 0.0])})
    assert list(in_the_flow(stats)["U_prime"].values) == [0.1, 0.05]


def test_scene_names_of_several_runs():
    prov = {"scene": "name: a\nx: 1\n---\nname: b\n---\nname: a\n"}
    assert scene_names(prov) == "a, b"
    assert scene_names({}) == "unknown scene"


def test_saved_png_carries_profile_and_provenance(tmp_path):
    params = {"profile": "test", "profile_label": "test profile: coarse", "dpi": 50,
              "width_in": 4.0, "figure": "demo"}
    fig, axes = figure(params, height_in=2.0)
    axes[0, 0].plot([0, 1], [0, 1])
    prov = {"scene": "name: demo\n", "config": json.dumps(params), "package_version": "x",
            "git_revision": "abc"}
    save_figure(fig, {"png": str(tmp_path / "f.png")}, prov, params, "note")
    image = Image.open(tmp_path / "f.png")
    assert image.size == (200, 100)
    assert image.text["git_revision"] == "abc" and image.text["Title"] == "demo"
    assert np.asarray(image).std() > 0


def test_a_long_footer_note_is_wrapped_to_the_figure_width(tmp_path):
    # a note of 400 characters on a 4 in wide figure: every line within 20 characters per
    # inch (80), every word kept, the footer inside the figure
    params = {"profile": "test", "dpi": 50, "width_in": 4.0, "figure": "demo"}
    fig, axes = figure(params, height_in=2.0)
    axes[0, 0].plot([0, 1], [0, 1])
    note = " ".join(f"word{k:02d}" for k in range(57))
    lines = add_provenance(fig, "demo", "test", note)
    footer = fig.texts[-1].get_text().split("\n")
    assert lines == len(footer) and lines >= 5
    assert max(len(line) for line in footer) <= 80
    assert " ".join(footer).split()[-57:] == note.split()
