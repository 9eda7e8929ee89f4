"""Rule plot_fig08_okubo_weiss_early: Fig. 8, vorticity and W / W0 at the beginning of erosive action.

    python -m scoursph.steps.plot_fig08_okubo_weiss_early --in flow=flow.nc
           --out png=F.png --out pdf=F.pdf --params JSON   (window, style)
"""
import sys

from ..figures.fig08_09_okubo_weiss import plot_okubo_weiss
from ..figures.style import save_figure
from . import common



def plot_instant(inputs, outputs, params, instant: str):
    """Figs. 8-9 at one instant of flow.nc ("early" or "equilibrium")."""
    flow = common.read_netcdf(inputs["flow"])
    fig = plot_okubo_weiss(flow, instant, params, params["window"])
    save_figure(fig, outputs, common.provenance(params, [inputs["flow"]]), params)


def run(inputs, outputs, params):
    plot_instant(inputs, outputs, params, "early")


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
