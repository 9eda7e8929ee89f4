"""Rule plot_fig07_vorticity_streamlines: Fig. 7, vorticity and streamlines at two instants.

    python -m scoursph.steps.plot_fig07_vorticity_streamlines --in flow=flow.nc
           --out png=F.png --out pdf=F.pdf --params JSON   (window, style)
"""
import sys

from ..figures.fig07_vorticity_streamlines import plot_vorticity_streamlines
from ..figures.style import save_figure
from . import common


def run(inputs, outputs, params):
    flow = common.read_netcdf(inputs["flow"])
    fig = plot_vorticity_streamlines(flow, params, params["window"])
    save_figure(fig, outputs, common.provenance(params, [inputs["flow"]]), params)


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
