"""Particle snapshots in HDF5 (one group per output time) with an XDMF index for ParaView.

Layout of ``particles.h5`` (documented in docs/output-format.md):
    /                 attrs: scene (YAML), config (JSON), package_version, git_revision,
                      source_sha256, solver_options (JSON), wall_time_s, status
    /snapshots/NNNNNN attrs: time [s], step; datasets position (n, 2) [m], velocity (n, 2)
                      [m/s], rho [kg/m^3], p [Pa], mass [kg], phase, kind, pid, and with a
                      turbulence model k [m^2/s^2], eps [m^2/s^3]; and the state arrays
                      the scene names in output.fields (EXTRA_UNITS, e.g. nu, strain_rate)
The file is written as ``particles.h5.partial`` and renamed when the run completes, so a
killed, interrupted or failed run never leaves a file that looks finished (its status
attribute says ``interrupted`` or ``unstable``).
"""
import json
from pathlib import Path

import h5py
import numpy as np
import xarray as xr

FLOAT_UNITS = {"rho": "kg/m^3", "p": "Pa", "mass": "kg"}
TURBULENCE_UNITS = {"k": "m^2/s^2", "eps": "m^2/s^3"}
CODES = ("phase", "kind", "pid")
# state arrays a scene may add to its snapshots (output.fields), with their units
EXTRA_UNITS = {"nu": "m^2/s", "strain_rate": "1/s", "conc": "-", "frozen": "-",
               "dudx": "1/s", "dudz": "1/s", "dwdx": "1/s", "dwdz": "1/s", "wall_y": "m",
               "ax": "m/s^2", "az": "m/s^2"}


class SnapshotWriter:
    """Append snapshots during a run; ``finish`` writes the XDMF index and renames."""

    def __init__(self, run_dir: Path, attrs: dict, turbulence: bool = False,
                 resume_at: float | None = None, extra=()):
        """A new ``particles.h5.partial``; or, with ``resume_at`` [s], the existing one with
        the snapshots after that time dropped (a run resumed from its checkpoint there).
        ``extra``: names of EXTRA_UNITS written in every snapshot besides the standard ones."""
        self.final_path = Path(run_dir) / "particles.h5"
        self.partial_path = Path(run_dir) / "particles.h5.partial"
        self.turbulence = turbulence
        self.extra = tuple(extra)
        self.index = []  # (name, time, count)
        if resume_at is not None and self.partial_path.exists():
            self.file = h5py.File(self.partial_path, "a")
            self.group = self.file["snapshots"]
            for name in sorted(self.group):
                g = self.group[name]
                if g.attrs["time"] > resume_at + 1e-12:
                    del self.group[name]
                else:
                    self.index.append((name, float(g.attrs["time"]), g["position"].shape[0]))
        else:
            self.final_path.unlink(missing_ok=True)
            self.file = h5py.File(self.partial_path, "w")
            self.group = self.file.create_group("snapshots")
        for key, value in attrs.items():
            self.file.attrs[key] = value
        self.file.attrs["status"] = "running"

    def write(self, time: float, step: int, columns: dict) -> None:
        """columns: x, z, u, w, rho, p, mass, phase, kind, pid for the live particles."""
        name = f"{len(self.index):06d}"
        g = self.group.create_group(name)
        g.attrs["time"] = time
        g.attrs["step"] = step
        position = g.create_dataset("position", data=np.column_stack([columns["x"], columns["z"]]))
        position.attrs["units"] = "m"
        velocity = g.create_dataset("velocity", data=np.column_stack([columns["u"], columns["w"]]))
        velocity.attrs["units"] = "m/s"
        for key, units in FLOAT_UNITS.items():
            g.create_dataset(key, data=columns[key]).attrs["units"] = units
        for key in CODES:
            g.create_dataset(key, data=columns[key])
        if self.turbulence:
            for key, units in TURBULENCE_UNITS.items():
                g.create_dataset(key, data=columns[key]).attrs["units"] = units
        for key in self.extra:
            g.create_dataset(key, data=columns[key]).attrs["units"] = EXTRA_UNITS[key]
        self.index.append((name, time, len(columns["x"])))
        self.file.flush()

    def finish(self, status: str, extra_attrs: dict) -> Path:
        for key, value in extra_attrs.items():
            self.file.attrs[key] = value
        self.file.attrs["status"] = status
        self.file.close()
        if status != "complete":
            return self.partial_path
        self.partial_path.replace(self.final_path)
        write_xdmf(self.final_path, self.index)
        return self.final_path


