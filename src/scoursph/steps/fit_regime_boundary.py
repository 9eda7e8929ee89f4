"""Rule fit_regime_boundary: the sweep's points in the (Fr1, h2/h1) plane and their boundary.

    python -m scoursph.steps.fit_regime_boundary --in jumps="A/jumps.csv B/jumps.csv ..."
           --out points=regime.csv --out boundary=boundary.json --params JSON

params: settle_time_s [s]; points [[name, Fr1, h2/h1], ...] as imposed, one row per input in
the inputs' order (a list: the JSON of the params has sorted keys, which would reorder a
mapping of the names and pair each file with another point's name);
axes: "imposed" (default) or "measured", the coordinates the boundary is fitted in. Each point
is the median of its settled snapshots with the majority label (scoursph.post.regime); the
boundary is h2/h1 = a + b ln(Fr1), or null when the sweep found fewer than two points of a
type. On the rigid drop the imposed values are the inflow's Fr1 and the outlet's tailwater:
once the jump leaves the drop and drowns the inflow, the measured Fr1 at the toe station is
that of the drowned flow (0.01-0.2), not the approaching flow's.
"""
import sys

import pandas as pd

from ..post.regime import REGIME_AXES, WAVE_JUMP, fit_log_boundary, sweep_point
from . import common


def run(inputs, outputs, params):
    axes = params.get("axes", "imposed")
    if axes not in REGIME_AXES:
        raise ValueError(f"axes must be one of {sorted(REGIME_AXES)}, got {axes!r}")
    froude_column, ratio_column = REGIME_AXES[axes]
    paths = common.split_paths(inputs["jumps"])
    if len(paths) != len(params["points"]):
        raise ValueError(f"{len(paths)} jump records for {len(params['points'])} points: "
                         f"'points' needs one [name, Fr1, h2/h1] row per input, in order")
    rows = []
    for (name, froude, ratio), path in zip(params["points"], paths):
        history = pd.read_csv(path, comment="#", index_col="time")
        rows.append({"point": name, "Fr1_imposed": froude, "depth_ratio_imposed": ratio,
                     **sweep_point(history, params["settle_time_s"])})
    points = pd.DataFrame(rows).set_index("point")
    decided = points[points["label"] != "undetermined"]
    boundary = fit_log_boundary(decided[froude_column], decided[ratio_column],
                                decided["label"] == WAVE_JUMP)
    prov = common.provenance(params, paths)
    common.write_csv(points, outputs["points"], prov)
    common.write_json({"boundary": boundary,
                       "form": "h2/h1 = a + b ln(Fr1)", "axes": axes,
                       "points": int(len(points)),
                       "decided": int(len(decided))}, outputs["boundary"], prov)
    return points, boundary


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
