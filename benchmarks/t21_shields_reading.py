"""What the Shields surface test reads on T21's bed: the solver's own flow stress on the bed
surface, by reach, at the states that a run's checkpoints hold.

    python benchmarks/t21_shields_reading.py CHECKPOINT [CHECKPOINT ...] [--out OUT]

Each checkpoint (written by this code: ``io.checkpoints`` refuses another version) is read
back, its rates are evaluated once (``Model.evaluate``, which runs the freezing rule), and the
granular component's ``flow_stress`` is taken for the sediment particles of the surface layer
that have water neighbours: the kernel mean over those water neighbours of rho_w u*^2 of the
bed's log-law wall function (``rheology.held_by_water_stress``). Per reach of x from the sill
face: the number of such particles, the median and largest stress [Pa], and how many exceed
the critical Shields stress tau_c (the particles that the test lets move). Writes OUT.csv and
prints the table.
"""
import argparse
import pickle
from pathlib import Path

import numpy as np
import pandas as pd

from scoursph.io.checkpoints import CheckpointError, read_checkpoint
from scoursph.sph.granular import GranularPhase
from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT

REACHES = [(0.0, 0.05), (0.05, 0.1), (0.1, 0.2), (0.2, 0.3), (0.3, 0.5), (0.5, 0.7), (0.7, 0.9),
           (0.9, 1.1)]                                     # [m] from the sill face


def scene_config_of(path: Path) -> dict:
    with open(path, "rb") as f:
        return pickle.load(f)["scene_config"]


def reading(path: Path) -> pd.DataFrame:
    try:
        payload = read_checkpoint(path, scene_config_of(path))
    except CheckpointError as error:
        raise SystemExit(str(error)) from None
    model, state = payload["model"], payload["state"]
    model.evaluate(state)
    granular = next(c for c in model.components if isinstance(c, GranularPhase))
    n = state.n
    stress = granular.flow_stress[:n]
    surface = ((state.phase[:n] == PHASE_SEDIMENT) & (state.kind[:n] == KIND_FLUID)
               & (stress > 0.0))
    x = state.x[:n]
    rows = []
    for start, end in REACHES:
        here = stress[surface & (x >= start) & (x < end)]
        rows.append({"time_s": payload["t"], "dx_m": payload["scene_config"]["resolution"]["dx"],
                     "x_from_m": start, "x_to_m": end, "particles": here.size,
                     "median_Pa": np.median(here) if here.size else np.nan,
                     "max_Pa": here.max() if here.size else np.nan,
                     "critical_Pa": granular.critical_stress,
                     "above_critical": int((here > granular.critical_stress).sum())})
    return pd.DataFrame(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoints", type=Path, nargs="+")
    parser.add_argument("--out", type=Path,
                        default=Path("results/verification/t21_shields_reading.csv"))
    args = parser.parse_args()
    table = pd.concat([reading(path) for path in args.checkpoints])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out, index=False, float_format="%.4g")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
