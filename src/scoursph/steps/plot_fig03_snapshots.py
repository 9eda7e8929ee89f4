"""Rule plot_fig03_snapshots: Fig. 3, particle snapshots (water blue, sediment yellow).

    python -m scoursph.steps.plot_fig03_snapshots --in particles=RUN/particles.h5
           --out png=F.png --out pdf=F.pdf --params '{"snapshot_times_s": [...], ...}'
"""
import sys

from ..figures.fig03_snapshots import nearest_indices, plot_snapshots
from ..figures.style import save_figure
from ..io import read_snapshot, snapshot_times
from . import common


def run(inputs, outputs, params):
    times = snapshot_times(inputs["particles"])
    snapshots = [read_snapshot(inputs["particles"], i)
                 for i in nearest_indices(times, params["snapshot_times_s"])]
    hole = params.get("window")
    window = None if hole is None else (hole["x_min"], hole["x_max"], hole["z_min"], hole["z_max"])
    fig = plot_snapshots(snapshots, params, window)
    save_figure(fig, outputs, common.provenance(params, [inputs["particles"]]), params)


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
