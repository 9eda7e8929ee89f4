"""Solid walls from fixed boundary particles (Adami, Hu & Adams 2012, J. Comput. Phys. 231).

Each wall particle w takes the pressure extrapolated from its fluid neighbours f,
    p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf,
clamped at zero (walls only push, see ``forces``), and the density that the equation of state
gives for that pressure.

Two ghost velocities extend the fluid velocity v~ (Shepard average around the wall particle)
into the wall, n being the unit vector from the wall particle towards its fluid neighbours:
- the mirror velocity v~ - 2 (v~ . n) n, seen by the continuity equation: it reverses the
  normal component, so fluid approaching a wall is compressed and repelled, and keeps the
  tangential one, so fluid sliding along a wall sees no spurious divergence;
- the stress velocity, seen by the velocity gradient and the viscous term: -v~ for a no-slip
  wall (the velocity vanishes on the wall surface), the mirror velocity for a free-slip wall.
Walls are at rest.
"""
from typing import NamedTuple

import numpy as np
from numba import njit, prange

from .eos import density_from_pressure
from .kernel import wendland_c2
from .neighbours import minimum_image, pair_offset, runs_per_thread

WALL_BLOCK = 32                 # wall particles swept side by side, one per vector lane
SORT_WINDOW = 4 * WALL_BLOCK    # active walls regrouped by neighbour count within this window


class WallBlocks(NamedTuple):
    """The first arguments of ``wall_sweep`` (``wall_blocks``)."""
    bounds: np.ndarray
    lanes: np.ndarray
    lane_count: np.ndarray
    block_width: np.ndarray
    block_neighbours: np.ndarray
    sums: np.ndarray


