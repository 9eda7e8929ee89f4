"""Rule make_study_stability: the stability map of the dam break over the Courant number and
c0 / U_max, and the far-wall pressure noise against c0 / U_max and the density diffusion.

    python -m scoursph.steps.make_study_stability --in cases="A.json ..."
           [--in t21_cases="B.json ..."] --out csv=... --out png=... --params JSON

params: cases {case: {study_axis ("grid" or the name of the one setting varied), courant,
sound_speed_ratio, value}}, noise_courant (the Courant number of the noise curve), style.
Each case is one run_study_case JSON: its class (``post.stability``), the time of a failure,
the density error, the front error against interFoam and the wall-pressure noise; the T21
cases (t21_cases, the same meta) their class and the bed's pressure scatter.
"""
import sys

import pandas as pd

from ..figures.studies import plot_stability
from . import common


def run(inputs, outputs, params):
    paths = common.split_paths(inputs["cases"])
    t21_paths = common.split_paths(inputs.get("t21_cases", ""))
    table = pd.DataFrame(common.case_rows(paths, params["cases"], "dam_break")
                         + common.case_rows(t21_paths, params.get("t21_cases", {}), "t21_scour"))
    prov = common.provenance(params, paths + t21_paths)
    common.write_csv(table, outputs["csv"], prov, index=False)
    plot_stability(table[table["scene"] == "dam_break"], table[table["scene"] == "t21_scour"],
                   outputs, prov, params)
    return table


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
