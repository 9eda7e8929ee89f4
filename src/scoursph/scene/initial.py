"""Initial particle columns of a scene: positions, velocities, densities, masses, kinds.

Returns plain numpy columns so that the scene layer knows nothing of the solver; the solver
packs them into its particle state. Kind and phase codes match ``scoursph.sph.state``.

In a scene with sediment, layered blocks (water over a bed) start from the weight of the column
above each particle, p = g sum_above rho_0 dx (+ half its own), instead of one block's
rho_0 g (surface - z); and a wall particle whose fluid neighbours are mostly sediment carries
the sediment's reference density and mass, so that the pair term m_w (p_i/rho_i^2 +
p_w/rho_w^2) of a wall matches that of the sediment it holds (with the water's density the
wall pushed a bed 25 % harder than the bed itself, for a density ratio 2).
"""
import numpy as np
from scipy.spatial import cKDTree

from .lattice import (lattice_indices_below_polyline, lattice_indices_in_polygon, remove_indices, shape_vertices,
                      tank_rectangles, unique_indices, rectangle_vertices, wall_layer_count)
from .release import RELEASED_FACES, released_column_pressure
from .scene import Scene
from .start_velocity import start_velocity

KIND_FLUID, KIND_WALL = 0, 1
PHASE_CODES = {"water": 0, "sediment": 1}


def wall_indices(scene: Scene) -> np.ndarray:
    dx = scene.dx
    thickness = wall_layer_count(scene.h, dx) * dx
    sets = []
    for spec in scene.config["walls"]:
        if "polyline" in spec:
            sets.append(lattice_indices_below_polyline(spec["polyline"], thickness, dx))
        elif "tank" in spec:
            for slab in tank_rectangles(spec["tank"], spec.get("open_top", True), thickness):
                sets.append(lattice_indices_in_polygon(rectangle_vertices(slab), dx))
        else:
            sets.append(lattice_indices_in_polygon(shape_vertices(spec), dx))
    return unique_indices(sets)


def _wall_reference_density(scene: Scene) -> float:
    waters = [m.density for m in scene.materials.values() if m.phase == "water"]
    return waters[0] if waters else next(iter(scene.materials.values())).density


def initial_columns(scene: Scene) -> dict:
    """Columns x, z, u, w, rho, mass, rho_ref, nu_ref, kind, phase for every particle."""
    dx = scene.dx
    g = float(np.hypot(*scene.gravity))
    c2 = scene.sound_speed ** 2
    walls = wall_indices(scene)
    taken = walls
    parts = []
    for block in scene.config["fluid"]:
        material = scene.materials[block["material"]]
        vertices = shape_vertices(block)
        indices = remove_indices(lattice_indices_in_polygon(vertices, dx), taken)
        taken = unique_indices([taken, indices])
        x = (indices[:, 0] + 0.5) * dx
        z = (indices[:, 1] + 0.5) * dx
        start = block.get("initial_pressure", "hydrostatic")
        if start == "hydrostatic" and len(z):
            surface = block.get("surface_level", float(vertices[:, 1].max()))
            pressure = material.density * g * np.maximum(surface - z, 0.0)
        elif start in RELEASED_FACES and len(z):
            pressure = _released_pressure(block, start, x, z, material.density, g)
        else:
            pressure = np.zeros_like(z)
        rho = material.density + pressure / c2
        u, w = start_velocity(block, x, z, (*vertices.min(axis=0), *vertices.max(axis=0)))
        parts.append(dict(
            x=x, z=z, u=u, w=w, rho=rho, mass=rho * dx * dx,
            rho_ref=np.full_like(x, material.density), nu_ref=np.full_like(x, material.viscosity),
            kind=np.full(len(x), KIND_FLUID, dtype=np.int8),
            phase=np.full(len(x), PHASE_CODES[material.phase], dtype=np.int8),
            hydrostatic=np.full(len(x), start == "hydrostatic")))
    has_sediment = any(m.phase == "sediment" for m in scene.materials.values())
    if has_sediment and parts:
        _start_from_column_weight(parts, dx, g, c2)
    rho_wall = _wall_reference_density(scene)
    water_viscosity = max((m.viscosity for m in scene.materials.values() if m.phase == "water"),
                          default=0.0)
    xw = (walls[:, 0] + 0.5) * dx
    zw = (walls[:, 1] + 0.5) * dx
    rho_ref_wall = np.full_like(xw, rho_wall)
    if has_sediment and parts and len(xw):
        rho_ref_wall = _wall_density_of_neighbours(xw, zw, parts, 2.0 * scene.h, rho_ref_wall)
    parts.append(dict(
        x=xw, z=zw, u=np.zeros_like(xw), w=np.zeros_like(xw), rho=rho_ref_wall.copy(),
        mass=rho_ref_wall * dx * dx, rho_ref=rho_ref_wall,
        nu_ref=np.full_like(xw, water_viscosity),
        kind=np.full(len(xw), KIND_WALL, dtype=np.int8),
        phase=np.full(len(xw), PHASE_CODES["water"], dtype=np.int8),
        hydrostatic=np.zeros(len(xw), dtype=bool)))
    columns = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    columns.pop("hydrostatic")
    return columns


def _released_pressure(block: dict, start: str, x, z, density: float, g: float) -> np.ndarray:
    """start = released_at_x_max / _x_min: the t = 0+ field of a rectangular column whose face
    at x_max (x_min) is released, the opposite face held by a wall (``release``)."""
    x0, z0, x1, z1 = block["rectangle"]
    from_wall = x - x0 if start == "released_at_x_max" else x1 - x
    return released_column_pressure(from_wall, z - z0, x1 - x0, z1 - z0, density, g)


def _start_from_column_weight(parts: list, dx: float, g: float, c2: float) -> None:
    """Hydrostatic blocks: p = g (sum of rho_0 dx over the fluid above + rho_0 dx / 2). [Pa]"""
    x = np.concatenate([p["x"] for p in parts])
    z = np.concatenate([p["z"] for p in parts])
    rho_ref = np.concatenate([p["rho_ref"] for p in parts])
    column = np.round(x / dx - 0.5).astype(np.int64)
    order = np.lexsort((-z, column))                   # by column, top first
    load = rho_ref[order] * dx
    start = np.r_[True, column[order][1:] != column[order][:-1]]
    cumulative = np.cumsum(load)
    offset = np.maximum.accumulate(np.where(start, cumulative - load, 0.0))
    pressure = np.empty_like(z)
    pressure[order] = g * (cumulative - offset - 0.5 * load)
    first = 0
    for part in parts:
        count = len(part["x"])
        p = np.where(part["hydrostatic"], pressure[first:first + count], 0.0)
        part["rho"] = part["rho_ref"] + p / c2
        part["mass"] = part["rho"] * dx * dx
        first += count


def _wall_density_of_neighbours(xw, zw, parts, radius, rho_default) -> np.ndarray:
    """Reference density of the majority phase of each wall particle's fluid neighbours."""
    x = np.concatenate([p["x"] for p in parts])
    z = np.concatenate([p["z"] for p in parts])
    sediment = np.concatenate([p["phase"] for p in parts]) == PHASE_CODES["sediment"]
    rho_ref = np.concatenate([p["rho_ref"] for p in parts])
    if not sediment.any():
        return rho_default
    rho_sediment = rho_ref[sediment][0]
    tree = cKDTree(np.column_stack([x, z]))
    result = rho_default.copy()
    for k, near in enumerate(tree.query_ball_point(np.column_stack([xw, zw]), radius)):
        if near and sediment[near].mean() > 0.5:
            result[k] = rho_sediment
    return result
