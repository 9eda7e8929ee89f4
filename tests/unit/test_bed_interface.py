"""The held bed as a boundary of the water's continuity (numerics.bed_continuity: normal,
sph/bed_interface.py): the bed normal of a flat frozen lattice, and a water lattice sliding
over it without divergence (a uniform slide has none in the continuum)."""
import numpy as np

from scoursph.sph.bed_interface import bed_members, bed_normals, normals_of_the_bed_beneath
from scoursph.sph.forces import force_sweep, normal_relative_velocity
from scoursph.sph.neighbours import (allocate_bins, allocate_neighbour_table,
                                     build_neighbour_list)

DX, H, C = 0.01, 0.015, 20.0
WATER, SAND = 0, 1


def sand_under_water(shift=0.0, nx=24, nz=24):
    """Sand (phase 1, all frozen) below z = nz dx / 2 and water above on square lattices of
    spacing DX, the water's shifted by ``shift`` [m] along x; neighbour lists within 2h."""
    i, k = np.meshgrid(np.arange(nx), np.arange(nz), indexing="ij")
    x = (i.ravel() + 0.5) * DX
    z = (k.ravel() + 0.5) * DX
    phase = (z < 0.5 * nz * DX).astype(np.int8)
    x = np.where(phase == WATER, x + shift, x)
    n = len(x)
    nb, cnt, moving = allocate_neighbour_table(n, 80)
    ncx, ncz = int(nx * DX / (2 * H)) + 1, int(nz * DX / (2 * H)) + 1
    build_neighbour_list(x, z, np.zeros(n, np.int8), 1, n, 0.0, 0.0, 2 * H, 2 * H, ncx, ncz,
                         2 * H, 0.0, nb, cnt, moving, allocate_bins(n, ncx, ncz))
    frozen = phase.copy()
    return x, z, phase, frozen, nb, cnt


def normals(x, z, phase, frozen, nb, cnt, members=None):
    """The bed normals; ``members`` the particles they sum (the held ones by default)."""
    n = len(x)
    normal_x, normal_z = np.full(n, np.nan), np.full(n, np.nan)
    bed_normals(n, np.arange(n, dtype=np.uint32), x, z, phase, frozen, WATER, nb, cnt, cnt, H,
                0.0, normal_x, normal_z, frozen if members is None else members)
    return normal_x, normal_z


def density_rates(x, z, u, w, phase, nb, cnt, bed):
    """D rho/Dt [kg/m^3/s] of the lattice at uniform pressure, no gravity, no density
    diffusion, raw gradients (M = I), the multiphase (volume) continuity; ``bed`` the bed
    normals or None (the whole relative velocity)."""
    n = len(x)
    rho_ref = np.where(phase == SAND, 1990.0, 1000.0)
    rho = rho_ref + 100.0 / C**2
    mass = rho * DX * DX
    zero, one = np.zeros(n), np.ones(n)
    out = [np.zeros(n) for _ in range(5)]
    force_sweep(np.arange(n, dtype=np.uint32), np.array([0, n]), x, z, u, w, u, w, u, w, rho,
                np.full(n, 100.0), mass, mass / rho, 100.0 / rho**2, rho - rho_ref, rho_ref,
                zero, nb, cnt, cnt, H, 0.0, one, zero, zero, one, 1.0, True, 0.0, 0.0, 0.0, C,
                0.0, (phase, 0.0, 0.0, 0.0, 0.0, 1.0), 0.0, 0.0, 0.9 * DX, 0.0, 0.5 * DX, 0.0,
                zero, zero, zero, zero, 0.0, *out, None, bed)
    return out[2]


def test_normal_relative_velocity_keeps_the_normal_part_only():
    # no normal: the whole relative velocity
    assert normal_relative_velocity(0.3, -0.1, 0.0, 0.0) == (0.3, -0.1)
    # a flat bed, n = (0, 1): the tangential 0.3 m/s goes, the normal -0.1 m/s stays
    assert normal_relative_velocity(0.3, -0.1, 0.0, 1.0) == (0.0, -0.1)
    # a bed at 30 degrees: ((v . n) n), exact to round-off
    nx, nz = -np.sin(np.pi / 6), np.cos(np.pi / 6)
    du, dw = normal_relative_velocity(0.3, -0.1, nx, nz)
    along = 0.3 * nx - 0.1 * nz
    assert abs(du - along * nx) < 1e-15 and abs(dw - along * nz) < 1e-15


