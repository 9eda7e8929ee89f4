"""The sediment's density from its number density (sph/summation_density.py): the lattice it
starts from keeps its density, and a packing raises it as the area per particle says."""
import numpy as np
import pytest

from scoursph.sph.neighbours import allocate_bins, allocate_neighbour_table, build_neighbour_list
from scoursph.sph.summation_density import lattice_number_density, summation_density

DX, H = 0.01, 0.015


def lattice_density(spacing, n_side=20, rho_given=1990.0, rho_floor=0.0):
    """rho of the particles of a square lattice of ``spacing`` [m] whose masses were given for
    the spacing DX at rho_given, and a mask of those with full kernel support."""
    i, k = np.meshgrid(np.arange(n_side), np.arange(n_side), indexing="ij")
    x = (i.ravel() + 0.5) * spacing
    z = (k.ravel() + 0.5) * spacing
    n = len(x)
    nb, cnt, moving = allocate_neighbour_table(n, 80)
    ncx = ncz = int(n_side * spacing / (2 * H)) + 1
    build_neighbour_list(x, z, np.zeros(n, np.int8), 1, n, 0.0, 0.0, 2 * H, 2 * H, ncx, ncz,
                         2 * H, 0.0, nb, cnt, moving, allocate_bins(n, ncx, ncz))
    rho = np.zeros(n)
    mass = np.full(n, rho_given * DX * DX)
    summation_density(np.arange(n, dtype=np.uint32), x, z, mass, np.full(n, rho_floor), nb, cnt, H, 0.0,
                      lattice_number_density(DX, H), DX, rho)
    margin = 2 * H + spacing
    interior = ((x > margin) & (x < n_side * spacing - margin)
                & (z > margin) & (z < n_side * spacing - margin))
    return rho, interior


def test_the_starting_lattice_keeps_its_density():
    rho, interior = lattice_density(DX)
    np.testing.assert_allclose(rho[interior], 1990.0, rtol=1e-12)


@pytest.mark.parametrize("packing", [0.01, 0.05])
def test_a_packed_lattice_gains_the_density_of_its_area_per_particle(packing):
    # spacing dx (1 - packing): the area per particle falls by (1 - packing)^2, so the
    # density of a given mass rises by 1 / (1 - packing)^2 (mass conservation). The kernel's
    # lattice sum depends a little on h / spacing (1.005 at h = 1.5 dx; measured 0.015 % at
    # 1 % packing, 0.08 % at 5 %): tolerance 0.2 % of the density
    rho, interior = lattice_density(DX * (1.0 - packing))
    expected = 1990.0 / (1.0 - packing) ** 2
    assert np.abs(rho[interior] / expected - 1.0).max() < 0.002


def test_a_loosened_lattice_keeps_its_reference_density():
    # spread by 2 %: the number density falls by 4 %, but sand carries no tension, so the
    # density stays at the floor given (rho_0: p = 0) instead of 4 % below it
    rho, interior = lattice_density(DX * 1.02, rho_floor=1990.0)
    np.testing.assert_allclose(rho[interior], 1990.0, rtol=1e-12)


def rates_of_a_disturbed_bed(relaxation_time):
    """D rho/Dt of the sand of the still-water bed scene (dx = 20 mm) after its sand's
    densities are raised by 1 %, with the summation density relaxed over relaxation_time [s]
    (0: not relaxed, the density_rule continuity), and the sand's number density."""
    from scoursph.run import prepare
    from scoursph.scene import load_scene
    from scoursph.sph.granular import GranularPhase
    from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT

    from ..conftest import SCENES

    settings = ["resolution.dx=0.02"] + ([
        "materials.sand.density_rule=summation",
        f"materials.sand.density_relaxation_time={relaxation_time}"] if relaxation_time else [])
    state, model = prepare(load_scene(SCENES / "sediment_bed_still_water.yaml", settings))
    n = state.n
    sand = (state.phase[:n] == PHASE_SEDIMENT) & (state.kind[:n] == KIND_FLUID)
    state.rho[:n][sand] *= 1.01
    model.evaluate(state)
    granular = next(c for c in model.components if isinstance(c, GranularPhase))
    target = granular.number_density[:n][sand] if relaxation_time else None
    return state.drho[:n][sand].copy(), state.rho[:n][sand].copy(), target


def test_the_relaxed_density_follows_the_number_density_at_the_rate_one_over_T():
    # the continuity rates of the same state plus (rho_sigma - rho) / T, to round-off of the
    # rates (1e-9 of the relaxation term, which is about 20 kg/m^3 / 0.5 s here)
    continuity, rho, _ = rates_of_a_disturbed_bed(0.0)
    relaxed, rho_relaxed, target = rates_of_a_disturbed_bed(0.5)
    np.testing.assert_array_equal(rho, rho_relaxed)        # the density is not overwritten
    expected = continuity + (target - rho) / 0.5
    assert np.abs(relaxed - expected).max() < 1e-9 * np.abs(target - rho).max() / 0.5
    assert (target - rho).max() < 0.0                      # the raised density is pulled down
