"""Cell-linked list (cells at least one search radius wide) and a Verlet neighbour list.

The neighbour list holds every pair closer than 2h + skin. It is shared by every pair sweep
and rebuilt only when some particle has moved more than skin/2 since the last build (then no
pair can have come within 2h unseen), or when particles were added, removed or re-sorted.
The entries beyond 2h add nothing to a pair sweep (the kernel and its gradient are zero
there, so the sweeps need no test for them).

It is a fixed-width table ``neighbours[i, :count[i]]``, filled in parallel without shared
writes (each particle i owns its row), with the moving (non-wall) neighbours first. Its
indices are unsigned so that numba indexes the state arrays with j = neighbours[i, k]
directly: with a signed j it adds a negative-index wraparound (compare and select) to each
of the 17 gathers of the force sweep (measured: the force sweep 1.15x faster with unsigned
indices, one thread, 97k particles). The state arrays themselves are reordered by cell every
few steps (``cell_sort_order``) so that neighbours sit close in memory.
"""
import math
from typing import NamedTuple

import numba
import numpy as np
from numba import njit, prange

# Verlet skin of the neighbour list, in units of h: the list holds pairs closer than
# (2 + SKIN_IN_H) h and is rebuilt after a displacement of SKIN_IN_H h / 2 (every ~4 steps at
# Mach 0.1 and Courant 0.25).
SKIN_IN_H = 0.2
SEARCH_RADIUS_IN_H = 2.0 + SKIN_IN_H     # the list's radius and the cells' least width


def max_neighbours_for(h_over_dx: float) -> int:
    """Row width of the neighbour table: 2.2 times the lattice count inside 2h, plus margin."""
    radius_in_dx = 2.0 * h_over_dx
    return int(math.ceil(2.2 * math.pi * radius_in_dx**2)) + 16


def allocate_neighbour_table(capacity: int, width: int):
    """Empty neighbour table (capacity x width, unsigned indices), the per-particle neighbour
    counts and the counts of moving (non-wall) neighbours among them."""
    return (np.zeros((capacity, width), dtype=np.uint32), np.zeros(capacity, dtype=np.int32),
            np.zeros(capacity, dtype=np.int32))


class NeighbourOverflow(RuntimeError):
    """A particle has more neighbours than the table can hold (extreme compression)."""


class Bins(NamedTuple):
    """Work arrays of the counting sort and of the neighbour scan (``allocate_bins``)."""
    cell: np.ndarray          # cell of each particle
    cell_start: np.ndarray    # first sorted slot of each cell (ncell + 1)
    fill: np.ndarray          # fill pointer of each cell
    sorted_ids: np.ndarray    # particle ids by cell
    sorted_x: np.ndarray      # x, z and kind in sorted order (the scan's candidates)
    sorted_z: np.ndarray
    sorted_kind: np.ndarray


def allocate_bins(capacity: int, ncx: int, ncz: int) -> Bins:
    """Work arrays allocated once: allocated afresh at every neighbour-list rebuild they cost
    more than the sort itself (memory mapped and faulted in each time: 2.3 ms against 0.86 ms
    per sort at 97k particles and 340k cells)."""
    return Bins(np.empty(capacity, dtype=np.int64), np.empty(ncx * ncz + 1, dtype=np.int64),
                np.empty(ncx * ncz, dtype=np.int64), np.empty(capacity, dtype=np.int64),
                np.empty(capacity), np.empty(capacity), np.empty(capacity, dtype=np.int8))


@njit(inline="always", cache=True)
def cell_coordinates(x, z, x_min, z_min, cell_dx, cell_dz, ncx, ncz):
    """Column and row (cx, cz) of the cell holding the point (x, z), clamped to the grid
    (recomputed by the scan: reading the sort's stored cell back was 1.5 % slower)."""
    return (min(max(int((x - x_min) / cell_dx), 0), ncx - 1),
            min(max(int((z - z_min) / cell_dz), 0), ncz - 1))


@njit(cache=True)
def bin_into(x, z, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz, bins):
    """Counting sort of particles 0..n-1 by cell, in the work arrays ``bins``
    (``allocate_bins``).

    Returns (cell_start, sorted_ids): the particles of cell c are
    sorted_ids[cell_start[c]:cell_start[c + 1]], in increasing order. Positions outside the
    grid are clamped to the border cells (the solver removes such particles before they get
    far).
    """
    cell, cell_start, fill, sorted_ids = bins.cell, bins.cell_start, bins.fill, bins.sorted_ids
    for i in range(n):
        cx, cz = cell_coordinates(x[i], z[i], x_min, z_min, cell_dx, cell_dz, ncx, ncz)
        cell[i] = cz * ncx + cx
    ncell = ncx * ncz
    cell_start[:] = 0
    for i in range(n):
        cell_start[cell[i] + 1] += 1
    for c in range(ncell):
        cell_start[c + 1] += cell_start[c]
    fill[:] = cell_start[:-1]
    for i in range(n):
        c = cell[i]
        sorted_ids[fill[c]] = i
        fill[c] += 1
    return cell_start, sorted_ids[:n]


def bin_particles(x, z, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz):
    """``bin_into`` with work arrays of its own: (cell_start, sorted_ids)."""
    return bin_into(x, z, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz,
                    allocate_bins(n, ncx, ncz))


