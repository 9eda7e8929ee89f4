"""Pressure in a rectangular water column at the instant its gate is removed (dam break, t = 0+).

An incompressible fluid released from rest keeps zero velocity at t = 0+ but its pressure jumps
at once to the field that gives div(Dv/Dt) = 0: the harmonic field with
    p = 0 on the free faces (top z = H and the released face x = a),
    dp/dx = 0 on the back wall (x = 0: the wall holds the fluid, a_x = 0),
    dp/dz = -rho g on the bed (z = 0: a_z = 0).
With x measured from the back wall towards the released face and z from the bed, the solution
(separation of variables, k_n = (2 n + 1) pi / (2 H)) is
    p(x, z) = rho g (H - z) - (2 rho g / H) sum_n cos(k_n z) cosh(k_n x) / (k_n^2 cosh(k_n a)),
which is hydrostatic far from the released face and zero on it. [Pa]

Why a scene would start from it: a weakly compressible solver started from the hydrostatic
field sends a rarefaction of amplitude rho g H from the released face that reflects off the
back wall as a tension of the same order (measured at a/dx = 40, c = 19.8 m/s: p down to -9 kPa
at the back wall at t = 0.02 s, four times rho g H). In water (c = 1480 m/s) this transient lasts
a few microseconds; with the solver's artificial c = 10 U it lasts 0.02 s and tears the
columns next to the wall off it. Starting from the t = 0+ field removes the transient instead
of damping it.
"""
import numpy as np

# initial_pressure values of a fluid block that start from this field, by released face
RELEASED_FACES = ("released_at_x_max", "released_at_x_min")
TERMS = 400   # the series' terms decay as 1/n^2; 400 give the face pressure within 1e-3 rho g H


def released_column_pressure(distance_from_wall, height_above_bed, width, height, density,
                             gravity):
    """p(x, z) above for points of the column; width a and height H [m], density [kg/m^3],
    gravity g [m/s^2] (magnitude). Returns Pa, clipped at zero."""
    x = np.asarray(distance_from_wall, dtype=float)
    z = np.asarray(height_above_bed, dtype=float)
    series = np.zeros(np.broadcast(x, z).shape)
    for n in range(TERMS):     # term by term: memory of one field, not TERMS of them
        k = (2 * n + 1) * np.pi / (2.0 * height)
        # cosh(k x) / cosh(k a) without overflow
        ratio = np.exp(k * (x - width)) * (1.0 + np.exp(-2.0 * k * x)) / (1.0 + np.exp(-2.0 * k * width))
        series += np.cos(k * z) * ratio / k**2
    pressure = density * gravity * ((height - z) - 2.0 / height * series)
    return np.maximum(pressure, 0.0)