def wall_blocks(active_walls, neighbours, moving_count) -> WallBlocks:
    """Blocks of the wall sweep, built at each neighbour-list rebuild from the wall particles
    ``active_walls`` (those with moving neighbours; ``quiet_walls`` for the others).

    A wall particle has about 9 fluid neighbours, too few for a loop over its own neighbours
    to vectorise; so the sweep takes WALL_BLOCK wall particles at a time and loops over their
    k-th neighbours together. Within each SORT_WINDOW of consecutive active walls (close in
    space, so they share fluid neighbours in cache) the walls are ordered by neighbour count,
    so that the walls of a block have similar counts and few lanes idle.
    Measured (2 threads, same-process A/B against the loop over each wall's own neighbours):
    1.79x / 1.15x / 1.19x on the water-sediment dam break (5202 active walls), the sill at
    dx = 2 mm (1944) and the dam break at 97k particles (1680); then 1.38x / 1.34x / 1.10x
    more from giving each thread an equal share of the work (``balanced_parts``).

    Returns WallBlocks: ``bounds``, the runs of blocks given to each thread
    (``balanced_parts``, for the thread count at the rebuild); ``lanes``, the wall particle of
    each lane (n_blocks x WALL_BLOCK; the last block is padded with lanes of count 0);
    ``lane_count``, its moving-neighbour count; ``block_width``, the largest count in each
    block; ``block_neighbours``, the neighbour of each lane at each depth k (n_blocks x width
    x WALL_BLOCK, entries past a lane's count repeat a valid index); ``sums``, the sweep's work
    array (n_blocks x 9 x WALL_BLOCK).
    """
    n_blocks = -(-len(active_walls) // WALL_BLOCK)
    width = int(moving_count[active_walls].max()) if len(active_walls) else 0
    lanes = np.empty((n_blocks, WALL_BLOCK), dtype=np.int64)
    lane_count = np.empty((n_blocks, WALL_BLOCK), dtype=np.int32)
    block_width = np.empty(n_blocks, dtype=np.int64)
    block_neighbours = np.empty((n_blocks, width, WALL_BLOCK), dtype=np.uint32)
    fill_wall_blocks(active_walls, neighbours, moving_count, lanes, lane_count, block_width,
                     block_neighbours)
    # a block's work: its width plus 2 (zeroing and finishing its lanes)
    bounds = runs_per_thread(block_width + 2)
    return WallBlocks(bounds, lanes, lane_count, block_width, block_neighbours,
                      np.empty((n_blocks, 9, WALL_BLOCK)))


@njit(parallel=True, cache=True)
def fill_wall_blocks(active_walls, neighbours, moving_count, lanes, lane_count, block_width,
                     block_neighbours):
    """Fill the arrays of ``wall_blocks``.

    A padding lane repeats its block's first wall (lane 0, always a real one: block b exists
    because wall b * WALL_BLOCK does). It must name a wall of its own block, not a fixed one
    such as the last active wall: numba's parfor pass hoists a loop-invariant read like
    ``active_walls[n_active - 1]`` out of the prange, where it runs even when the loop has
    no iteration, and with no active walls it read active_walls[-1] of an empty array.
    """
    n_active = len(active_walls)
    n_blocks = lanes.shape[0]
    blocks_per_window = SORT_WINDOW // WALL_BLOCK
    for window in prange(-(-n_blocks // blocks_per_window)):
        start = window * SORT_WINDOW
        stop = min(start + SORT_WINDOW, n_active)
        order = np.argsort(moving_count[active_walls[start:stop]])
        for b in range(window * blocks_per_window,
                       min((window + 1) * blocks_per_window, n_blocks)):
            widest = 0
            for lane in range(WALL_BLOCK):
                a = b * WALL_BLOCK + lane
                if a < n_active:
                    i = active_walls[start + order[a - start]]
                    count = moving_count[i]
                else:                                  # padding lane: contributes nothing
                    i = lanes[b, 0]
                    count = 0
                lanes[b, lane] = i
                lane_count[b, lane] = count
                widest = max(widest, count)
                for k in range(block_neighbours.shape[1]):
                    block_neighbours[b, k, lane] = neighbours[i, min(k, max(count - 1, 0))]
            block_width[b] = widest


@njit(parallel=True, cache=True)
def wall_sweep(bounds, lanes, lane_count, block_width, block_neighbours, sums, x, z, u, w,
               rho, p, rho_ref, h, period_x, gx, gz, sound_speed, slip_sign, clamp_negative,
               u_grad, w_grad, u_mirror, w_mirror):
    """Set pressure, density and ghost velocities of the active wall particles, swept in the
    blocks of ``wall_blocks``.

    slip_sign = -1 for no-slip walls, +1 for free-slip walls. The ghost arrays of moving
    particles are not written: the sweeps read u, w for them. Units: SI. No fastmath: it
    reordered the sums differently in freshly compiled and cached code
    (``neighbours.build_neighbour_list``).
    """
    for part in prange(len(bounds) - 1):
        for b in range(bounds[part], bounds[part + 1]):
            sweep_block(b, lanes, lane_count, block_width, block_neighbours, sums, x, z, u, w,
                        rho, p, rho_ref, h, period_x, gx, gz, sound_speed, slip_sign,
                        clamp_negative, u_grad, w_grad, u_mirror, w_mirror)


@njit(inline="always", cache=True)
def sweep_block(b, lanes, lane_count, block_width, block_neighbours, sums, x, z, u, w, rho, p,
                rho_ref, h, period_x, gx, gz, sound_speed, slip_sign, clamp_negative, u_grad,
                w_grad, u_mirror, w_mirror):
    """The wall particles of block b (``wall_sweep``)."""
    for lane in range(WALL_BLOCK):
        for q in range(7):
            sums[b, q, lane] = 0.0
        sums[b, 7, lane] = x[lanes[b, lane]]
        sums[b, 8, lane] = z[lanes[b, lane]]
    for k in range(block_width[b]):
        for lane in range(WALL_BLOCK):      # the k-th fluid neighbour of each wall
            j = block_neighbours[b, k, lane]
            dx = minimum_image(sums[b, 7, lane] - x[j], period_x)
            dz = sums[b, 8, lane] - z[j]
            wij = wendland_c2((dx * dx + dz * dz) ** 0.5, h)
            if k >= lane_count[b, lane]:
                wij = 0.0
            sums[b, 0, lane] += wij
            sums[b, 1, lane] += p[j] * wij
            sums[b, 2, lane] += rho[j] * (gx * dx + gz * dz) * wij
            sums[b, 3, lane] += u[j] * wij
            sums[b, 4, lane] += w[j] * wij
            sums[b, 5, lane] -= dx * wij
            sums[b, 6, lane] -= dz * wij
    for lane in range(WALL_BLOCK):
        if lane_count[b, lane] > 0:
            set_wall(lanes[b, lane], sums[b, 0, lane], sums[b, 1, lane] + sums[b, 2, lane],
                     sums[b, 3, lane], sums[b, 4, lane], sums[b, 5, lane], sums[b, 6, lane],
                     rho_ref, sound_speed, slip_sign, clamp_negative, p, rho, u_grad,
                     w_grad, u_mirror, w_mirror)


@njit(inline="always", cache=True)
def set_wall(i, weight, pressure_sum, u_sum, w_sum, nx, nz, rho_ref, sound_speed, slip_sign,
             clamp_negative, p, rho, u_grad, w_grad, u_mirror, w_mirror):
    """Wall particle i from its kernel-weighted sums: weight sum_f W, pressure_sum
    sum_f [p_f + rho_f (g . x_wf)] W, velocity sums, and (nx, nz) = sum_f (x_f - x_w) W."""
    if weight > 0.0:
        p_wall = pressure_sum / weight
        if clamp_negative:
            p_wall = max(p_wall, 0.0)
        u_mean = u_sum / weight
        w_mean = w_sum / weight
        norm = max((nx * nx + nz * nz) ** 0.5, 1e-300)
        normal = (u_mean * nx + w_mean * nz) / (norm * norm)
        u_mirror[i] = u_mean - 2.0 * normal * nx
        w_mirror[i] = w_mean - 2.0 * normal * nz
        if slip_sign < 0.0:
            u_grad[i] = -u_mean
            w_grad[i] = -w_mean
        else:
            u_grad[i] = u_mirror[i]
            w_grad[i] = w_mirror[i]
    else:
        p_wall = 0.0
        u_grad[i] = 0.0
        w_grad[i] = 0.0
        u_mirror[i] = 0.0
        w_mirror[i] = 0.0
    p[i] = p_wall
    rho[i] = density_from_pressure(p_wall, rho_ref[i], sound_speed)


@njit(parallel=True, cache=True)
def wall_normals(wall_ids, x, z, neighbours, count, moving_count, h, period_x,
                 normal_x, normal_z):
    """Unit normal of the wall surface at each wall particle ``wall_ids``, pointing out of
    the wall, from the wall's own particles: the direction of sum_k (x_j - x_k) W_jk over the
    wall neighbours k of j (the wall's mass lies behind its surface). Zero where that sum is
    under a tenth of sum_k |x_j - x_k| W_jk, i.e. inside the wall, where the layers on both
    sides cancel (the contact force then stays radial). Walls do not move: computed once."""
    for t in prange(wall_ids.size):
        j = wall_ids[t]
        sum_x = 0.0
        sum_z = 0.0
        one_sided = 0.0
        for k in range(moving_count[j], count[j]):
            q = neighbours[j, k]
            dx = minimum_image(x[j] - x[q], period_x)
            dz = z[j] - z[q]
            r = (dx * dx + dz * dz) ** 0.5
            weight = wendland_c2(r, h)
            sum_x += dx * weight
            sum_z += dz * weight
            one_sided += r * weight
        norm = (sum_x * sum_x + sum_z * sum_z) ** 0.5
        if norm > 0.1 * one_sided:
            normal_x[j] = sum_x / norm
            normal_z[j] = sum_z / norm
        else:
            normal_x[j] = 0.0
            normal_z[j] = 0.0


def quiet_walls(quiet, p, rho, rho_ref, u_grad, w_grad, u_mirror, w_mirror) -> None:
    """Wall particles without moving neighbours (indices ``quiet``): zero pressure,
    reference density, ghost velocities at rest: what ``wall_sweep`` gives a wall particle
    with no fluid within 2h. Set at each neighbour-list rebuild (no fluid can come within 2h
    of a quiet wall before the next one)."""
    p[quiet] = 0.0
    rho[quiet] = rho_ref[quiet]
    for ghost in (u_grad, w_grad, u_mirror, w_mirror):
        ghost[quiet] = 0.0


@njit(cache=True)
def nearest_wall_distance(ids, x, z, neighbours, count, moving_count, period_x):
    """Smallest distance [m] from a particle of ``ids`` to a wall neighbour (listed after the
    moving ones in each row), and that particle's index (-1 if none has a wall neighbour)."""
    nearest = 1.0e300
    where = -1
    for m in range(ids.shape[0]):
        i = ids[m]
        for k in range(moving_count[i], count[i]):
            dx, dz = pair_offset(x, z, i, neighbours[i, k], period_x)
            r = (dx * dx + dz * dz) ** 0.5
            if r < nearest:
                nearest = r
                where = i
    return nearest, where
