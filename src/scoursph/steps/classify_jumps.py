"""Rule classify_jumps: B-jump or wave jump, Fr1 and h2/h1 at every grid time of a run.

    python -m scoursph.steps.classify_jumps --in grids=G.nc --out jumps=jumps.csv --params JSON

params: x_range, x1, z_bottom1, x2 and optionally z_bottom2 [m] (scoursph.post.jump), and
follow_deepest (h2 over the deepest point of a mobile bed, the h_s of Table 1).
"""
import sys

from ..post.regime import jump_history
from . import common


def run(inputs, outputs, params):
    grids = common.read_netcdf(inputs["grids"])
    history = jump_history(grids, params, params.get("follow_deepest", False))
    common.write_csv(history, outputs["jumps"], common.provenance(params, [inputs["grids"]]))
    return history


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
