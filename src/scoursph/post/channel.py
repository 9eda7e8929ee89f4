"""Uniform open-channel flow, periodic in x, over a rigid or a sediment bed (mobile-bed issue,
sections 2 and 3): the bed stress, the velocity profile and the sediment flux.

A channel of depth h on a slope S (gravity tilted, g (sin theta_s, -cos theta_s) with
tan theta_s = S) is uniform when the weight of the water along the slope balances the bed
stress:

    tau_b = rho g h S,          u_* = sqrt(tau_b / rho) = sqrt(g h S)           [Pa, m/s]

(the momentum balance of a unit bed length; g h S with g = |g|, S small). Over a rough bed
of equivalent sand roughness k_s the mean velocity at height z above the bed follows the
rough-wall log law (Nikuradse; e.g. Schlichting)

    u(z) / u_* = (1 / kappa) ln(30 z / k_s),   kappa = 0.41,   k_s = 2.5 d50 here,

whose mean over the depth (u = 0 below z_0 = k_s / 30) is (u_* / kappa) (ln(h / z_0) - 1 +
z_0 / h). The Shields number of the bed stress
is theta = tau_b / ((rho_s - rho_w) g d50), and bed load laws give the dimensionless flux
q_* = q_s / sqrt((s - 1) g d50^3), s = rho_s / rho_w, of the grain volume flux per unit
width q_s [m^2/s]:

    Meyer-Peter & Mueller (1948)     q_* = 8    (theta - 0.047)^1.5
    Wong & Parker (2006)             q_* = 3.97 (theta - 0.0495)^1.5   (J. Hydraul. Eng. 132:1159)

Measurements on snapshots (``io.read_snapshot`` datasets; z measured from a given bed
level, lengths in m):
- ``layer_means``: time-mean of a particle column in layers one lattice spacing thick above
  the bed, volume-weighted, with the layers' mean height;
- ``sediment_flux``: the grain volume crossing a section per unit width and time, from the
  displacement of every sediment particle between two snapshots (followed by its id,
  unwrapped across the periodic seam): q_s = (1 - n) sum_i V_i dx_i / (L dt), V_i = m_i /
  rho_i its bulk volume and n the porosity. In a periodic channel this equals the flux
  through any section, averaged over the section's position;
- ``band_mean``: a volume-weighted mean of a column over the particles of one phase in a
  height band, e.g. the model's stresses on the bed: rho sqrt(c_mu) k at the first water row
  (the equilibrium wall function's u_*^2 = c_mu^(1/2) k), rho nu du/dz there, and, in the top
  sand rows, rho_g nu ||s||, the stress that Eq. 4 compares with the yield stress.
"""
import math

import numpy as np

from ..scene.start_velocity import KARMAN, rough_log_law  # noqa: F401 (the law's one home)

PHASE_WATER, PHASE_SEDIMENT, KIND_FLUID = 0, 1, 0


def shear_velocity(g: float, depth: float, slope: float) -> float:
    """u_* = sqrt(g h S) of uniform flow [m/s]."""
    return math.sqrt(g * depth * slope)


def momentum_balance_stress(rho: float, g: float, depth: float, slope: float) -> float:
    """tau_b = rho g h S, the bed stress of uniform flow [Pa]."""
    return rho * g * depth * slope


def slope_for_shields(theta: float, depth: float, d50: float, rho_s: float, rho_w: float) -> float:
    """The slope S whose bed stress rho_w g h S is the Shields number theta of grains d50. [-]"""
    return theta * (rho_s - rho_w) * d50 / (rho_w * depth)


def shields_number(tau_b: float, g: float, d50: float, rho_s: float, rho_w: float) -> float:
    """theta = tau_b / ((rho_s - rho_w) g d50). [-]"""
    return tau_b / ((rho_s - rho_w) * g * d50)


def depth_mean_log_law(depth: float, u_star: float, k_s: float) -> float:
    """Mean of ``rough_log_law`` over 0 <= z <= h with u = 0 below z_0 = k_s / 30:
    (u_*/kappa)(ln(h/z_0) - 1 + z_0/h). [m/s]"""
    z0 = k_s / 30.0
    return u_star / KARMAN * (math.log(depth / z0) - 1.0 + z0 / depth)