@njit(parallel=True, cache=True)
def build_neighbour_list(x, z, kind, wall_kind, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz,
                         radius, period_x, neighbours, count, moving_count, bins):
    """Fill neighbours[i, :count[i]] with every j != i closer than ``radius``, the moving
    (non-wall) neighbours first: row i holds moving_count[i] of them, then its wall neighbours.

    The split lets the force sweep run one loop over fluid pairs and one over wall pairs, each
    without the other's terms (measured: 1.15x on the force sweep, 97k particles, 1 and 2
    threads), and the wall sweep read only the fluid around a wall particle.
    period_x > 0 makes the domain periodic in x with that period (Poiseuille, decaying
    turbulence); 0 means no periodicity. bins: the counting sort's work arrays
    (``allocate_bins``). Returns the largest count, so that the caller can
    detect an overflow of the table width (rows that overflow are left incomplete).
    No fastmath (it gave 1.11x here): with it, code that numba compiles in the process and the
    same code loaded from its cache round differently, so that a run repeated itself only
    with a warm cache (tests/unit/test_numba_cache.py).
    """
    cell_start, sorted_ids = bin_into(x, z, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz, bins)
    sorted_x, sorted_z, sorted_kind = bins.sorted_x, bins.sorted_z, bins.sorted_kind
    for s in prange(n):       # the candidates' data in scan order: read in sequence, 1.17x
        sorted_x[s] = x[sorted_ids[s]]
        sorted_z[s] = z[sorted_ids[s]]
        sorted_kind[s] = kind[sorted_ids[s]]
    width = neighbours.shape[1]
    r2max = radius * radius
    periodic = period_x > 0.0
    for i in prange(n):
        xi = x[i]
        zi = z[i]
        cx, cz = cell_coordinates(xi, zi, x_min, z_min, cell_dx, cell_dz, ncx, ncz)
        moving = 0
        walls = 0              # written from the end of the row, moved after the moving ones
        for dcz in range(-1, 2):
            jz = cz + dcz
            if jz < 0 or jz >= ncz:
                continue
            for dcx in range(-1, 2):
                jx = cx + dcx
                if periodic:
                    jx = jx % ncx
                elif jx < 0 or jx >= ncx:
                    continue
                c = jz * ncx + jx
                for s in range(cell_start[c], cell_start[c + 1]):
                    dx = minimum_image(xi - sorted_x[s], period_x)
                    dz = zi - sorted_z[s]
                    if dx * dx + dz * dz < r2max:
                        j = sorted_ids[s]
                        if j == i:
                            continue
                        room = moving + walls < width
                        if sorted_kind[s] == wall_kind:
                            if room:
                                neighbours[i, width - 1 - walls] = j
                            walls += 1
                        else:
                            if room:
                                neighbours[i, moving] = j
                            moving += 1
        if moving + walls <= width:
            for t in range(walls):     # forward copy, destination never after the source
                neighbours[i, moving + t] = neighbours[i, width - walls + t]
        count[i] = moving + walls
        moving_count[i] = moving
    largest = 0
    for i in range(n):
        largest = max(largest, count[i])
    return largest


@njit(cache=True)
def balanced_parts(work, parts):
    """Bounds of ``parts`` runs of consecutive items with about equal total ``work`` (one
    run per thread: a prange over the runs gives each thread one). Split evenly by count,
    threads get unequal shares where the work per item varies: walls deep in the bed have
    few fluid neighbours (sill, dx = 2 mm: 29 % and 71 % of the pairs on 2 threads); in the
    force sweep of T21 at dx = 12.5 mm the first half of the moving particles took 216 us and
    the second 190 us on one thread, 205 and 201 us split by neighbour count."""
    n_items = len(work)
    bounds = np.full(parts + 1, n_items, dtype=np.int64)
    bounds[0] = 0
    total = 0
    for b in range(n_items):
        total += work[b]
    done = 0
    part = 1
    for b in range(n_items):
        done += work[b]
        while part < parts and done * parts >= part * total:
            bounds[part] = b + 1
            part += 1
    return bounds


def runs_per_thread(work):
    """``balanced_parts`` with one run per numba thread (fewer if there are fewer items)."""
    return balanced_parts(work, max(min(numba.get_num_threads(), len(work)), 1))


@njit(parallel=True, cache=True)
def max_displacement(n, x, z, x_ref, z_ref):
    """Largest distance of particles 0..n-1 from their reference positions. [m]"""
    largest = 0.0
    for i in prange(n):
        dx = x[i] - x_ref[i]
        dz = z[i] - z_ref[i]
        largest = max(largest, dx * dx + dz * dz)
    return largest ** 0.5


@njit(cache=True)
def cell_sort_order(x, z, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz, bins):
    """Permutation that orders particles 0..n-1 by cell (row-major), for memory locality
    (a copy: ``bins`` are work arrays)."""
    _, sorted_ids = bin_into(x, z, n, x_min, z_min, cell_dx, cell_dz, ncx, ncz, bins)
    return sorted_ids.copy()


@njit(inline="always", cache=True)
def pair_offset(x, z, i, j, period_x):
    """Separation x_i - x_j, z_i - z_j with the minimum-image convention if periodic in x. [m]"""
    return minimum_image(x[i] - x[j], period_x), z[i] - z[j]


@njit(inline="always", cache=True)
def minimum_image(dx, period_x):
    """dx folded into [-period_x / 2, period_x / 2] if period_x > 0 (periodic in x). [m]"""
    if period_x > 0.0:
        dx -= period_x * np.rint(dx / period_x)
    return dx
