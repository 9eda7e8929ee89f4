"""k-epsilon model (paper Eq. 2): homogeneous decay and the diffusion operator."""
import numpy as np
import pytest

from scoursph.io import read_log
from scoursph.run import run_scene
from scoursph.scene import scene_from_dict
from scoursph.sph.neighbours import allocate_bins, allocate_neighbour_table, build_neighbour_list
from scoursph.sph.forces import force_sweep

from ..conftest import model_at_start

C_EPS2 = 1.92
K0, EPS0 = 1.0e-3, 1.0e-2    # [m^2/s^2], [m^2/s^3]: decay time k0/eps0 = 0.1 s


def decay_scene():
    return scene_from_dict({
        "name": "decaying_turbulence",
        "domain": {"x_min": 0.0, "x_max": 0.1, "z_min": -0.05, "z_max": 0.15, "periodic_x": True},
        "gravity": [0.0, 0.0], "resolution": {"dx": 0.01}, "sound_speed": {"value": 2.0},
        "materials": {"water": {"phase": "water", "density": 1000.0, "viscosity": 1.0e-6}},
        "fluid": [{"material": "water", "rectangle": [0.0, 0.0, 0.1, 0.1],
                   "initial_pressure": "zero"}],
        "turbulence": {"model": "k_epsilon", "initial_k": K0, "initial_eps": EPS0},
        "output": {"end_time": 2.0, "interval": 0.5, "log_every": 20},
    })


def test_decaying_homogeneous_turbulence_follows_the_power_law(tmp_path):
    """k(t) = k0 (1 + (C2 - 1) t / tau)^(-1/(C2 - 1)), tau = k0/eps0, within 2 % (issue 4);
    at t >> tau this is the power law k ~ t^(-1/(C2-1)) = t^(-1.087)."""
    assert run_scene(decay_scene(), tmp_path, progress=False).status == "complete"
    log = read_log(tmp_path)
    t = log["t"].to_numpy()
    n = 1.0 / (C_EPS2 - 1.0)
    k_exact = K0 * (1.0 + t * EPS0 / K0 / n) ** (-n)
    eps_exact = EPS0 * (1.0 + t * EPS0 / K0 / n) ** (-n - 1.0)
    assert np.abs(log["k_mean_m2_s2"] / k_exact - 1.0).max() < 0.02
    assert np.abs(log["eps_mean_m2_s3"] / eps_exact - 1.0).max() < 0.02
    late = t > 1.0   # slope of log k against log t approaches -n
    slope = np.polyfit(np.log(t[late] + K0 / EPS0 * n), np.log(log["k_mean_m2_s2"][late]), 1)[0]
    assert slope == pytest.approx(-n, rel=0.02)


def test_diffusion_term_is_the_laplacian_for_constant_eddy_viscosity():
    """div(nu grad k) of k = sin(2 pi x / L) on a periodic lattice: -nu (2 pi / L)^2 k within 3 %."""
    dx, length, nu = 0.005, 0.2, 1.0e-3
    h = 1.5 * dx
    i, kk = np.meshgrid(np.arange(40), np.arange(12), indexing="ij")
    x = (i.ravel() + 0.5) * dx
    z = (kk.ravel() + 0.5) * dx
    n = x.size
    k = 1.0 + 0.5 * np.sin(2 * np.pi * x / length)
    nb, cnt, moving = allocate_neighbour_table(n, 80)
    ncx = int(length / (2 * h))
    build_neighbour_list(x, z, np.zeros(n, np.int8), 1, n, 0.0, 0.0, length / ncx, 2 * h, ncx, 3,
                         2 * h, length, nb, cnt, moving, allocate_bins(n, ncx, 3))
    ones, zeros = np.ones(n), np.zeros(n)
    dk, deps = np.zeros(n), np.zeros(n)
    kind = np.zeros(n, dtype=np.int8)
    # the k-epsilon rates ride in the force sweep: a fluid at rest, no pressure, no gravity;
    # M = I and grad v = 0, eps = 1e-12 (no production, no dissipation to speak of)
    volume = np.full(n, dx * dx)
    turbulence = (k, np.full(n, 1e-12), kind, 0, zeros, zeros, zeros, zeros, 0.09, 1.0, 1.3,
                  1.44, 1.92, False, dx, dk, deps, np.zeros(n), np.zeros(n), zeros, 1.0e300, 1)
    force_sweep(np.arange(n, dtype=np.uint32), np.array([0, n]), x, z, zeros, zeros, zeros, zeros, zeros, zeros,
                np.full(n, 1000.0), zeros, 1000.0 * volume, volume, zeros, zeros,
                np.full(n, 1000.0), np.full(n, nu), nb, cnt, moving, h, length, ones, zeros,
                zeros, ones, 1.0, True, 0.0, 0.0, 0.0, 20.0, 0.0, (kind, 1.0, 0.0, 0.0, 0.0, 0.0), 0.0, 0.0, 0.9 * dx, 0.0, 0.5 * dx, 0.0, zeros,
                zeros, zeros, zeros, 0.0, *(np.zeros(n) for _ in range(5)), turbulence)
    interior = (z > 3 * dx) & (z < 9 * dx)       # full kernel support in z
    expected = -nu * (2 * np.pi / length) ** 2 * (k - 1.0)
    peak = nu * (2 * np.pi / length) ** 2 * 0.5
    assert np.abs(dk[interior] - expected[interior]).max() < 0.03 * peak


