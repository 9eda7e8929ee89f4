"""Rule compute_turbulence_statistics: U', W' and K/U_c^2 at the run's probes (Figs. 5-6).

    python -m scoursph.steps.compute_turbulence_statistics --in records=RUN/records.h5
           --in summary=summary.json --out turbulence=turbulence.nc --params JSON

params: u_c_m_s (Table 1 U_c), z_s_m (Table 1 z_s). Positions are scaled by the simulated x_s
and z_s of the summary (scoursph.post.turbulence); where the run has no scour hole, Z is
scaled by Table 1's z_s and x is left in metres from the sill (x_s = 1 m), as the attribute
``scaling`` says. A run without probes (or with fewer than 2 samples) gives an empty file.
"""
import json
import sys
from pathlib import Path

import xarray as xr

from ..io.records import read_probes
from ..post.turbulence import probe_statistics
from . import common


def scales(summary: dict, params: dict) -> tuple[float, float, float, float, str]:
    """(x_s, z_s, x_origin, z_ref, description) used to place the profiles."""
    x_origin, z_ref = summary.get("x_origin", 0.0), summary.get("z_ref", 0.0)
    if summary.get("z_s") and summary.get("x_s") and summary["x_s"] > 0.0:
        return (summary["x_s"], summary["z_s"], x_origin, z_ref,
                f"simulated x_s = {summary['x_s']:.3f} m, z_s = {summary['z_s']:.3f} m")
    return (1.0, params["z_s_m"], x_origin, z_ref,
            f"no scour hole: x in m from the sill, Z / Table 1 z_s = {params['z_s_m']} m")


def run(inputs, outputs, params):
    probes = read_probes(Path(inputs["records"]).parent)
    summary = json.loads(Path(inputs["summary"]).read_text())
    x_s, z_s, x_origin, z_ref, text = scales(summary, params)
    if probes.sizes.get("probe", 0) == 0 or probes.sizes.get("time", 0) < 2:
        stats = xr.Dataset(attrs={"note": "the run recorded no probe time series"})
    else:
        stats = probe_statistics(probes, params["u_c_m_s"], x_s, z_s, x_sill=x_origin,
                                 z_bed0=z_ref)
        stats.attrs.update(t_from=float(probes["time"].values[0]),
                           t_to=float(probes["time"].values[-1]))
    stats.attrs["scaling"] = text
    common.write_netcdf(stats, outputs["turbulence"],
                        common.provenance(params, [inputs["records"]]))
    return stats


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
