"""Scene files: load YAML, apply ``--set`` overrides, validate, return a typed ``Scene``.

Errors name the file, the dotted key, the offending value and what is allowed, in one line
(``SceneError``); the CLI prints it and exits with status 2.
"""
import copy
import math
from dataclasses import dataclass
from pathlib import Path

import jsonschema
import numpy as np
import yaml

from ..sph.neighbours import SEARCH_RADIUS_IN_H
from .lattice import shape_vertices
from .release import RELEASED_FACES
from .schema import MATERIAL, NUMERICS_DEFAULTS, SCENE_SCHEMA

# the schema's (paper's) defaults of a material's optional keys
MATERIAL_DEFAULTS = {key: spec["default"] for key, spec in MATERIAL["properties"].items()
                     if "default" in spec}


class SceneError(ValueError):
    """A scene file or override is invalid. The message is one line meant for the user."""


@dataclass(frozen=True)
class Material:
    name: str
    phase: str          # "water" or "sediment"
    density: float      # reference density [kg/m^3]
    viscosity: float    # kinematic viscosity [m^2/s]


@dataclass(frozen=True)
class Scene:
    """A validated scene. ``config`` holds the full resolved dictionary (for provenance)."""

    name: str
    config: dict

    @property
    def dx(self) -> float:
        """Initial particle spacing [m]."""
        return float(self.config["resolution"]["dx"])

    @property
    def h(self) -> float:
        """Smoothing length [m] (kernel support 2h)."""
        return self.dx * float(self.config["resolution"]["h_over_dx"])

    @property
    def gravity(self) -> tuple:
        return tuple(float(g) for g in self.config["gravity"])

    @property
    def sound_speed(self) -> float:
        """Speed of sound c [m/s]: given, or velocity_scale / mach."""
        c = self.config["sound_speed"]
        return float(c["value"]) if "value" in c else float(c["velocity_scale"]) / float(c["mach"])

    @property
    def materials(self) -> dict:
        return {name: Material(name=name, phase=m["phase"], density=float(m["density"]),
                               viscosity=float(m.get("viscosity", 0.0)))
                for name, m in self.config["materials"].items()}

    @property
    def sediment(self) -> dict | None:
        """The sediment material's constants with the schema's (paper's) defaults filled in,
        plus its name; None for a scene without sediment."""
        names = [n for n, m in self.config["materials"].items() if m["phase"] == "sediment"]
        if not names:
            return None
        if len(names) > 1:
            raise SceneError(f"scene {self.name}: the granular model takes one sediment "
                             f"material, got {', '.join(names)}")
        return {**MATERIAL_DEFAULTS, **self.config["materials"][names[0]], "name": names[0]}

    def _water_block_heights(self) -> list:
        """The z of the vertices of each initial water block [m]."""
        waters = {n for n, m in self.config["materials"].items() if m["phase"] == "water"}
        return [shape_vertices(block)[:, 1] for block in self.config["fluid"]
                if block["material"] in waters]

    @property
    def initial_water_level(self) -> float | None:
        """Highest point of the initial water blocks [m]; None for a dry scene."""
        heights = self._water_block_heights()
        return float(max(h.max() for h in heights)) if heights else None

    @property
    def initial_water_depth(self) -> float | None:
        """Height from the lowest to the highest point of the initial water blocks [m]; None
        for a dry scene."""
        heights = self._water_block_heights()
        if not heights:
            return None
        return float(max(h.max() for h in heights) - min(h.min() for h in heights))

    @property
    def domain(self) -> dict:
        return self.config["domain"]

    @property
    def period_x(self) -> float:
        """Period in x [m], 0 when the domain is not periodic."""
        d = self.domain
        return float(d["x_max"] - d["x_min"]) if d.get("periodic_x", False) else 0.0

    @property
    def numerics(self) -> dict:
        return self.config["numerics"]

    @property
    def output(self) -> dict:
        return self.config["output"]


