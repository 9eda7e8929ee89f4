"""Checkpoints of a running simulation: the whole solver state, written atomically.

A checkpoint pickles everything a run needs to continue (the particle state, the model with
its neighbour list and component counters, the time-loop position and the records gathered so
far), so that a resumed run takes exactly the steps an uninterrupted one takes. Files are
``checkpoint_SSSSSSSSS.pkl`` (S the step) in the checkpoint directory, written to a temporary
name, flushed and renamed, so a run killed while writing never leaves a half checkpoint; the
newest ``KEEP`` are kept.

A checkpoint records the scene it belongs to and the code that wrote it
(``provenance.code_version``), and refuses to resume another scene or under other code: a
pickle holds objects of the code that made it, and only the same code takes the same steps.
Code counts as the same when the hash of the package sources is (not the git revision: a
commit that leaves the package alone changes nothing, an uncommitted edit does, and an
installed copy has no git). A checkpoint that records no code version (from before they
recorded one) is refused too. So that the check comes before any object of the other code is
unpickled, a file holds two pickles: a header of plain values (``code_version``,
``scene_config``), then the payload.

The checkpoint directory is not an output of the pipeline's rules (Snakemake deletes the
outputs of a failed job): the run_sph rule keeps them in ``results/checkpoints/``.
"""
import os
import pickle
from pathlib import Path

from .provenance import code_version, describe_code_version

KEEP = 2
PATTERN = "checkpoint_*.pkl"


class CheckpointError(RuntimeError):
    """A checkpoint cannot be used (another scene, other code, unreadable file)."""


def write_checkpoint(directory, step: int, payload: dict) -> Path:
    """Write payload (with its ``scene_config``) as the checkpoint of step, after a header
    with this process's ``code_version``."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    final = directory / f"checkpoint_{step:09d}.pkl"
    temporary = final.with_suffix(".pkl.tmp")
    with open(temporary, "wb") as f:
        header = {"code_version": code_version(), "scene_config": payload["scene_config"]}
        pickle.dump(header, f, protocol=pickle.HIGHEST_PROTOCOL)
        pickle.dump(payload, f, protocol=pickle.HIGHEST_PROTOCOL)
        f.flush()
        os.fsync(f.fileno())
    os.replace(temporary, final)
    for old in sorted(directory.glob(PATTERN))[:-KEEP]:
        old.unlink()
    return final


def newest_checkpoint(directory) -> Path | None:
    found = sorted(Path(directory).glob(PATTERN)) if Path(directory).is_dir() else []
    return found[-1] if found else None


def read_checkpoint(path, scene_config: dict) -> dict:
    """The payload of checkpoint path; CheckpointError (one line) if it cannot be read, was
    written by other code (another source hash) or belongs to another scene_config."""
    try:
        f = open(path, "rb")
    except OSError as error:
        raise _unreadable(path, error) from None
    with f:
        _check(path, _unpickled(f, path), scene_config)
        return _unpickled(f, path)


def inspect_checkpoint(path) -> dict:
    """The payload of checkpoint path without the code and scene checks: for reading what a
    run held (a benchmark's state), never to resume a run. CheckpointError (one line) if it
    cannot be read."""
    try:
        f = open(path, "rb")
    except OSError as error:
        raise _unreadable(path, error) from None
    with f:
        _unpickled(f, path)          # the header
        return _unpickled(f, path)


def _unreadable(path, error) -> CheckpointError:
    return CheckpointError(f"checkpoint {path} cannot be read ({error})")


def _unpickled(f, path):
    try:
        return pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError,
            TypeError) as error:
        raise _unreadable(path, error) from None


def _check(path, header, scene_config: dict) -> None:
    """CheckpointError unless header records this code version and scene_config."""
    saved = header.get("code_version") if isinstance(header, dict) else None
    this = f"this is {describe_code_version(code_version())}"
    if saved is None:
        reason = f"records no code version (from before checkpoints recorded one), {this}"
    elif saved.get("source_sha256") != code_version()["source_sha256"]:
        reason = f"was written by {describe_code_version(saved)}, {this}"
    elif header.get("scene_config") != scene_config:
        reason = (f"belongs to another scene or other settings "
                  f"(scene {header['scene_config'].get('name')!r})")
    else:
        return
    raise CheckpointError(f"checkpoint {path} {reason}; remove it or run without --resume")
