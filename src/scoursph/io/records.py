"""``records.h5``: what a run records while it runs, so that post-processing never needs
every particle at every step (issue 14).

Layout (written as ``records.h5.partial``, renamed when the run completes):
    /           attrs: the run's provenance (scene, config, package version, git revision),
                status
    /bed        time (nt,) [s], x (nx,) [m], z_b (nt, nx) [m]: the bed surface, where the
                sediment fraction crosses 0.5 (``post.bed``); attrs z_ref, x_origin [m]
    /scour      time (nt,) [s] and max_depth (z_s), x_max_depth (x_s, from x_origin),
                length (l_s) [m], volume [m^3/m] of the scour hole (NaN where there is none),
                taken over the part of the bed record within attrs scour_x_range [m]
    /probes     time (np,) [s], x, z (nprobe,) [m], u, w [m/s], k [m^2/s^2] (np, nprobe)
"""
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import xarray as xr

SCOUR_COLUMNS = ("max_depth", "x_max_depth", "length", "volume")
PROBE_FIELDS = {"u": "m/s", "w": "m/s", "k": "m^2/s^2"}


class RunRecords:
    """Bed profiles, scour metrics and probe samples gathered in memory during a run (small:
    kilobytes per record); pickled with the checkpoints, written at the end and at each
    checkpoint."""

    def __init__(self, bed_x=None, z_ref: float = 0.0, x_origin: float = 0.0,
                 probe_x=None, probe_z=None, scour_x_range=None):
        self.bed_x = np.zeros(0) if bed_x is None else np.asarray(bed_x, dtype=float)
        # the part of the bed profile in which the scour metrics are taken [m]
        self.scour_x_range = ((float(self.bed_x.min()), float(self.bed_x.max()))
                              if scour_x_range is None and self.bed_x.size
                              else tuple(float(v) for v in (scour_x_range or (0.0, 0.0))))
        self.z_ref, self.x_origin = float(z_ref), float(x_origin)
        self.bed_times, self.bed_profiles, self.scour_rows = [], [], []
        self.probe_x = np.zeros(0) if probe_x is None else np.asarray(probe_x, dtype=float)
        self.probe_z = np.zeros(0) if probe_z is None else np.asarray(probe_z, dtype=float)
        self.probe_times = []
        self.probe_samples = {name: [] for name in PROBE_FIELDS}

    def add_bed(self, time: float, z_b: np.ndarray, metrics: dict) -> None:
        self.bed_times.append(time)
        self.bed_profiles.append(np.asarray(z_b, dtype=float))
        self.scour_rows.append([metrics[c] for c in SCOUR_COLUMNS])

    def add_probes(self, time: float, samples: dict) -> None:
        self.probe_times.append(time)
        for name in PROBE_FIELDS:
            self.probe_samples[name].append(np.asarray(samples[name], dtype=float))

    @property
    def latest_scour_depth(self) -> float:
        """z_s [m] of the last bed record (NaN before the first or without a hole)."""
        return self.scour_rows[-1][0] if self.scour_rows else float("nan")

    def write(self, path, attrs: dict, status: str) -> Path:
        """Write everything gathered so far to ``path`` (replacing it)."""
        path = Path(path)
        temporary = path.with_name(path.name + ".tmp")
        nb, nprobe = self.bed_x.size, self.probe_x.size
        with h5py.File(temporary, "w") as f:
            for key, value in attrs.items():
                f.attrs[key] = value
            f.attrs["status"] = status
            bed = f.create_group("bed")
            bed.attrs.update(z_ref=self.z_ref, x_origin=self.x_origin, units="m")
            bed.create_dataset("time", data=np.asarray(self.bed_times, dtype=float))
            bed.create_dataset("x", data=self.bed_x)
            bed.create_dataset("z_b", data=np.asarray(self.bed_profiles, dtype=float)
                               .reshape(len(self.bed_times), nb))
            scour = f.create_group("scour")
            scour.attrs.update(scour_x_range=self.scour_x_range, units="m")
            scour.create_dataset("time", data=np.asarray(self.bed_times, dtype=float))
            rows = np.asarray(self.scour_rows, dtype=float).reshape(len(self.scour_rows),
                                                                    len(SCOUR_COLUMNS))
            for k, name in enumerate(SCOUR_COLUMNS):
                scour.create_dataset(name, data=rows[:, k])
            probes = f.create_group("probes")
            probes.create_dataset("time", data=np.asarray(self.probe_times, dtype=float))
            probes.create_dataset("x", data=self.probe_x)
            probes.create_dataset("z", data=self.probe_z)
            for name, units in PROBE_FIELDS.items():
                data = np.asarray(self.probe_samples[name], dtype=float).reshape(
                    len(self.probe_times), nprobe)
                probes.create_dataset(name, data=data).attrs["units"] = units
        temporary.replace(path)
        return path


def _records_path(run) -> Path:
    path = Path(run)
    if path.is_dir():
        final = path / "records.h5"
        return final if final.exists() else path / "records.h5.partial"
    return path


def read_bed_record(run) -> xr.DataArray:
    """z_b(time, x) [m] of a run directory (attrs z_ref, x_origin [m])."""
    with h5py.File(_records_path(run), "r") as f:
        g = f["bed"]
        return xr.DataArray(g["z_b"][...], dims=("time", "x"),
                            coords={"time": ("time", g["time"][...], {"units": "s"}),
                                    "x": ("x", g["x"][...], {"units": "m"})},
                            name="z_b", attrs={"units": "m", "long_name": "bed elevation",
                                               "z_ref": float(g.attrs["z_ref"]),
                                               "x_origin": float(g.attrs["x_origin"])})


def read_scour_record(run) -> pd.DataFrame:
    """z_s (max_depth), x_s (x_max_depth), l_s (length) [m] and volume [m^3/m] against t [s]."""
    with h5py.File(_records_path(run), "r") as f:
        g = f["scour"]
        return pd.DataFrame({name: g[name][...] for name in SCOUR_COLUMNS},
                            index=pd.Index(g["time"][...], name="time"))


def read_probes(run) -> xr.Dataset:
    """u, w [m/s] and k [m^2/s^2] at the probes, dims (time, probe), coords x, z [m]."""
    with h5py.File(_records_path(run), "r") as f:
        g = f["probes"]
        coords = {"time": ("time", g["time"][...], {"units": "s"}),
                  "x": ("probe", g["x"][...], {"units": "m"}),
                  "z": ("probe", g["z"][...], {"units": "m"})}
        return xr.Dataset({name: (("time", "probe"), g[name][...], {"units": units})
                           for name, units in PROBE_FIELDS.items()}, coords=coords)
