"""How far a layered water-sediment tank at rest has left its rest state (mobile-bed checks).

A bed under still water must stay put: its surface and the water surface where they started,
the water hydrostatic, and the pressure that enters Eq. 4 of the paper (the effective
pressure p' = p - p_pore) equal to the submerged weight of the bed above each row,
(rho_b - rho_w) |g| d at depth d below the bed surface. Rows are the lattice rows of the
first snapshot (particles followed by their persistent id), so a row is the same set of
particles at every time. Surfaces are a row's mean z plus dx/2 (a particle centre lies dx/2
below the surface it bounds). The water's surface is also taken from its volume: the bed
surface plus the water's volume sum_j m_j / rho_j over the tank's width, which a settling of
the top row towards the second (a free-surface effect that a tank of water alone shows as
well, docs/granular.md) does not move. The pore pressure here is hydrostatic below the
measured water surface, which is what both pore-pressure rules of ``sph.pore_pressure`` give
at rest.
"""
from dataclasses import dataclass

import numpy as np

PHASE_WATER, PHASE_SEDIMENT, KIND_FLUID = 0, 1, 0


@dataclass
class RestState:
    """Departures from rest at one time. Lengths in m, pressures in Pa."""
    time: float
    sand_surface_shift: float        # top sand row's mean z, now - first snapshot
    water_surface_shift: float       # top water row's mean z, now - first snapshot
    water_volume_surface_shift: float  # bed surface + water volume / width, now - first
    sand_depth: np.ndarray           # depth of each sand row below the bed surface, top first
    effective_pressure: np.ndarray   # row mean of p - rho_w |g| (eta - z)
    submerged_weight: np.ndarray     # (rho_b - rho_w) |g| depth
    water_depth: np.ndarray          # depth of each water row below the water surface, top first
    water_pressure: np.ndarray       # row mean of p
    water_hydrostatic: np.ndarray    # rho_w |g| depth

    def effective_error(self) -> np.ndarray:
        """p' / submerged weight - 1 per sand row, top first."""
        return self.effective_pressure / self.submerged_weight - 1.0

    def water_error(self) -> np.ndarray:
        """p / rho_w g (eta - z) - 1 per water row, top first."""
        return self.water_pressure / self.water_hydrostatic - 1.0

    def _water_line(self, skip_rows: int) -> tuple:
        """(slope [Pa/m], intercept [Pa]) of a least-squares line of the water rows' p against
        their depth, the top ``skip_rows`` rows left out."""
        slope, intercept = np.polyfit(self.water_depth[skip_rows:],
                                      self.water_pressure[skip_rows:], 1)
        return float(slope), float(intercept)

    def water_gradient_error(self, skip_rows: int = 1) -> float:
        """The water's vertical pressure gradient (the line of p against depth through the
        rows below the top ``skip_rows``) over rho_w |g|, less 1: whether the water is
        hydrostatic whatever the level its pressure refers to."""
        slope, _ = self._water_line(skip_rows)
        return slope / (self.water_hydrostatic[-1] / self.water_depth[-1]) - 1.0

    def pressure_surface_offset(self, skip_rows: int = 1) -> float:
        """How far above the measured water surface (the top row's z + dx/2) the same line
        reaches p = 0 [m]: the level the water's pressure is hydrostatic below."""
        slope, intercept = self._water_line(skip_rows)
        return intercept / slope


def lattice_rows(first, phase: int, dx: float) -> dict:
    """{pid: row index from the top (0 = top row)} of the fluid particles of ``phase`` in the
    first snapshot."""
    keep = (first.phase.values == phase) & (first.kind.values == KIND_FLUID)
    z = first.z.values[keep]
    level = np.round((z.max() - z) / dx).astype(int)
    return dict(zip(first.pid.values[keep].tolist(), level.tolist()))


def row_means(snapshot, rows: dict, names) -> dict:
    """Row means of the snapshot's columns ``names`` over the particles listed in ``rows``,
    top row first; particles no longer present are skipped."""
    pid = snapshot.pid.values
    present = np.array([p in rows for p in pid.tolist()])
    level = np.array([rows[p] for p in pid[present].tolist()], dtype=int)
    count = np.bincount(level)
    filled = count > 0
    return {name: (np.bincount(level, weights=snapshot[name].values[present])[filled]
                   / count[filled]) for name in names}


def water_volume(snapshot) -> float:
    """sum m / rho over the water particles [m^3 per m of span]."""
    water = (snapshot.phase.values == PHASE_WATER) & (snapshot.kind.values == KIND_FLUID)
    return float((snapshot.mass.values[water] / snapshot.rho.values[water]).sum())


def volume_depth_change(first, snapshot, depth0: float) -> float:
    """How far the water's volume sum m / rho has raised its surface since ``first`` [m], for
    a layer that was depth0 [m] deep there: (V / V_0 - 1) depth0 (the tank's width is
    V_0 / depth0)."""
    return (water_volume(snapshot) / water_volume(first) - 1.0) * depth0


def rest_state(first, snapshot, dx: float, rho_water: float, rho_bed: float,
               gravity: float, yield_pressure=None) -> RestState:
    """Departures from rest of ``snapshot`` against the ``first`` snapshot (module docstring).
    gravity = |g| [m/s^2]. yield_pressure: the pressure that Eq. 4 takes [Pa], one value per
    particle of ``snapshot`` (the model's, e.g. ``sph.bed_depth``); by default the SPH
    pressure less the hydrostatic pore pressure under the measured water surface."""
    sand_rows = lattice_rows(first, PHASE_SEDIMENT, dx)
    water_rows = lattice_rows(first, PHASE_WATER, dx)
    sand0 = row_means(first, sand_rows, ["z"])["z"]
    water0 = row_means(first, water_rows, ["z"])["z"]
    if yield_pressure is not None:
        snapshot = snapshot.assign(yield_pressure=("particle", np.asarray(yield_pressure)))
    sand = row_means(snapshot, sand_rows,
                     ["z", "p"] + ([] if yield_pressure is None else ["yield_pressure"]))
    water = row_means(snapshot, water_rows, ["z", "p"])
    bed_surface = sand["z"][0] + 0.5 * dx
    water_surface = water["z"][0] + 0.5 * dx
    sand_depth = bed_surface - sand["z"]
    water_depth = water_surface - water["z"]
    volume_shift = volume_depth_change(first, snapshot, water0[0] - sand0[0])
    pore = rho_water * gravity * (water_surface - sand["z"])
    effective = sand["p"] - pore if yield_pressure is None else sand["yield_pressure"]
    return RestState(
        time=float(snapshot.attrs["time"]),
        sand_surface_shift=float(sand["z"][0] - sand0[0]),
        water_surface_shift=float(water["z"][0] - water0[0]),
        water_volume_surface_shift=float(sand["z"][0] - sand0[0] + volume_shift),
        sand_depth=sand_depth, effective_pressure=effective,
        submerged_weight=(rho_bed - rho_water) * gravity * sand_depth,
        water_depth=water_depth, water_pressure=water["p"],
        water_hydrostatic=rho_water * gravity * water_depth)
