"""Rule plot_fig12_scour_profiles: Fig. 12, scour profiles at several times.

    python -m scoursph.steps.plot_fig12_scour_profiles --in bed=bed.nc
           --out png=F.png --out pdf=F.pdf --params '{"profile_times_s": [...], ...}'
"""
import sys

from ..figures.fig12_scour_profiles import plot_scour_profiles
from ..figures.style import save_figure
from . import common


def run(inputs, outputs, params):
    bed = common.read_netcdf(inputs["bed"])
    fig = plot_scour_profiles(bed["z_b"].assign_attrs(bed.attrs), params["profile_times_s"],
                              params)
    save_figure(fig, outputs, common.provenance(params, [inputs["bed"]]), params)


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