def test_the_flat_held_bed_has_the_upward_normal_where_water_lies_within_2h():
    x, z, phase, frozen, nb, cnt = sand_under_water()
    normal_x, normal_z = normals(x, z, phase, frozen, nb, cnt)
    interior = (x > 4 * DX) & (x < 20 * DX)
    top = 0.12
    wet = interior & (phase == SAND) & (z > top - 2 * H + 0.5 * DX)    # the top two rows
    assert wet.sum() == 2 * 16
    assert np.all(np.abs(normal_x[wet]) < 1e-12) and np.all(np.abs(normal_z[wet] - 1.0) < 1e-12)
    # the water, and the sand with no water within 2h (the third row lies exactly 2h below
    # the first water row, where W = 0), take none
    assert np.all(normal_x[phase == WATER] == 0.0) and np.all(normal_z[phase == WATER] == 0.0)
    deep = (phase == SAND) & (z < top - 2 * DX)
    assert np.all(normal_x[deep] == 0.0) and np.all(normal_z[deep] == 0.0)
    # sand that is not held takes none either
    frozen[:] = 0
    normal_x, normal_z = normals(x, z, phase, frozen, nb, cnt)
    assert np.all(normal_x == 0.0) and np.all(normal_z == 0.0)


def test_a_released_bed_particle_leaves_no_hole_in_the_normals_of_the_whole_bed():
    # numerics.bed_normal_from. One particle of the second sand row released (frozen = 0),
    # as the freezing rule's static test releases one for a step: summed over the held
    # particles, the normals of its neighbours in the row turn towards the gap (measured
    # (+-0.946, 0.324): with the water sliding over them at u, the continuity then reads most
    # of u as a compression or an expansion); summed over the freezing rule's whole bed
    # (c > c_bed, held or not) they stay the flat bed's (0, 1) to round-off.
    x, z, phase, frozen, nb, cnt = sand_under_water()
    n = len(x)
    conc = np.where(phase == SAND, 1.0, 0.0)
    gap = int(np.argmin(np.hypot(x - 12.5 * DX, z - 10.5 * DX)))     # second row, mid-bed
    assert phase[gap] == SAND
    frozen[gap] = 0
    held_x, held_z = normals(x, z, phase, frozen, nb, cnt)
    members = np.zeros(n, np.int8)
    bed_members(n, frozen, np.zeros(n, np.int8), 0, phase, SAND, conc, 0.6, members)
    assert members[gap] == 1 and members[phase == WATER].sum() == 0
    bed_x, bed_z = normals(x, z, phase, frozen, nb, cnt, members)
    beside = (phase == SAND) & (frozen != 0) & (np.hypot(x - x[gap], z - z[gap]) < 1.1 * DX)
    wet = beside & (held_z != 0.0)
    assert wet.sum() >= 3
    assert np.max(np.abs(held_x[wet])) > 0.5
    assert np.all(np.abs(bed_x[wet]) < 1e-12) and np.all(np.abs(bed_z[wet] - 1.0) < 1e-12)
    # the released particle itself takes none (it is not held)
    assert bed_x[gap] == 0.0 and bed_z[gap] == 0.0


