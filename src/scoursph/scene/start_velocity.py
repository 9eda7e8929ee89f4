"""The start velocity of a fluid block: its ``velocity``, or a ``velocity_profile``, plus a
``velocity_noise``.

**The profile** ``rough_log_law`` (not in the paper; for a developed channel) gives the block
the rough-wall log law over a bed at ``bed_level`` z_b [m],

    u(z) = (u* / kappa) ln(30 (z - z_b) / k_s),   0 below z_b + k_s / 30,   kappa = 0.41,

with the shear velocity u* [m/s] and the roughness k_s [m] (Nikuradse; e.g. Schlichting), in
place of the velocity's u (its w is kept). A plug at the depth-mean velocity gives the first
particle row above a bed the speed of the depth mean, so a stress (u_mean / u(dx / 2))^2
times the uniform flow's at the start (by the law: 3.8 at dx = 5 mm in the 0.1 m channel, 2.2
at 12.5 mm).

**The noise** comes in two forms, both seeded so that a run repeats:

- ``white``: each particle's u and w offset by values drawn uniformly from [-A, A]. The draw
  differs from particle to particle, so its divergence is of order A / dx: the water is
  compressed from the first step (an acoustic pressure of order rho_w c A, an estimate).
- ``solenoidal``: the velocity of a random stream function psi, u = d psi / dz,
  w = -d psi / dx, a sum of the block's box modes
  psi = sum a_mn sin(n pi zeta) cos(2 pi m xi + phi_mn), xi = (x - x0) / W, zeta = (z - z0) / H
  over its bounding box [x0, z0, x1, z1] (W, H its width and height), with every wavelength
  W / m and 2 H / n at least ``wavelength`` [m]. The field is divergence-free, has no normal
  component at the box's top and bottom (w = 0 at z0 and z1), is periodic over W (a block that
  spans a periodic domain stays periodic), and is the same field at every dx. Its rms per
  component over the box is scaled to A / sqrt(3), that of the white draw. Its SPH divergence
  on the lattice, and against a bed at rest below it, is not zero: in the 5 mm channel the
  held bed's load rose as fast as with the white draw (docs/granular.md, "The 5 mm channel's
  start").
"""
import numpy as np

KARMAN = 0.41


def rough_log_law(z, u_star: float, k_s: float):
    """u(z) = (u_* / kappa) ln(30 z / k_s), the rough-wall log law [m/s] (z above the bed [m])."""
    return u_star / KARMAN * np.log(30.0 * np.asarray(z, dtype=float) / k_s)


def start_velocity(block: dict, x: np.ndarray, z: np.ndarray, box) -> tuple:
    """(u, w) [m/s] of a block's particles at (x, z) [m], box = (x0, z0, x1, z1) its bounding
    box [m]: its velocity or velocity_profile, plus its velocity_noise (module docstring)."""
    u0, w0 = block.get("velocity", [0.0, 0.0])
    u, w = np.full(len(x), float(u0)), np.full(len(x), float(w0))
    profile = block.get("velocity_profile")
    if profile is not None:
        height = np.asarray(z, dtype=float) - profile.get("bed_level", box[1])
        k_s = profile["roughness"]
        u = np.where(height > k_s / 30.0,
                     rough_log_law(np.maximum(height, k_s / 30.0), profile["shear_velocity"], k_s),
                     0.0)
    noise = block.get("velocity_noise")
    if noise is not None and len(x):
        du, dw = start_noise(x, z, box, noise)
        u, w = u + du, w + dw
    return u, w


def start_noise(x: np.ndarray, z: np.ndarray, box, noise: dict) -> tuple:
    """(du, dw) [m/s] at the particles (x, z) [m] of a block whose bounding box is
    box = (x0, z0, x1, z1) [m], for the ``velocity_noise`` entry ``noise``."""
    rng = np.random.default_rng(noise.get("seed", 0))
    amplitude = float(noise["amplitude"])
    if noise.get("form", "white") == "white":
        draw = rng.uniform(-1.0, 1.0, (2, len(x)))
        return amplitude * draw[0], amplitude * draw[1]
    du, dw, mean_square = solenoidal_velocity(x, z, box, float(noise.get("wavelength", 0.05)),
                                              rng)
    scale = amplitude / np.sqrt(3.0 * mean_square)
    return scale * du, scale * dw


def solenoidal_velocity(x, z, box, wavelength: float, rng) -> tuple:
    """Unscaled (u, w) of the random stream function of the box modes with wavelengths of at
    least ``wavelength`` [m] (amplitudes a_mn ~ N(0, 1) / |k_mn|, phases uniform), and the
    field's mean square per component over the box, sum a_mn^2 |k_mn|^2 / 8 (the modes are
    orthogonal there), by which it is scaled: the same field at every dx."""
    x0, z0, x1, z1 = box
    width, height = x1 - x0, z1 - z0
    xi, zeta = (np.asarray(x) - x0) / width, (np.asarray(z) - z0) / height
    m_max = max(int(width / wavelength), 1)
    n_max = max(int(2.0 * height / wavelength), 1)
    u, w, mean_square = np.zeros(len(xi)), np.zeros(len(xi)), 0.0
    for m in range(1, m_max + 1):
        for n in range(1, n_max + 1):
            kx, kz = 2.0 * np.pi * m / width, np.pi * n / height
            a = rng.standard_normal() / np.hypot(kx, kz)
            phase = 2.0 * np.pi * m * xi + rng.uniform(0.0, 2.0 * np.pi)
            u += a * kz * np.cos(n * np.pi * zeta) * np.cos(phase)
            w += a * kx * np.sin(n * np.pi * zeta) * np.sin(phase)
            mean_square += a * a * (kx * kx + kz * kz) / 8.0
    return u, w, mean_square
