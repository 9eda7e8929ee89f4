"""Numba solver core: kernel, neighbours, gradient correction, forces, walls, integrator."""
from .compiled_cache import clear_if_stale

# before any module of the package compiles or loads a function (compiled_cache.py says why)
clear_if_stale()
