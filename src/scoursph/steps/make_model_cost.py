"""Rule make_model_cost: which sweeps and terms each scene runs and their cost per
particle-step, and what dropping an optional term saves and changes.

    python -m scoursph.steps.make_model_cost [--in speed_accuracy=study.csv] --out csv=...
           --out png=... --params JSON

params: scenes [{name, scene: path, overrides: [...]}], calls (timing calls per sweep),
style. Each scene is built and timed in this process (``post.model_cost``; the thread count
is the rule's). With the speed-accuracy study's CSV, the dam-break terms that it drops
(renormalization, density diffusion) get the wall time saved and the change of the front
error against interFoam at the same a/dx, measured there.
"""
import sys

import pandas as pd

from ..figures.studies import plot_model_cost
from ..post.model_cost import sweep_costs
from ..scene import load_scene
from . import common

DROPPED_TERMS = {"no_renormalization": "kernel-gradient renormalization",
                 "no_density_diffusion": "density diffusion"}


def term_rows(study: pd.DataFrame) -> pd.DataFrame:
    """Per dropped term: wall time saved [%] and change of the front error [percentage points]
    against the paper's method at the same a/dx."""
    dam = study[study["scene"] == "dam_break"]
    rows = []
    for variant, term in DROPPED_TERMS.items():
        for _, r in dam[dam["variant"] == variant].iterrows():
            base = dam[(dam["variant"] == "paper") & (dam["a_over_dx"] == r["a_over_dx"])]
            if base.empty:
                continue
            b = base.iloc[0]
            saved = 1.0 - r["wall_time_s"] / b["wall_time_s"]
            change = 100 * (r["front_rms_interfoam"] - b["front_rms_interfoam"])
            if r["status"] != "complete":
                note = f"needed: without it the run fails ({r['status']})"
            elif change <= 0.1:     # 0.1 percentage points: below the resolution's own scatter
                note = "costs more than it changes (the front error does not rise)"
            else:
                note = "worth its cost: dropping it raises the front error"
            rows.append({"scene": f"dam_break a/{r['a_over_dx']:g}", "sweep": f"drop {term}",
                         "time_saved": saved, "front_error_change_pp": change, "note": note})
    return pd.DataFrame(rows)


def run(inputs, outputs, params):
    tables = []
    for spec in params["scenes"]:
        scene = load_scene(spec["scene"], spec.get("overrides", []))
        tables.append(sweep_costs(scene, params.get("calls", 20)).assign(scene=spec["name"]))
    table = pd.concat(tables, ignore_index=True)
    if "speed_accuracy" in inputs:
        terms = term_rows(pd.read_csv(inputs["speed_accuracy"], comment="#"))
        print(terms.to_string(index=False))
        table = pd.concat([table, terms], ignore_index=True)
    prov = common.provenance(params, list(inputs.values()))
    prov["scene"] = "\n---\n".join(f"name: {spec['name']}" for spec in params["scenes"])
    common.write_csv(table, outputs["csv"], prov, index=False)
    plot_model_cost(table[table["ns_per_particle_step"].notna()], outputs, prov, params)
    return table


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