@pytest.mark.parametrize("roughness", [0.0, 0.0045])
def test_the_force_sweep_gives_every_row_its_production(roughness):
    # a plug flow over the no-slip wall of config/scenes/channel_rigid.yaml with uniform k and
    # eps: the diffusion sums vanish, so Dk/Dt = nu_t S^2 - eps in every water particle, the
    # rows beside the wall (whose shear is the largest) included, to round-off (1e-12 of the
    # largest rate), with and without the rough-wall function. (One build of the sweep that
    # loaded the wall function's array once per particle instead of once per wall pair gave
    # Dk/Dt = -eps, no production, to exactly the particles with wall neighbours.)
    from scoursph.scene import load_scene
    from scoursph.scene.initial import initial_columns
    from scoursph.sph.model import Model, state_from_columns
    from scoursph.sph.state import KIND_FLUID
    scene = load_scene("config/scenes/channel_rigid.yaml",
                       [f"numerics.wall_roughness={roughness}"])
    s = state_from_columns(initial_columns(scene))
    model = Model(scene, s.capacity)
    model.initialise(s)
    model.evaluate(s)
    fluid = s.live("kind") == KIND_FLUID
    dudx, dudz, dwdx, dwdz = (s.live(name)[fluid] for name in ("dudx", "dudz", "dwdx", "dwdz"))
    k, eps = s.live("k")[fluid], s.live("eps")[fluid]
    strain2 = 2 * dudx**2 + 2 * dwdz**2 + (dudz + dwdx) ** 2
    # where the wall function acts, the log law's shear u*/(kappa y) is the production's
    log_law_shear = model.log_law_shear[:s.n][fluid]
    assert (np.count_nonzero(log_law_shear) > 0) == (roughness > 0)
    strain2 = np.where(log_law_shear > 0, log_law_shear**2, strain2)
    expected = 0.09 * k**2 / eps * strain2 - eps
    assert np.abs(expected).max() > 1.0                     # the wall rows' production
    assert np.abs(s.live("dk")[fluid] - expected).max() < 1e-12 * np.abs(expected).max()


@pytest.mark.parametrize("bed_as_wall", ["none", "c3"])
def test_a_closed_bed_takes_no_k_from_the_layers_above(bed_as_wall):
    # config/scenes/channel_sand_bed.yaml at rest, without gravity. The k-epsilon rates of
    # every particle outside the bed (the water and the sand rows at c < c3 = 0.99; the bed,
    # sand at c >= c3, starts three rows below the surface, beyond the water's kernel) are
    # computed twice, the bed's k and eps the second time ten times the first. With
    # bed_as_wall_above c3 the bed is out of the sums of Eq. 2: those rates must be equal
    # to round-off (1e-12 of their scale); with the paper's form they must change (by more
    # than 1e-3 of their scale) where a kernel reaches the bed.
    from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT
    s, model = model_at_start("channel_sand_bed", ["gravity=[0.0, 0.0]",
                                                   f"turbulence.bed_as_wall_above={bed_as_wall}"])
    fluid = s.live("kind") == KIND_FLUID
    s.live("k")[fluid] *= 1.0 + s.live("z")[fluid] / 0.1     # a gradient towards the bed
    model.evaluate(s)
    bed = fluid & (s.live("phase") == PHASE_SEDIMENT) & (s.live("conc") >= 0.99)
    above = fluid & ~bed
    assert 0 < bed.sum() < (s.live("phase")[fluid] == PHASE_SEDIMENT).sum()
    first_dk = s.live("dk")[above].copy()
    first_deps = s.live("deps")[above].copy()
    s.live("k")[bed] *= 10.0
    s.live("eps")[bed] *= 10.0
    model.evaluate(s)
    change_k = np.max(np.abs(s.live("dk")[above] - first_dk)) / np.max(np.abs(first_dk))
    change_eps = np.max(np.abs(s.live("deps")[above] - first_deps)) / np.max(np.abs(first_deps))
    if bed_as_wall == "none":
        assert change_k > 1e-3 and change_eps > 1e-3
    else:
        assert change_k < 1e-12 and change_eps < 1e-12


def test_water_beside_a_bed_wall_takes_its_distance_to_the_bed():
    # with bed_as_wall_above c2 the top sand row (c = 0.67 > c2) is the bed's surface: over
    # config/scenes/channel_sand_bed.yaml (dx = 12.5 mm, h = 1.5 dx) the first water row lies
    # y = dx - dx/2 = dx/2 above it and the second 1.5 dx (the wall's rule: centre distance
    # less dx/2); the fourth, 4 dx from the nearest bed particle, beyond 2h = 3 dx, is out of
    # reach (1e300; the third lies on the support's edge, where round-off decides)
    from scoursph.sph.state import PHASE_WATER
    dx = 0.0125
    s, model = model_at_start("channel_sand_bed",
                              ["gravity=[0.0, 0.0]", "turbulence.bed_as_wall_above=c2"])
    model.evaluate(s)
    z, wall_y = s.live("z"), s.live("wall_y")
    water = s.live("phase") == PHASE_WATER
    for row, expected in ((0.5, 0.5 * dx), (1.5, 1.5 * dx), (3.5, 1.0e300)):
        in_row = water & np.isclose(z, row * dx)
        assert in_row.sum() == 32
        assert np.allclose(wall_y[in_row], expected, rtol=1e-12)
