"""Rule plot_fig02_setup: Fig. 2, the T21 set-up and initial conditions (from the scene, t = 0).

    python -m scoursph.steps.plot_fig02_setup --in scene=SCENE.yaml --out png=F.png --out pdf=F.pdf
           --params '{"overrides": ["resolution.dx=0.012", ...], ...style}'
"""
import sys

import yaml

from ..figures.fig02_setup import plot_setup
from ..figures.style import save_figure
from ..scene import load_scene
from ..scene.initial import initial_columns
from . import common


def run(inputs, outputs, params):
    scene = load_scene(inputs["scene"], params.get("overrides", []))
    fig = plot_setup(initial_columns(scene), scene.config, params)
    prov = common.provenance(params)
    prov["scene"] = yaml.safe_dump(scene.config, sort_keys=False)
    save_figure(fig, outputs, prov, params, f"dx = {scene.dx * 1000:g} mm")


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
