"""What the paper steps share: their command line and the provenance every output carries.

Every step of the paper's pipeline (Figs. 2-13, Table 2 and the diagnostics before them) is

    python -m scoursph.steps.<rule> --in NAME=PATH ... --out NAME=PATH ... --params JSON

with ``run(inputs, outputs, params)`` doing the work: inputs and outputs map names to paths
(an input may be several paths separated by spaces), params is the rule's slice of config.

Provenance (scene, config, package version, git revision) travels with the data: particle and
record files carry the scene YAML of their run in their attributes; NetCDF files in their
attributes; CSV files in a first comment line ``# provenance: {json}``; JSON files under the
key "provenance"; figures in their PNG text chunks and PDF keywords.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import h5py
import xarray as xr

from .. import __version__
from ..io.provenance import git_revision

PROVENANCE_KEYS = ("scene", "config", "package_version", "git_revision", "run_git_revision")


def _decoded(value) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


def source_provenance(path) -> dict:
    """The provenance a file carries (see the module docstring); {} if it carries none."""
    path = Path(path)
    if path.is_dir():
        path = path / "particles.h5"
    if not path.is_file():
        return {}
    if path.suffix == ".h5":
        with h5py.File(path, "r") as f:
            attrs = {k: _decoded(v) for k, v in f.attrs.items()}
        return {"scene": attrs.get("scene", ""), "run_git_revision": attrs.get("git_revision", "")}
    if path.suffix == ".nc":
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            return {k: _decoded(ds.attrs[k]) for k in PROVENANCE_KEYS if k in ds.attrs}
    if path.suffix == ".json":
        return json.loads(path.read_text()).get("provenance", {})
    if path.suffix == ".csv":
        first = path.open().readline()
        if first.startswith("# provenance: "):
            return json.loads(first[len("# provenance: "):])
    return {}


def provenance(params: dict, sources=()) -> dict:
    """Scene(s) of the source runs, this step's config slice, package version, git revision."""
    scenes, runs = [], []
    for source in sources:
        found = source_provenance(source)
        for text, bucket in ((found.get("scene", ""), scenes),
                             (found.get("run_git_revision", ""), runs)):
            for part in filter(None, text.split("\n---\n")):
                if part not in bucket:
                    bucket.append(part)
    return {"scene": "\n---\n".join(scenes), "config": json.dumps(params, sort_keys=True),
            "package_version": __version__, "git_revision": git_revision(),
            "run_git_revision": " ".join(runs)}


def write_csv(frame, path, prov: dict, index: bool = True) -> None:
    """A CSV file whose first line is '# provenance: {json}' (pandas: read_csv(comment='#'))."""
    with open(path, "w") as f:
        f.write(f"# provenance: {json.dumps(prov)}\n")
        frame.to_csv(f, index=index)


def write_json(data: dict, path, prov: dict) -> None:
    Path(path).write_text(json.dumps({**data, "provenance": prov}, indent=1, default=float))


def write_netcdf(ds: xr.Dataset, path, prov: dict) -> None:
    """NetCDF-4 (h5netcdf) with the provenance in the global attributes, floats as float32."""
    ds = ds.assign_attrs({k: v for k, v in ds.attrs.items() if v is not None} | prov)
    encoding = {name: {"dtype": "float32"} for name, var in ds.data_vars.items()
                if var.dtype.kind == "f"}
    ds.to_netcdf(path, engine="h5netcdf", encoding=encoding)


def read_netcdf(path) -> xr.Dataset:
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def split_paths(value: str) -> list[str]:
    return value.split()


def case_rows(paths, meta: dict, scene: str, drop=("overrides",)) -> list[dict]:
    """One row per study-case JSON (run_study_case, benchmarks/pysph_front.py): the scene,
    the case (the file's stem), its meta from the study's config and its results, without
    the provenance and the keys ``drop``."""
    rows = []
    for path in paths:
        case = Path(path).stem
        result = json.loads(Path(path).read_text())
        rows.append({"scene": scene, "case": case, **meta.get(case, {}),
                     **{k: v for k, v in result.items() if k not in ("provenance", *drop)}})
    return rows


def _pairs(items) -> dict:
    out = {}
    for item in items:
        if "=" not in item:
            raise SystemExit(f"expected NAME=PATH, got {item!r}")
        name, path = item.split("=", 1)
        out[name] = path
    return out


def main(run, argv=None, description: str = "") -> int:
    """Parse --in/--out NAME=PATH and --params JSON, then call run(inputs, outputs, params)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--in", dest="inputs", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("--out", dest="outputs", action="append", default=[],
                        metavar="NAME=PATH")
    parser.add_argument("--params", default="{}", help="the rule's config slice as JSON")
    args = parser.parse_args(argv)
    outputs = _pairs(args.outputs)
    for path in outputs.values():
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    run(_pairs(args.inputs), outputs, json.loads(args.params))
    return 0