def test_the_bed_beneath_a_released_row_keeps_its_normal_whatever_the_row_spacing():
    # conveyed_path: held_bed_tangent. The top sand row released (frozen = 0) and its
    # particles moved along x by up to 0.3 dx in a wave: bed_normals, which counts the row
    # among the held particles once it is conveyed (frozen = 2), tilts with the spacing by
    # more than 0.05; the normal of the bed beneath, from the held rows and walls alone,
    # tilts only with the particle's own place over the held lattice: exactly (0, 1) over a
    # lattice column, and by under 1e-3 elsewhere (the lattice's ripple; 4.7e-4 at 0.3 dx).
    x, z, phase, frozen, nb, cnt = sand_under_water()
    top_row = (phase == SAND) & (z > 0.11)
    x = x.copy()
    offset = 0.3 * DX * np.sin(2 * np.pi * (x - 0.5 * DX) / (8 * DX))
    x[top_row] += offset[top_row]
    n = len(x)
    marked = top_row.astype(np.int8)
    interior = top_row & (x > 4 * DX) & (x < 20 * DX)
    frozen[top_row] = 2                                  # conveyed: among the held bed
    tilted_x, _ = normals(x, z, phase, frozen, nb, cnt)
    assert np.max(np.abs(tilted_x[interior])) > 0.05
    frozen[top_row] = 0                                  # released, before it is conveyed
    normal_x, normal_z = np.full(n, np.nan), np.full(n, np.nan)
    normals_of_the_bed_beneath(n, marked, x, z, frozen, nb, cnt, cnt, H, 0.0, normal_x,
                               normal_z)
    on_column = interior & (np.abs(offset) < 1e-12)
    assert on_column.sum() == 4
    assert np.all(np.abs(normal_x[on_column]) < 1e-12)
    assert np.all(np.abs(normal_z[on_column] - 1.0) < 1e-12)
    assert np.max(np.abs(normal_x[interior])) < 1e-3
    # only the marked particles take one
    assert np.all(normal_x[~top_row] == 0.0) and np.all(normal_z[~top_row] == 0.0)


def test_water_sliding_over_the_held_bed_sees_no_divergence():
    # the water lattice a quarter dx off the sand's, sliding at 0.5 m/s over the bed at rest:
    # a uniform slide, zero divergence in the continuum
    x, z, phase, frozen, nb, cnt = sand_under_water(shift=0.25 * DX)
    u = np.where(phase == WATER, 0.5, 0.0)
    w = np.zeros(len(x))
    bed = normals(x, z, phase, frozen, nb, cnt)
    # two supports (2 x 3 dx) from the lattice's ends, where the bed normals tilt
    interior = (x > 7 * DX) & (x < 17 * DX)
    whole = density_rates(x, z, u, w, phase, nb, cnt, None)
    normal = density_rates(x, z, u, w, phase, nb, cnt, bed)
    first_row = interior & (phase == WATER) & (z < 0.13)
    # the whole relative velocity: a spurious divergence in the rows at the bed
    # (7.7 kg/m^3/s of expansion in the first row at a quarter-dx offset)
    assert np.all(np.abs(whole[first_row]) > 1.0)
    # the normal part only: none, to round-off, in water and sand alike
    assert np.max(np.abs(normal[interior])) < 1e-9
    # water that approaches the bed is still compressed as before (n = (0, 1) exactly)
    w = np.where(phase == WATER, -0.1, 0.0)
    approach_whole = density_rates(x, z, np.zeros(len(x)), w, phase, nb, cnt, None)
    approach_normal = density_rates(x, z, np.zeros(len(x)), w, phase, nb, cnt, bed)
    assert np.all(approach_normal[first_row] > 0.0)
    assert np.max(np.abs(approach_normal - approach_whole)[interior]) < 1e-9


def test_the_model_holds_bed_normals_only_with_the_option_and_a_sediment_phase():
    from scoursph.run import prepare
    from scoursph.scene import load_scene
    from tests.conftest import SCENES
    coarse = ["resolution.dx=0.0125"]
    sand = SCENES / "channel_sand_bed.yaml"
    _, model = prepare(load_scene(sand, coarse))
    assert model.bed_normals is None                      # the paper's form by default
    state, model = prepare(load_scene(sand, coarse + ["numerics.bed_continuity=normal"]))
    assert model.bed_normals is not None
    model.evaluate(state)
    for _ in range(2):                  # the freezing rule holds the bed after the first rates
        model.step(state)
    normal_x, normal_z = model.bed_normals
    held = state.frozen[:state.n] != 0
    assert np.all(normal_x[:state.n][~held] == 0.0) and np.all(normal_z[:state.n][~held] == 0.0)
    # the held rows under the water: the upward normal of the flat bed (1e-9)
    wet = held & (np.abs(normal_z[:state.n]) > 0.0)
    assert wet.sum() >= state.x[:state.n][held].size // 10
    assert np.all(np.abs(normal_z[:state.n][wet] - 1.0) < 1e-9)
    # a scene without sediment pays nothing for it
    _, model = prepare(load_scene(SCENES / "channel_rigid.yaml",
                                  coarse + ["numerics.bed_continuity=normal"]))
    assert model.bed_normals is None
