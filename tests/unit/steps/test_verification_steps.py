"""The verification figure steps (dam break, rigid-bed sill) carry the provenance too."""
import json

import pandas as pd
from PIL import Image

from scoursph.steps import plot_dam_break_validation, plot_flow_field

from ...conftest import REFERENCE, run_scene_file


def test_dam_break_and_flow_field_figures_carry_provenance(tmp_path):
    run = run_scene_file("dam_break", tmp_path / "run", ["resolution.dx=0.02",
                                                          "output.end_time=0.03",
                                                          "output.interval=0.01"])
    csv = tmp_path / "d.csv"
    plot_dam_break_validation.run(run, REFERENCE, tmp_path / "d.png", csv, 0.1, "test", "test")
    first = csv.read_text().splitlines()[0]
    assert json.loads(first[len("# provenance: "):])["scene"].startswith("name: dam_break")
    series = pd.read_csv(csv, comment="#")
    assert series["T"].iloc[0] == 0.0 and len(series) == 4      # t = 0, 0.01, 0.02, 0.03 s
    plot_flow_field.run(run, tmp_path / "f.png", 0.0, None, "test")
    for name in ("d.png", "f.png"):
        text = Image.open(tmp_path / name).text
        assert text["scene"].startswith("name: dam_break") and "git_revision" in text
