"""Skeleton pressure of Eq. 4 from the depth below the bed surface (sph/bed_depth.py)."""
import numpy as np

from scoursph.sph.bed_depth import BedDepthPressure
from scoursph.sph.state import KIND_FLUID, KIND_WALL, PHASE_SEDIMENT

from .test_pore_pressure import BED_TOP, DX, G, RHO_SAT, RHO_W, bed_under_sloping_surface


def skeleton_pressure(s):
    model = BedDepthPressure(0.0, 1.2, DX, (RHO_SAT - RHO_W) * G)
    out = np.full(s.n, np.nan)
    assert model.update(s, KIND_FLUID, KIND_WALL, out)
    return out


def test_skeleton_pressure_is_the_submerged_weight_of_the_bed_above():
    # exact on a flat bed under any free surface: the water column does not enter (round-off)
    s = bed_under_sloping_surface()
    out = skeleton_pressure(s)
    sand = s.phase[:s.n] == PHASE_SEDIMENT
    z = s.z[:s.n][sand]
    expected = (RHO_SAT - RHO_W) * G * (BED_TOP - z)       # bed surface at BED_TOP
    assert np.abs(out[sand] - expected).max() < 1e-9 * expected.max()
    # the top row carries half a row of submerged bed, 24 Pa at dx = 5 mm
    top = np.isclose(z, BED_TOP - DX / 2)
    assert np.allclose(out[sand][top], (RHO_SAT - RHO_W) * G * DX / 2, rtol=1e-12)
    assert np.all(out[~sand][s.kind[:s.n][~sand] == KIND_WALL] == 0.0)   # walls carry none


def test_a_grain_carried_above_the_bed_does_not_load_the_bed_below():
    # one sediment particle 0.03 m above the bed: the running median ignores it, so the bed
    # below keeps its submerged weight (an error of (rho_b - rho_w) g 0.03 m = 291 Pa if not)
    s = bed_under_sloping_surface()
    s.append(x=np.array([0.6025]), z=np.array([BED_TOP + 0.03]), p=np.array([0.0]),
             phase=np.array([PHASE_SEDIMENT], dtype=np.int8),
             kind=np.array([KIND_FLUID], dtype=np.int8))
    out = skeleton_pressure(s)
    below = ((s.phase[:s.n] == PHASE_SEDIMENT) & (np.abs(s.x[:s.n] - 0.6025) < DX)
             & (s.z[:s.n] < BED_TOP))
    expected = (RHO_SAT - RHO_W) * G * (BED_TOP - s.z[:s.n][below])
    assert np.abs(out[below] - expected).max() < 1e-6 * expected.max()
    assert out[s.n - 1] == 0.0                                 # the grain itself: above the bed
