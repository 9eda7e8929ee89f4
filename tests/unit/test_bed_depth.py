"""Skeleton pressure of Eq. 4 from the depth below the bed surface (sph/bed_depth.py)."""
import numpy as np

from scoursph.sph.bed_depth import BedDepthPressure
from scoursph.sph.pore_pressure import column_value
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


def test_in_a_periodic_domain_the_columns_across_the_seam_fill_a_missing_top():
    # A periodic channel's bed whose end column has lost its top particle for a moment (the
    # surface row's grain that crossed the seam, wrapped to x_min, before the next one
    # arrives). The 3-column median fills a single missing top from the columns beside it;
    # at an end column padded with itself it cannot, and the second row there reads the
    # top row's load (DX/2 of bed above it, 24 Pa, instead of 3 DX/2): the surface layer's
    # rule then takes that particle for the surface. With the columns across the seam (the
    # domain periodic) it keeps its load, exactly.
    s = bed_under_sloping_surface()
    n = s.n
    sand = s.phase[:n] == PHASE_SEDIMENT
    last = np.isclose(s.x[:n], 1.2 - DX / 2)
    top = np.where(sand & last & np.isclose(s.z[:n], BED_TOP - DX / 2))[0][0]
    s.phase[top] = 0                                    # no longer sediment: the top is gone
    second = np.where(sand & last & np.isclose(s.z[:n], BED_TOP - 1.5 * DX))[0][0]
    weight = (RHO_SAT - RHO_W) * G
    for periodic, expected in ((False, weight * DX / 2), (True, weight * 1.5 * DX)):
        model = BedDepthPressure(0.0, 1.2, DX, weight, periodic)
        out = np.full(n, np.nan)
        assert model.update(s, KIND_FLUID, KIND_WALL, out)
        assert abs(out[second] - expected) < 1e-9 * expected
    # and a value between the last column's centre and the seam is interpolated across it
    model = BedDepthPressure(0.0, 1.2, DX, 1.0, True)
    model.bed[:] = 0.0
    model.bed[-1], model.bed[0] = 1.0, 3.0
    assert abs(column_value(1.2 - DX / 4, 0.0, model.bin_width, model.bed, True) - 1.5) < 1e-12
    assert column_value(1.2 - DX / 4, 0.0, model.bin_width, model.bed, False) == 1.0
