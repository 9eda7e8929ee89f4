"""Rule make_study_speed_accuracy: error against wall time for the dam-break variants and the
T21 resolutions, with the Pareto front.

    python -m scoursph.steps.make_study_speed_accuracy --in cases="A.json B.json ..."
           [--in pysph="P.json ..."] [--in t21_runs="RUN/particles.h5 ..."] --out csv=... --out png=... --params JSON

params: cases {case: {variant, a_over_dx}} (the dam-break cases, one JSON each from
run_study_case), t21_reference (the finest T21 variant; the others are compared with it),
style. PySPH's runs (benchmarks/pysph_front.py), if given, are drawn beside scoursph's and
left out of its Pareto front. Dam break: the front's RMS error against interFoam (the solver's own error) and
against Martin & Moyce, the residual height's largest error, wall time [s], particle-steps.
T21: the RMS difference of z_s(t) [m] from the finest run over their common times, and of
the bed profile z_b(x) [m] at the last common bed record, against wall time.
"""
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..figures.studies import plot_speed_accuracy
from ..io import run_attributes
from ..io.records import read_bed_record, read_scour_record
from ..post.pareto import pareto_front
from . import common


def dam_break_rows(paths, cases: dict) -> pd.DataFrame:
    table = pd.DataFrame(common.case_rows(paths, cases, "dam_break",
                                          drop=("message", "overrides")))
    table["pareto_interfoam"] = pareto_front(table["wall_time_s"], table["front_rms_interfoam"])
    table["pareto_martin_moyce"] = pareto_front(table["wall_time_s"],
                                                table["front_rms_martin_moyce"])
    return table


def t21_rows(run_dirs, reference: str) -> pd.DataFrame:
    """The T21 variants' differences from the finest run (``reference``)."""
    runs = {}
    for path in map(Path, run_dirs):       # run directories or their particles.h5
        run = path.parent if path.suffix == ".h5" else path
        runs[run.name] = run
    if reference not in runs:
        return pd.DataFrame()
    ref_scour = read_scour_record(runs[reference])["max_depth"]
    ref_bed = read_bed_record(runs[reference])
    rows = []
    for name, run in runs.items():
        scour = read_scour_record(run)["max_depth"]
        bed = read_bed_record(run)
        t_end = min(scour.index.max(), ref_scour.index.max())
        times = ref_scour.index[ref_scour.index <= t_end]
        z_s = np.interp(times, scour.index, scour.values)
        t_bed = min(float(bed.time[-1]), float(ref_bed.time[-1]))
        bed_here = bed.sel(time=t_bed, method="nearest")
        bed_ref = ref_bed.sel(time=t_bed, method="nearest")
        z_b = np.interp(bed_ref.x.values, bed_here.x.values, bed_here.values)
        rows.append({"scene": "t21_scour", "case": name, "variant": name,
                     "dx_m": float(json.loads(run_attributes(run)["config"])["resolution"]["dx"]),
                     "wall_time_s": float(run_attributes(run)["wall_time_s"]),
                     "common_time_s": float(t_end),
                     "z_s_rms_diff_m": float(np.sqrt(np.mean((z_s - ref_scour.loc[times].values)
                                                             ** 2))),
                     "bed_time_s": t_bed,
                     "bed_rms_diff_m": float(np.sqrt(np.mean((z_b - bed_ref.values) ** 2))),
                     "is_reference": name == reference})
    return pd.DataFrame(rows)


def peer_rows(paths) -> pd.DataFrame:
    """The PySPH runs (benchmarks/pysph_front.py), one JSON each."""
    return pd.DataFrame(common.case_rows(paths, {}, "dam_break (PySPH)"))


def run(inputs, outputs, params):
    cases = common.split_paths(inputs["cases"])
    dam = dam_break_rows(cases, params["cases"])
    peers = peer_rows(common.split_paths(inputs.get("pysph", "")))
    t21_dirs = common.split_paths(inputs.get("t21_runs", ""))
    t21 = t21_rows(t21_dirs, params.get("t21_reference", ""))
    table = pd.concat([dam, peers, t21], ignore_index=True)
    prov = common.provenance(params, cases + t21_dirs)
    common.write_csv(table, outputs["csv"], prov, index=False)
    plot_speed_accuracy(dam, peers, t21, outputs, prov, params)
    return table


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
