"""Pore pressure under the local free surface (sph/pore_pressure.py, issue 14)."""
import numpy as np

from scoursph.sph.pore_pressure import LocalSurfacePorePressure
from scoursph.sph.state import KIND_FLUID, KIND_WALL, PHASE_SEDIMENT, PHASE_WATER, ParticleState

RHO_W, RHO_SAT, G, DX = 1000.0, 1990.0, 9.81, 0.005
BED_TOP = 0.0                       # bed surface [m]


def sloping_surface(x):
    """Free surface 0.048 m over the crest rising to 0.14 m over 1.2 m [m]."""
    return 0.048 + (0.14 - 0.048) * x / 1.2


def bed_under_sloping_surface():
    """Sand 0.15 m deep under water whose surface slopes as sloping_surface, on a lattice of
    spacing DX, with the total pressure of a bed at rest under that water column [Pa]."""
    xs = np.arange(DX / 2, 1.2, DX)
    cols = []
    for x in xs:
        top = sloping_surface(x)
        z_sand = np.arange(BED_TOP - DX / 2, -0.15, -DX)
        z_water = np.arange(BED_TOP + DX / 2, top, DX)
        # the lattice's top row sits dx/2 below the surface it bounds
        surface = z_water[-1] + DX / 2
        p_sand = RHO_W * G * (surface - BED_TOP) + RHO_SAT * G * (BED_TOP - z_sand)
        p_water = RHO_W * G * (surface - z_water)
        for z, p, phase in ((z_sand, p_sand, PHASE_SEDIMENT), (z_water, p_water, PHASE_WATER)):
            cols.append(dict(x=np.full(z.size, x), z=z, p=p, phase=np.full(z.size, phase),
                             kind=np.full(z.size, KIND_FLUID)))
    # a rigid bottom under the sand: walls never count as the surface
    wall_x = np.arange(DX / 2, 1.2, DX)
    cols.append(dict(x=wall_x, z=np.full(wall_x.size, -0.2), p=np.zeros(wall_x.size),
                     phase=np.zeros(wall_x.size), kind=np.full(wall_x.size, KIND_WALL)))
    columns = {key: np.concatenate([c[key] for c in cols]) for key in cols[0]}
    s = ParticleState.allocate(columns["x"].size + 1)
    s.append(x=columns["x"], z=columns["z"], p=columns["p"],
             phase=columns["phase"].astype(np.int8), kind=columns["kind"].astype(np.int8))
    return s


def test_effective_stress_under_a_sloping_surface_is_the_submerged_weight():
    """p - p_pore = (rho_sat - rho_w) g (z_b - z) within 5 % (issue 14) below 2 dx depth."""
    s = bed_under_sloping_surface()
    model = LocalSurfacePorePressure(0.0, 1.2, DX, RHO_W * G)
    pore = np.zeros(s.n)
    model.update(s, KIND_FLUID, KIND_WALL, pore)
    sand = (s.phase[:s.n] == PHASE_SEDIMENT) & (s.z[:s.n] < BED_TOP - 2 * DX)
    effective = s.p[:s.n][sand] - pore[sand]
    submerged = (RHO_SAT - RHO_W) * G * (BED_TOP - s.z[:s.n][sand])
    error = np.abs(effective / submerged - 1.0)
    assert error.max() < 0.05, f"largest relative error {error.max():.3f}"
    # a fixed still-water level (the mean surface) misses by up to rho_w g 0.046 m
    fixed = s.p[:s.n][sand] - RHO_W * G * np.maximum(0.094 - s.z[:s.n][sand], 0.0)
    assert np.abs(fixed / submerged - 1.0).max() > 0.3


def test_a_splash_particle_above_the_surface_does_not_raise_it():
    s = bed_under_sloping_surface()
    n = s.n
    s.append(x=np.array([0.6025]), z=np.array([0.3]), kind=np.array([KIND_FLUID], np.int8))
    model = LocalSurfacePorePressure(0.0, 1.2, DX, RHO_W * G)
    pore = np.zeros(s.n)
    model.update(s, KIND_FLUID, KIND_WALL, pore)
    centre = int(0.6025 / DX)
    assert abs(model.surface[centre] - sloping_surface(0.6)) < 2 * DX
    assert pore[n] == 0.0


def test_the_bed_surface_rule_carries_the_water_pressure_on_the_bed_into_the_pores():
    """With the hydrostatic water of the sloping surface plus a jet's stagnation pressure of
    500 Pa on the bed, the bed-surface rule's effective stress is still the submerged weight
    within 5 % (more than 2 dx deep); the free-surface rule misses by 500 Pa."""
    from scoursph.sph.pore_pressure import BedSurfacePorePressure
    s = bed_under_sloping_surface()
    n = s.n
    s.p[:n] += 500.0 * (s.kind[:n] == KIND_FLUID)     # the same excess through water and bed
    pore = np.zeros(n)
    BedSurfacePorePressure(0.0, 1.2, DX, RHO_W * G).update(s, KIND_FLUID, KIND_WALL, pore)
    sand = (s.phase[:n] == PHASE_SEDIMENT) & (s.z[:n] < BED_TOP - 2 * DX)
    submerged = (RHO_SAT - RHO_W) * G * (BED_TOP - s.z[:n][sand])
    error = np.abs((s.p[:n][sand] - pore[sand]) / submerged - 1.0)
    assert error.max() < 0.05, f"largest relative error {error.max():.3f}"
    free = np.zeros(n)
    LocalSurfacePorePressure(0.0, 1.2, DX, RHO_W * G).update(s, KIND_FLUID, KIND_WALL, free)
    assert np.median(s.p[:n][sand] - free[sand] - submerged) > 450.0
