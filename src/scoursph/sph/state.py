"""Particle state: a struct of float64 arrays with a capacity larger than the particle count.

Open boundaries add and remove particles within the capacity, so arrays are not reallocated
every step. Only the first ``n`` entries of every array are live.
"""
from dataclasses import dataclass, field

import numpy as np

KIND_FLUID = 0      # moves with the flow
KIND_WALL = 1       # fixed boundary particle (Adami et al. 2012 treatment)
KIND_INFLOW = 2     # inflow buffer particle, moved at an imposed velocity
KIND_OUTFLOW = 3    # outflow buffer particle

PHASE_WATER = 0
PHASE_SEDIMENT = 1

KIND_NAMES = {KIND_FLUID: "fluid", KIND_WALL: "wall", KIND_INFLOW: "inflow", KIND_OUTFLOW: "outflow"}
PHASE_NAMES = {PHASE_WATER: "water", PHASE_SEDIMENT: "sediment"}

FLOAT_FIELDS = (
    # primary variables, advanced in time
    "x", "z", "u", "w", "rho",
    # per-particle constants
    "mass", "rho_ref", "nu_ref",
    # derived each stage
    "p", "nu",
    # velocity seen by the gradient and viscous terms, and by continuity (ghosts on walls)
    "u_grad", "w_grad", "u_mirror", "w_mirror",
    # renormalization matrix M = (A^T)^-1 (row-major) and velocity gradient du/dx ... dw/dz
    "m11", "m12", "m21", "m22",
    "dudx", "dudz", "dwdx", "dwdz",
    # viscous stress per unit density T = nu S, S = grad v + grad v^T [m^2/s^2]
    "txx", "txz", "tzz",
    # rates of change and XSPH velocity correction
    "ax", "az", "drho", "xsph_u", "xsph_w",
    # k-epsilon turbulence (used only by scenes with a turbulence model)
    "k", "eps", "dk", "deps", "k_old", "eps_old", "wall_y",
    # copies at the start of the time step (two-stage integrator)
    "x_old", "z_old", "u_old", "w_old", "rho_old",
    # granular phase (used only by scenes with sediment): concentration c (Eq. 3) [-] and
    # strain-rate norm ||s|| (Eqs. 4-5) [1/s]; the velocity along which a conveyed surface
    # particle's position moves (``bed_load``, frozen = 2) [m/s]
    "conc", "strain_rate", "convey_u", "convey_w",
    # the speed and travel [m/s, m] that a held particle's load excess has given it over the
    # steps it has exceeded the static limit (``release_impulse``; zero with ``instant``)
    "release_speed", "release_travel",
    # unit normal of the wall surface at a wall particle, out of the wall (numerics.wall_contact
    # = normal; zero elsewhere and with the radial contact force) [-]
    "wall_nx", "wall_nz",
)
# frozen = 1: held in place (granular phase); fluid_at_rates = 1: a moving (fluid) particle
# when the rates were last evaluated, 0 for one appended since (the lagged predictor's test,
# ``Model.predictor_rates``)
INT_FIELDS = ("kind", "phase", "frozen", "fluid_at_rates")
ID_FIELD = "pid"      # persistent particle id (int64), survives re-sorting
ALLOCATED_VALUE = {"m11": 1.0, "m22": 1.0}     # the fields a new state does not start at 0


@dataclass
class ParticleState:
    """Struct-of-arrays particle state. Units: SI (m, m/s, kg/m^3, Pa, kg, m^2/s)."""

    n: int
    capacity: int
    arrays: dict = field(default_factory=dict)
    layout: int = 0     # incremented whenever particle indices change (append, remove, permute)
    next_pid: int = 0   # the id the next appended particle gets: ids are never reused

    def __post_init__(self):
        # the arrays as plain attributes too (s.x is s.arrays["x"]: the arrays are only ever
        # changed in place): found without a call of __getattr__, which cost about 0.3 us for
        # each of the ~150 array reads of a step
        self.__dict__.update(self.arrays)

    def __getattr__(self, name):
        arrays = self.__dict__.get("arrays")
        if arrays is not None and name in arrays:
            return arrays[name]
        raise AttributeError(name)

    @classmethod
    def allocate(cls, capacity: int) -> "ParticleState":
        arrays = {name: np.zeros(capacity, dtype=np.float64) for name in FLOAT_FIELDS}
        arrays.update({name: np.zeros(capacity, dtype=np.int8) for name in INT_FIELDS})
        arrays[ID_FIELD] = np.zeros(capacity, dtype=np.int64)
        for name, value in ALLOCATED_VALUE.items():
            arrays[name][:] = value
        return cls(n=0, capacity=capacity, arrays=arrays)

    def append(self, **columns) -> None:
        """Append particles given as equal-length arrays; every field they do not give takes
        its value of a freshly allocated state (zero; the identity for the renormalization
        matrix), not what a removed particle left in the slot: a new particle is not held
        (``frozen`` 0) and has no rates of its own yet (``fluid_at_rates`` 0).
        Each gets a new id (``pid``), one more than the last given, unless the columns give
        theirs: an id is never given twice, also after particles were removed."""
        count = len(next(iter(columns.values())))
        if self.n + count > self.capacity:
            raise ValueError(
                f"particle capacity {self.capacity} exceeded: {self.n} + {count} particles")
        ids = columns.pop(ID_FIELD, None)
        if ids is None:
            ids = np.arange(self.next_pid, self.next_pid + count, dtype=np.int64)
        self.next_pid = max(self.next_pid, int(np.max(ids)) + 1 if count else 0)
        unknown = set(columns) - set(self.arrays)
        if unknown:
            raise KeyError(f"no particle field {sorted(unknown)}")
        start, stop = self.n, self.n + count
        self.arrays[ID_FIELD][start:stop] = ids
        for name, values in self.arrays.items():
            if name in columns:
                values[start:stop] = columns[name]
            elif name != ID_FIELD:
                values[start:stop] = ALLOCATED_VALUE.get(name, 0)
        self.n = stop
        self.layout += 1

    def live(self, name: str) -> np.ndarray:
        """View of the live part of one array."""
        return self.arrays[name][: self.n]

    def permute(self, order: np.ndarray) -> None:
        """Reorder the live particles (e.g. by cell, for memory locality)."""
        for values in self.arrays.values():
            values[: self.n] = values[: self.n][order]
        self.layout += 1

    def remove(self, mask: np.ndarray) -> None:
        """Remove the live particles where mask is True, keeping the order of the others."""
        keep = ~mask
        count = int(keep.sum())
        for values in self.arrays.values():
            values[:count] = values[: self.n][keep]
        self.n = count
        self.layout += 1

    def count_of(self, kind: int) -> int:
        return int(np.count_nonzero(self.live("kind") == kind))