def write_xdmf(h5_path: Path, index) -> Path:
    """A temporal XDMF collection so that ParaView opens the HDF5 snapshots directly."""
    name = h5_path.name
    grids = []
    for group, time, count in index:
        def item(dataset, dims, number="Float", precision=8):
            return (f'<DataItem Dimensions="{dims}" NumberType="{number}" Precision="{precision}" '
                    f'Format="HDF">{name}:/snapshots/{group}/{dataset}</DataItem>')
        attributes = "".join(
            f'<Attribute Name="{key}" AttributeType="Scalar" Center="Node">'
            f'{item(key, count)}</Attribute>' for key in FLOAT_UNITS)
        attributes += "".join(
            f'<Attribute Name="{key}" AttributeType="Scalar" Center="Node">'
            f'{item(key, count, "Int", 1)}</Attribute>' for key in ("phase", "kind"))
        grids.append(
            f'<Grid Name="t{group}" GridType="Uniform"><Time Value="{time:.9g}"/>'
            f'<Topology TopologyType="Polyvertex" NumberOfElements="{count}"/>'
            f'<Geometry GeometryType="XY">{item("position", f"{count} 2")}</Geometry>'
            f'<Attribute Name="velocity" AttributeType="Vector" Center="Node">'
            f'{item("velocity", f"{count} 2")}</Attribute>{attributes}</Grid>')
    text = ('<?xml version="1.0" ?>\n<Xdmf Version="3.0"><Domain>'
            '<Grid Name="particles" GridType="Collection" CollectionType="Temporal">'
            + "\n".join(grids) + "</Grid></Domain></Xdmf>\n")
    path = h5_path.with_suffix(".xdmf")
    path.write_text(text)
    return path


def _particles_path(run) -> Path:
    path = Path(run)
    return path / "particles.h5" if path.is_dir() else path


def snapshot_times(run) -> np.ndarray:
    """Output times [s] of a run directory (or particles.h5 path)."""
    with h5py.File(_particles_path(run), "r") as f:
        return np.array([f["snapshots"][k].attrs["time"] for k in sorted(f["snapshots"])])


def run_attributes(run) -> dict:
    with h5py.File(_particles_path(run), "r") as f:
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}


def read_snapshot(run, index: int = -1) -> xr.Dataset:
    """One snapshot as an xarray Dataset with dimension ``particle``.

    Variables x, z [m], u, w [m/s], rho, p, mass, phase, kind, pid (k, eps and the
    output.fields of the scene where written); attrs time [s], step,
    scene name, h [m], dx [m], source run.
    """
    path = _particles_path(run)
    with h5py.File(path, "r") as f:
        names = sorted(f["snapshots"])
        g = f["snapshots"][names[index]]
        position = g["position"][...]
        velocity = g["velocity"][...]
        data = {"x": position[:, 0], "z": position[:, 1],
                "u": velocity[:, 0], "w": velocity[:, 1]}
        data.update({key: g[key][...] for key in (*FLOAT_UNITS, *CODES, *TURBULENCE_UNITS,
                                                   *EXTRA_UNITS) if key in g})
        config = json.loads(f.attrs["config"])
        time, step = float(g.attrs["time"]), int(g.attrs["step"])
    units = {"x": "m", "z": "m", "u": "m/s", "w": "m/s", **FLOAT_UNITS, **TURBULENCE_UNITS,
             **EXTRA_UNITS}
    ds = xr.Dataset({k: ("particle", v, {"units": units[k]} if k in units else {})
                     for k, v in data.items()})
    dx = float(config["resolution"]["dx"])
    ds.attrs.update(time=time, step=step, scene=config["name"], dx=dx,
                    h=dx * float(config["resolution"]["h_over_dx"]), source_run=str(path.parent))
    return ds


def snapshot_count(run) -> int:
    with h5py.File(_particles_path(run), "r") as f:
        return len(f["snapshots"])
