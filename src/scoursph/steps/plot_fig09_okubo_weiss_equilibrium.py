"""Rule plot_fig09_okubo_weiss_equilibrium: Fig. 9, vorticity and W / W0 at equilibrium.

    python -m scoursph.steps.plot_fig09_okubo_weiss_equilibrium --in flow=flow.nc
           --out png=F.png --out pdf=F.pdf --params JSON   (window, style)
"""
import sys

from . import common
from .plot_fig08_okubo_weiss_early import plot_instant


def run(inputs, outputs, params):
    plot_instant(inputs, outputs, params, "equilibrium")


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
