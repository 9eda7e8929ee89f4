"""Rule plot_fig10_convective_acceleration: Fig. 10, U_s dU_s/ds (Eq. 10) at equilibrium.

    python -m scoursph.steps.plot_fig10_convective_acceleration --in flow=flow.nc
           --out png=F.png --out pdf=F.pdf --params JSON   (window, style)
"""
import sys

from ..figures.fig10_convective_acceleration import plot_convective_acceleration
from ..figures.style import save_figure
from . import common


def run(inputs, outputs, params):
    flow = common.read_netcdf(inputs["flow"])
    fig = plot_convective_acceleration(flow, params, params["window"])
    save_figure(fig, outputs, common.provenance(params, [inputs["flow"]]), params)


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
