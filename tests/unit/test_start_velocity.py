"""The start velocity of a block (scene/start_velocity.py): the solenoidal noise is
divergence-free, without flow through the box's top and bottom, periodic over its width, of the
white draw's rms and the same field at every dx; the log-law profile is the law."""
import numpy as np

from scoursph.scene.start_velocity import start_noise

BOX = (0.0, 0.0, 0.4, 0.1)                      # the water block of channel_sand_bed.yaml [m]
NOISE = {"amplitude": 0.01, "seed": 3, "form": "solenoidal", "wavelength": 0.05}


def _field(x, z):
    return start_noise(np.asarray(x, float), np.asarray(z, float), BOX, NOISE)


def test_the_solenoidal_noise_has_no_divergence_and_no_flow_through_top_and_bottom():
    rng = np.random.default_rng(0)
    x, z = rng.uniform(0.0, 0.4, 200), rng.uniform(0.0, 0.1, 200)
    step = 1e-6                                  # central differences [m]
    dudx = (_field(x + step, z)[0] - _field(x - step, z)[0]) / (2 * step)
    dwdz = (_field(x, z + step)[1] - _field(x, z - step)[1]) / (2 * step)
    # the divergence vanishes to the differences' truncation (1e-12 of the gradients' own
    # scale, about 1 / s here), while each gradient is of order A / wavelength
    scale = np.abs(dudx).max()
    assert scale > 0.05
    assert np.abs(dudx + dwdz).max() < 1e-6 * scale
    edge = np.linspace(0.0, 0.4, 50)
    for level in (0.0, 0.1):
        assert np.abs(_field(edge, np.full(50, level))[1]).max() < 1e-15
    # periodic over the box's width
    height = np.linspace(0.0, 0.1, 20)
    np.testing.assert_allclose(np.array(_field(np.zeros(20), height)),
                               np.array(_field(np.full(20, 0.4), height)), atol=1e-15)


def test_the_solenoidal_noise_has_the_white_rms_and_is_the_same_field_at_every_dx():
    fields = {}
    for dx in (0.0125, 0.005, 0.001):
        x, z = np.meshgrid(np.arange(dx / 2, 0.4, dx), np.arange(dx / 2, 0.1, dx))
        du, dw = _field(x.ravel(), z.ravel())
        fields[dx] = (x.ravel(), z.ravel(), du, dw)
    # on a fine lattice the rms per component is the white draw's A / sqrt(3) (the lattice
    # mean of the orthogonal box modes; 1 mm: within 1 %)
    _, _, du, dw = fields[0.001]
    assert abs(np.sqrt(0.5 * np.mean(du * du + dw * dw)) / (0.01 / np.sqrt(3)) - 1.0) < 0.01
    # the scaling uses the box, not the particles: a 12.5 mm particle takes the value that the
    # same point takes among the particles of the 5 mm lattice
    x, z, du, dw = fields[0.0125]
    x5, z5, _, _ = fields[0.005]
    among = _field(np.r_[x5, x], np.r_[z5, z])
    np.testing.assert_array_equal(among[0][len(x5):], du)
    np.testing.assert_array_equal(among[1][len(x5):], dw)


def test_the_log_law_profile_starts_a_channel_at_the_law_and_its_depth_mean():
    from scoursph.post.channel import depth_mean_log_law
    from scoursph.scene import load_scene
    from scoursph.scene.initial import initial_columns
    from tests.unit.test_scene import SCENES
    u_star, k_s = 0.054, 0.0045
    settings = ["resolution.dx=0.005", "fluid.1.velocity_profile.law=rough_log_law",
                f"fluid.1.velocity_profile.shear_velocity={u_star}",
                f"fluid.1.velocity_profile.roughness={k_s}"]
    columns = initial_columns(load_scene(SCENES / "channel_sand_bed.yaml", settings))
    water = (columns["phase"] == 0) & (columns["kind"] == 0)
    z, u = columns["z"][water], columns["u"][water]
    # the first row, z = dx / 2 above the bed at z = 0: (u*/kappa) ln(30 dx / 2 / k_s)
    first = np.isclose(z, 0.0025)
    np.testing.assert_allclose(u[first], u_star / 0.41 * np.log(30 * 0.0025 / k_s), rtol=1e-12)
    # the lattice's mean over 20 rows against the depth mean of the law, (u*/kappa)(ln(h/z0)
    # - 1 + z0/h) = 0.7245 m/s: a midpoint sum of a log, within 1 %
    assert abs(u.mean() / depth_mean_log_law(0.1, u_star, k_s) - 1.0) < 0.01
    # the sand below keeps its start at rest
    assert np.all(columns["u"][columns["phase"] == 1] == 0.0)
