"""Rule plot_fig05_turbulence_intensity: Fig. 5, profiles of U' and W' in the scour hole.

    python -m scoursph.steps.plot_fig05_turbulence_intensity --in turbulence=turbulence.nc
           --out png=F.png --out pdf=F.pdf --params JSON
"""
import sys

from ..figures.fig05_06_turbulence import plot_turbulence
from ..figures.style import MISSING_MEASUREMENTS, save_figure
from . import common


def plot_quantities(inputs, outputs, params, quantities):
    """Figs. 5-6: the profiles of ``quantities`` (columns of turbulence.nc)."""
    stats = common.read_netcdf(inputs["turbulence"])
    fig = plot_turbulence(stats, quantities, params)
    save_figure(fig, outputs, common.provenance(params, [inputs["turbulence"]]), params,
                f"{stats.attrs.get('scaling', '')} | {MISSING_MEASUREMENTS}")


def run(inputs, outputs, params):
    plot_quantities(inputs, outputs, params, ["U_prime", "W_prime"])


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