def wong_parker(theta):
    """q_* = 3.97 (theta - 0.0495)^1.5, zero below the threshold (Wong & Parker 2006). [-]"""
    return 3.97 * np.maximum(np.asarray(theta, dtype=float) - 0.0495, 0.0) ** 1.5


def meyer_peter_mueller(theta):
    """q_* = 8 (theta - 0.047)^1.5, zero below the threshold (Meyer-Peter & Mueller 1948). [-]"""
    return 8.0 * np.maximum(np.asarray(theta, dtype=float) - 0.047, 0.0) ** 1.5


def einstein_number(q_s, g: float, d50: float, rho_s: float, rho_w: float):
    """q_* = q_s / sqrt((s - 1) g d50^3), s = rho_s / rho_w, of a grain volume flux q_s
    [m^2/s]. [-]"""
    return np.asarray(q_s, dtype=float) / math.sqrt((rho_s / rho_w - 1.0) * g * d50 ** 3)


def _material(snapshot, phase: int) -> np.ndarray:
    return (snapshot.phase.values == phase) & (snapshot.kind.values == KIND_FLUID)


def water_depth(snapshot, length: float) -> float:
    """Depth of the water layer, its volume per unit bed length sum m / rho / L [m]."""
    water = _material(snapshot, PHASE_WATER)
    return float(np.sum(snapshot.mass.values[water] / snapshot.rho.values[water]) / length)


def layer_means(snapshots, name: str, bed_level: float, dz: float, layers: int,
                phase: int = PHASE_WATER):
    """Time-mean of column ``name`` in ``layers`` layers [k dz, (k + 1) dz) above
    ``bed_level``, over the particles of ``phase`` in all ``snapshots``, weighted by volume.
    Returns (mean height above the bed of each layer [m], mean of the column); NaN where a
    layer holds no particle."""
    total = np.zeros(layers)
    height = np.zeros(layers)
    weight = np.zeros(layers)
    for snap in snapshots:
        keep = _material(snap, phase)
        z = snap.z.values[keep] - bed_level
        volume = snap.mass.values[keep] / snap.rho.values[keep]
        layer = np.floor(z / dz).astype(int)
        inside = (layer >= 0) & (layer < layers)
        layer, volume, z = layer[inside], volume[inside], z[inside]
        weight += np.bincount(layer, volume, layers)
        height += np.bincount(layer, volume * z, layers)
        total += np.bincount(layer, volume * snap[name].values[keep][inside], layers)
    with np.errstate(invalid="ignore", divide="ignore"):
        return height / weight, total / weight


def band(snapshot, phase: int, z_low: float, z_high: float) -> np.ndarray:
    """Mask of the non-wall particles of ``phase`` with z_low <= z < z_high [m]."""
    z = snapshot.z.values
    return _material(snapshot, phase) & (z >= z_low) & (z < z_high)


def band_mean(snapshots, values, phase: int, z_low: float, z_high: float) -> float:
    """Volume-weighted mean over all ``snapshots`` of ``values(snapshot)`` (an array over
    all particles) at the particles of ``phase`` with z_low <= z < z_high."""
    total = weight = 0.0
    for snap in snapshots:
        keep = band(snap, phase, z_low, z_high)
        volume = snap.mass.values[keep] / snap.rho.values[keep]
        total += float(np.sum(volume * np.asarray(values(snap))[keep]))
        weight += float(np.sum(volume))
    return total / weight if weight > 0.0 else math.nan


def sediment_flux(first, second, length: float, porosity: float) -> float:
    """Grain volume flux per unit width q_s [m^2/s] between two snapshots (module docstring):
    (1 - n) sum_i V_i dx_i / (L dt) over the sediment particles present in both, dx_i unwrapped
    across the periodic seam (a particle must move less than L/2 between the snapshots)."""
    a, b = _material(first, PHASE_SEDIMENT), _material(second, PHASE_SEDIMENT)
    pid_a, pid_b = first.pid.values[a], second.pid.values[b]
    common, ia, ib = np.intersect1d(pid_a, pid_b, return_indices=True)
    shift = second.x.values[b][ib] - first.x.values[a][ia]
    shift -= length * np.round(shift / length)
    volume = (second.mass.values[b] / second.rho.values[b])[ib]
    dt = float(second.attrs["time"]) - float(first.attrs["time"])
    return (1.0 - porosity) * float(np.sum(volume * shift)) / (length * dt)
