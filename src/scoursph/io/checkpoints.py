"""Checkpoints of a running simulation: the whole solver state, written atomically.

A checkpoint is one pickle of everything a run needs to continue (the particle state, the
model with its neighbour list and component counters, the time-loop position and the records
gathered so far), so that a resumed run takes exactly the steps an uninterrupted one takes.
Files are ``checkpoint_SSSSSSSSS.pkl`` (S the step) in the checkpoint directory, written to a
temporary name, flushed and renamed, so a run killed while writing never leaves a half
checkpoint; the newest ``KEEP`` are kept. A checkpoint records the scene it belongs to and
refuses to resume another.

The checkpoint directory is not an output of the pipeline's rules (Snakemake deletes the
outputs of a failed job): the run_sph rule keeps them in ``results/checkpoints/``.
"""
import os
import pickle
from pathlib import Path

KEEP = 2
PATTERN = "checkpoint_*.pkl"


class CheckpointError(RuntimeError):
    """A checkpoint cannot be used (another scene, unreadable file)."""


def write_checkpoint(directory, step: int, payload: dict) -> Path:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    final = directory / f"checkpoint_{step:09d}.pkl"
    temporary = final.with_suffix(".pkl.tmp")
    with open(temporary, "wb") as f:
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
    try:
        with open(path, "rb") as f:
            payload = pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError) as error:
        raise CheckpointError(f"checkpoint {path} cannot be read ({error})") from None
    if payload.get("scene_config") != scene_config:
        raise CheckpointError(f"checkpoint {path} belongs to another scene or other settings "
                              f"(scene {payload.get('scene_config', {}).get('name')!r}); "
                              f"remove it or run without --resume")
    return payload
