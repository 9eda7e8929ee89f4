"""Rule plot_fig06_tke: Fig. 6, profiles of K / U_c^2 in the scour hole.

    python -m scoursph.steps.plot_fig06_tke --in turbulence=turbulence.nc
           --out png=F.png --out pdf=F.pdf --params JSON
"""
import sys

from . import common
from .plot_fig05_turbulence_intensity import plot_quantities


def run(inputs, outputs, params):
    plot_quantities(inputs, outputs, params, ["K_norm"])


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
