"""Where a run fails: its density error, the pressure noise at a wall or in a bed, its class.

A run of a stability study is one of
- ``failed``: the solver stopped it (``UnstableRun``: non-finite values, runaway density, a
  particle inside a wall, a collapsing time step);
- ``inaccurate``: it ran to the end, but its density error exceeds DENSITY_LIMIT or its
  front is more than FRONT_LIMIT off the independent reference (``dam_break_accuracy``);
- ``stable``: neither.

Density error: the 99th percentile over the fluid of |rho / rho_0 - 1|, the largest over the
snapshots up to a time (``snapshot_density_error`` of each) (a percentile, so that one splash particle does not decide). The
weakly compressible method allows about Mach^2 = 1 % by design at c0 = 10 U_max while the
water flows; an impact is different: its water hammer compresses by U / c0 (10 % at
c0 = 10 U_max), so the class uses the density error of the flow before any impact (the
dam break's collapse, T <= 2.5), and the whole run's is reported beside it.

Wall-pressure noise: a pressure sensor on a wall (the mean pressure of the wall particles in
a band of the wall, ``sensor_pressure`` of each snapshot), and after the first impact (the sensor above
IMPACT_FRACTION of rho g H) the RMS of its departure from its centred running mean over
NOISE_WINDOW_S, in units of rho g H: the ringing of the weakly compressible pressure (the
water-hammer amplitude rho c U at the impact; period about 4 L / c, 0.02 s for L = 0.1 m at
c = 20 m/s) that a mean over a longer window does not follow. (A running median would: of
five samples of a ringing of period two it takes the majority sign.)

Bed pressure scatter (the T21 scene): in columns two particle spacings wide, the sediment
particles below the top two rows of the column, and the RMS departure of their pressure
from a straight line in z fitted to them [Pa]; the median over the columns and the
snapshots from a time on. The pore pressure is a straight line in z within a column
(hydrostatic below the bed surface, ``sph.pore_pressure``), so this is also the scatter of
the effective pressure that the Mohr-Coulomb yield stress of Eq. 4 takes, against the
submerged weight of the bed, (rho_sat - rho_w) g d = 971 Pa at d = 0.1 m.
"""
import numpy as np
import pandas as pd

from ..io import read_snapshot, snapshot_count

FLUID, WALL = 0, 1
SEDIMENT = 1
BED_TOP_ROWS = 2           # rows below a column's top left out of the bed scatter
MIN_COLUMN_PARTICLES = 6
DENSITY_LIMIT = 0.01
FRONT_LIMIT = 0.10
IMPACT_FRACTION = 0.05
NOISE_WINDOW_S = 0.05    # [s]


def snapshot_density_error(ds, rho_ref: float) -> float:
    """The 99th percentile over the fluid of one snapshot of |rho / rho_ref - 1| [-] (0 if
    it holds no fluid)."""
    fluid = ds.kind.values == FLUID
    if not np.any(fluid):
        return 0.0
    return float(np.percentile(np.abs(ds.rho.values[fluid] / rho_ref - 1.0), 99.0))


def sensor_pressure(ds, x_wall: float, z_from: float, z_to: float) -> float:
    """The mean pressure [Pa] of one snapshot's wall particles of the wall face at x_wall
    (within one particle spacing of it, the inner layer) with z_from <= z <= z_to; NaN if
    none."""
    x, z = ds.x.values, ds.z.values
    sensor = ((ds.kind.values == WALL) & (np.abs(x - x_wall) < ds.attrs["dx"])
              & (z >= z_from) & (z <= z_to))
    return float(ds.p.values[sensor].mean()) if np.any(sensor) else float("nan")


def pressure_noise(series: pd.DataFrame, pressure_scale: float) -> tuple[float, float]:
    """(impact time [s], RMS departure from the running mean after it / pressure_scale) of a
    sensor series; (NaN, NaN) if the sensor is never hit."""
    p = series["p_Pa"].to_numpy()
    hit = np.flatnonzero(p > IMPACT_FRACTION * pressure_scale)
    if hit.size == 0:
        return float("nan"), float("nan")
    first = int(hit[0])
    after = pd.Series(p[first:])
    interval = float(np.median(np.diff(series["t_s"].to_numpy())))
    window = max(3, int(round(NOISE_WINDOW_S / interval)))
    if after.size < window:
        return float(series["t_s"].iloc[first]), float("nan")
    mean = after.rolling(window, center=True, min_periods=1).mean()
    noise = float(np.sqrt(np.mean((after - mean) ** 2))) / pressure_scale
    return float(series["t_s"].iloc[first]), noise


def classify(status: str, density: float, front_error: float) -> str:
    """'failed', 'inaccurate' or 'stable' (module docstring)."""
    if status != "complete":
        return "failed"
    if density > DENSITY_LIMIT or not np.isfinite(front_error) or front_error > FRONT_LIMIT:
        return "inaccurate"
    return "stable"


def bed_pressure_scatter(run, from_time_s: float) -> tuple[float, int]:
    """(median RMS departure of the bed's pressure from a straight line in z [Pa], number of
    column fits) over the snapshots from from_time_s (module docstring); (NaN, 0) if none."""
    scatter = []
    for k in range(snapshot_count(run)):
        ds = read_snapshot(run, k)
        if ds.attrs["time"] < from_time_s:
            continue
        bed = (ds.kind.values == FLUID) & (ds.phase.values == SEDIMENT)
        scatter += column_scatter(ds.x.values[bed], ds.z.values[bed], ds.p.values[bed],
                                  ds.attrs["dx"])
    if not scatter:
        return float("nan"), 0
    return float(np.median(scatter)), len(scatter)


def column_scatter(x, z, p, dx: float) -> list:
    """Per column 2 dx wide: the RMS departure [Pa] of p from the straight line in z fitted
    to the particles below the column's top BED_TOP_ROWS rows (columns with fewer than
    MIN_COLUMN_PARTICLES of them are left out)."""
    out = []
    if len(x) == 0:
        return out
    column = np.floor((x - x.min()) / (2.0 * dx)).astype(int)
    for c in np.unique(column):
        here = column == c
        # the top rows are the particles within (BED_TOP_ROWS - 1/2) dx of the column's top
        below = here & (z < z[here].max() - (BED_TOP_ROWS - 0.5) * dx)
        if np.count_nonzero(below) < MIN_COLUMN_PARTICLES:
            continue
        slope, intercept = np.polyfit(z[below], p[below], 1)
        residual = p[below] - (slope * z[below] + intercept)
        out.append(float(np.sqrt(np.mean(residual ** 2))))
    return out
