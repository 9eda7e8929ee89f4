"""Point probes (post.probes): Shepard kernel averages at fixed points."""
import numpy as np

from scoursph.post.probes import probe_averages


def lattice(dx=0.01):
    x, z = np.meshgrid(np.arange(0.0, 0.3, dx) + dx / 2, np.arange(0.0, 0.2, dx) + dx / 2)
    return x.ravel(), z.ravel(), np.full(x.size, dx * dx)


def test_a_constant_is_exact_and_a_linear_field_exact_at_a_lattice_centre():
    """Shepard reproduces constants; a linear field comes out at the kernel-weighted centroid,
    which is the probe itself where the lattice is symmetric about it (an interior node)."""
    x, z, volume = lattice()
    fields = {"u": np.full(x.size, 0.7), "w": 0.3 + 2.0 * x - 1.5 * z}
    got = probe_averages([0.155, 0.105], [0.105, 0.055], x, z, volume, fields, 0.015)
    assert np.allclose(got["u"], 0.7, rtol=0, atol=1e-14)
    expected = 0.3 + 2.0 * np.array([0.155, 0.105]) - 1.5 * np.array([0.105, 0.055])
    assert np.allclose(got["w"], expected, rtol=0, atol=1e-12)


def test_a_probe_without_particles_within_2h_reads_nan():
    x, z, volume = lattice()
    got = probe_averages([0.15], [0.5], x, z, volume, {"k": np.ones(x.size)}, 0.015)
    assert np.isnan(got["k"][0])