def _dotted(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _describe(error: jsonschema.ValidationError) -> str:
    """One line: where, what value, what is allowed."""
    where = _dotted(error.absolute_path)
    schema = error.schema
    if error.validator == "additionalProperties" and isinstance(schema.get("properties"), dict):
        unknown = sorted(set(error.instance) - set(schema["properties"]))
        allowed = ", ".join(schema["properties"])
        prefix = "" if where == "(top level)" else where + "."
        return f"unknown key '{prefix}{unknown[0]}' (allowed keys: {allowed})"
    if error.validator == "required":
        missing = error.message.split("'")[1]
        prefix = "" if where == "(top level)" else where + "."
        return f"missing key '{prefix}{missing}'"
    if error.validator == "enum":
        allowed = ", ".join(str(v) for v in schema["enum"])
        return f"'{where}' = {error.instance!r} is not allowed (allowed: {allowed})"
    if error.validator == "oneOf":
        options = [next(iter(o["required"])) for o in error.validator_value if "required" in o]
        return f"'{where}' needs exactly one of: {', '.join(options)}"
    bounds = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
    if error.validator in bounds:
        return (f"'{where}' = {error.instance!r} is out of range "
                f"(must be {bounds[error.validator]} {error.validator_value})")
    if error.validator == "type":
        return f"'{where}' = {error.instance!r} has the wrong type (expected {error.validator_value})"
    return f"'{where}': {error.message}"


def _apply_override(config: dict, assignment: str) -> None:
    """Apply one ``dotted.key=value`` override (value parsed as YAML; list items by index)."""
    if "=" not in assignment:
        raise SceneError(f"--set {assignment!r}: expected dotted.key=value")
    key, text = assignment.split("=", 1)
    value = yaml.safe_load(text)
    parts = key.strip().split(".")
    node = config
    for depth, part in enumerate(parts[:-1]):
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise SceneError(f"--set {key}: '{'.'.join(parts[:depth + 1])}' is not an index "
                                 f"of a list of {len(node)} items")
            node = node[int(part)]
        else:
            node = node.setdefault(part, {})
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            raise SceneError(f"--set {key}: '{last}' is not an index of a list of {len(node)} items")
        node[int(last)] = value
    else:
        node[last] = value


def settings_of(path, sections) -> list:
    """``dotted.key=value`` overrides that give another scene the entries of ``sections``
    (dotted paths of mappings, e.g. ``materials.sand``, ``numerics``) of the scene file at
    ``path``, as written there (each value in YAML's flow style, as ``--set`` reads it)."""
    config = yaml.safe_load(Path(path).read_text())
    settings = []
    for section in sections:
        node = config
        for part in section.split("."):
            node = node[part]
        for key, value in node.items():
            text = yaml.safe_dump(value, default_flow_style=True).strip()
            settings.append(f"{section}.{key}={text.removesuffix('...').strip()}")
    return settings


MIN_PARTICLES_ACROSS = 2


def block_thickness(block: dict) -> float:
    """Thickness of a rectangle or polygon [m]: its smaller side, or for a polygon twice its
    area over its perimeter (the width of a long strip, the diameter of a disc)."""
    if "rectangle" in block:
        x0, z0, x1, z1 = block["rectangle"]
        return min(abs(x1 - x0), abs(z1 - z0))
    v = shape_vertices(block)
    following = np.roll(v, -1, axis=0)
    area = 0.5 * abs(np.sum(v[:, 0] * following[:, 1] - following[:, 0] * v[:, 1]))
    return 2.0 * area / np.sum(np.hypot(*(following - v).T))


def _check_resolved(config: dict) -> None:
    """Every fluid block and solid wall block at least MIN_PARTICLES_ACROSS particles thick:
    a coarser dx gives no particle at all or a layer that no kernel gradient resolves."""
    dx = float(config["resolution"]["dx"])
    blocks = [("fluid", i, b) for i, b in enumerate(config["fluid"])]
    blocks += [("walls", i, b) for i, b in enumerate(config["walls"])
               if "rectangle" in b or "polygon" in b]
    for key, i, block in blocks:
        thickness = block_thickness(block)
        if thickness < MIN_PARTICLES_ACROSS * dx * (1.0 - 1e-9):
            raise SceneError(
                f"'{key}.{i}' is {thickness:.4g} m thick: fewer than {MIN_PARTICLES_ACROSS} "
                f"particles across at 'resolution.dx' = {dx:g} m (use dx <= "
                f"{thickness / MIN_PARTICLES_ACROSS:.4g} m)")


def _needs_bed_normals(setting: str, prerequisite: str, prerequisite_met: bool,
                       bed_normals: bool, reason: str) -> None:
    """A material option that reads the held bed's normals (``sph/bed_interface.py``) needs
    ``numerics.bed_continuity: normal``, which computes them, and its own prerequisite."""
    if not (prerequisite_met and bed_normals):
        raise SceneError(f"{setting} needs {prerequisite} and 'numerics.bed_continuity' = "
                         f"'normal' ({reason})")


def _check_consistency(config: dict) -> None:
    _check_resolved(config)
    d = config["domain"]
    for low, high in (("x_min", "x_max"), ("z_min", "z_max")):
        if not d[high] > d[low]:
            raise SceneError(f"'domain.{high}' = {d[high]} must be greater than "
                             f"'domain.{low}' = {d[low]}")
    names = sorted(config["materials"])
    for i, block in enumerate(config["fluid"]):
        if block["material"] not in config["materials"]:
            raise SceneError(f"'fluid.{i}.material' = {block['material']!r} is not a declared "
                             f"material (declared: {', '.join(names)})")
        if block.get("initial_pressure") in RELEASED_FACES and "rectangle" not in block:
            raise SceneError(f"'fluid.{i}.initial_pressure' = {block['initial_pressure']!r} "
                             f"needs a 'rectangle' block (allowed for a polygon: hydrostatic, zero)")
    for name, m in config["materials"].items():
        if m["phase"] == "water" and "viscosity" not in m:
            raise SceneError(f"missing key 'materials.{name}.viscosity' (water needs a "
                             f"kinematic viscosity in m^2/s)")
        material = {**MATERIAL_DEFAULTS, **m}
        if material["skip_resting"] and not material["freeze_unyielded"]:
            raise SceneError(f"'materials.{name}.skip_resting' = true needs "
                             f"'materials.{name}.freeze_unyielded' = true (only frozen "
                             f"particles can rest)")
        if material["surface_transport"] == "bed_load" and not (
                material["freeze_unyielded"] and material["freeze_flow_test"] == "shields"):
            raise SceneError(f"'materials.{name}.surface_transport' = 'bed_load' needs "
                             f"'materials.{name}.freeze_unyielded' = true and "
                             f"'materials.{name}.freeze_flow_test' = 'shields' (it conveys "
                             f"the surface layer that the Shields test releases)")
        bed_normals = config.get("numerics", {}).get("bed_continuity", "full") == "normal"
        bed_load = material["surface_transport"] == "bed_load"
        if material["conveyed_spreading"] > 0:
            _needs_bed_normals(f"'materials.{name}.conveyed_spreading' > 0",
                               f"'materials.{name}.surface_transport' = 'bed_load'", bed_load,
                               bed_normals, "it spreads the conveyed row along the bed that "
                                            "the normals give")
        if material["conveyed_path"] == "bed_tangent":
            _needs_bed_normals(f"'materials.{name}.conveyed_path' = 'bed_tangent'",
                               f"'materials.{name}.surface_transport' = 'bed_load'", bed_load,
                               bed_normals, "it projects the path on the tangent of the held "
                                            "bed's normals")
        if material["conveyed_path"] == "held_bed_tangent" and not bed_load:
            raise SceneError(f"'materials.{name}.conveyed_path' = 'held_bed_tangent' needs "
                             f"'materials.{name}.surface_transport' = 'bed_load' (only the "
                             f"bed-load surface conveys particles)")
        if material["saturation_length"] > 0 and not bed_load:
            raise SceneError(f"'materials.{name}.saturation_length' > 0 needs "
                             f"'materials.{name}.surface_transport' = 'bed_load' (it relaxes "
                             f"the conveyed row's flux)")
        if material["conveyed_velocity"] == "conveying" and not bed_load:
            raise SceneError(f"'materials.{name}.conveyed_velocity' = 'conveying' needs "
                             f"'materials.{name}.surface_transport' = 'bed_load' (only the "
                             f"bed-load surface conveys particles)")
        if material["static_test"] == "bed_contact":
            _needs_bed_normals(f"'materials.{name}.static_test' = 'bed_contact'",
                               f"'materials.{name}.freeze_unyielded' = true",
                               material["freeze_unyielded"], bed_normals,
                               "it reads the held bed's normals")
        if material["density_relaxation_time"] > 0 and material["density_rule"] != "summation":
            raise SceneError(f"'materials.{name}.density_relaxation_time' > 0 needs "
                             f"'materials.{name}.density_rule' = 'summation' (it relaxes the "
                             f"density towards the number density)")
        thresholds = material["concentration_thresholds"]
        if m["phase"] == "sediment" and not thresholds[0] < thresholds[1] < thresholds[2]:
            raise SceneError(f"'materials.{name}.concentration_thresholds' = {thresholds} must "
                             f"increase: c1 < c2 < c3 (the paper: [0.3, 0.6, 0.99])")
        if "pore_water_level" in m and material["yield_pressure"] != "effective":
            raise SceneError(f"'materials.{name}.pore_water_level' needs "
                             f"'materials.{name}.yield_pressure' = 'effective' (it is "
                             f"{material['yield_pressure']!r}, which has no pore pressure)")
    numerics = config.get("numerics", {})
    if numerics.get("wall_roughness", 0.0) > 0.0 and numerics.get("wall_slip",
                                                                  "no_slip") != "no_slip":
        raise SceneError(f"'numerics.wall_roughness' = {numerics['wall_roughness']} needs "
                         f"'numerics.wall_slip' = 'no_slip' (it is {numerics['wall_slip']!r}): "
                         f"the wall function gives a no-slip wall its stress")
    if config["output"]["interval"] > config["output"]["end_time"]:
        raise SceneError("'output.interval' must not exceed 'output.end_time'")
    bed = config["output"].get("bed")
    if bed and "scour_x_range" in bed:
        (lo, hi), (x_lo, x_hi) = bed["scour_x_range"], bed["x_range"]
        if not x_lo <= lo < hi <= x_hi:
            raise SceneError(f"'output.bed.scour_x_range' = {bed['scour_x_range']} must be "
                             f"[x_min, x_max] with x_min < x_max inside 'output.bed.x_range' "
                             f"= {bed['x_range']} [m]")
    if d.get("periodic_x", False):
        # 3 cells of the neighbour search, (2 + skin) h wide: with fewer, a cell would be
        # scanned twice across the periodic seam
        cells = (d["x_max"] - d["x_min"]) / (SEARCH_RADIUS_IN_H * config["resolution"]["dx"]
                                             * config["resolution"]["h_over_dx"])
        if cells < 3:
            raise SceneError("'domain' periodic in x must be at least 3 neighbour-search cells "
                             f"({3 * SEARCH_RADIUS_IN_H:g} h) long")
        spacing = (d["x_max"] - d["x_min"]) / config["resolution"]["dx"]
        if abs(spacing - round(spacing)) > 1e-6:
            raise SceneError("'resolution.dx' must divide the periodic length "
                             "'domain.x_max - domain.x_min' exactly")


def scene_from_dict(config: dict, source: str = "<dict>") -> Scene:
    """Validate a scene dictionary (defaults filled in) and return a Scene."""
    config = copy.deepcopy(config)
    validator = jsonschema.Draft202012Validator(SCENE_SCHEMA)
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.absolute_path), e.path))
    if errors:
        raise SceneError(f"scene {source}: {_describe(errors[0])}")
    config.setdefault("description", "")
    config.setdefault("gravity", [0.0, -9.81])
    config["resolution"].setdefault("h_over_dx", 1.5)
    config["domain"].setdefault("periodic_x", False)
    config.setdefault("walls", [])
    config["numerics"] = {**NUMERICS_DEFAULTS, **config.get("numerics", {})}
    config["output"].setdefault("log_every", 50)
    try:
        _check_consistency(config)
    except SceneError as error:
        raise SceneError(f"scene {source}: {error}") from None
    if not math.isfinite(float(config["resolution"]["dx"])):
        raise SceneError(f"scene {source}: 'resolution.dx' must be finite")
    return Scene(name=config["name"], config=config)


def load_scene(path, overrides=()) -> Scene:
    """Read a scene YAML file, apply ``dotted.key=value`` overrides and validate it."""
    path = Path(path)
    if not path.is_file():
        raise SceneError(f"scene file {path} does not exist")
    try:
        config = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise SceneError(f"scene {path}: not valid YAML ({str(error).splitlines()[0]})") from None
    if not isinstance(config, dict):
        raise SceneError(f"scene {path}: expected a mapping of keys at the top level")
    for assignment in overrides:
        try:
            _apply_override(config, assignment)
        except SceneError as error:
            raise SceneError(f"scene {path}: {error}") from None
    return scene_from_dict(config, source=str(path))
