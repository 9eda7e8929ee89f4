"""Accuracy of a dam-break run: its surge front and residual height against the references.

Three references for the front Z(T) (``post.surge`` for T, Z, tau, H), in data/reference/:
- interFoam (OpenFOAM VOF, the same geometry, slip walls, a/40): an independent numerical
  solution, so the gap to it is the solver's own error. Compared over T 0.5-2.5 (before 0.5
  the front moves less than 0.2 a and a relative error says little);
- Martin & Moyce (1952) and Koshizuka & Oka (1996), measured, over 0 < T <= 2.5. Both run
  behind every computed front (interFoam's too, by 14 % / 12 % RMS): the gap to them includes
  the experiments' release, not only the solver.
The residual height H(tau) is compared with Martin & Moyce up to tau = 1.5.
"""
from pathlib import Path

import numpy as np
import pandas as pd

from .surge import relative_errors

INTERFOAM = ("interfoam_dam_break_front.csv", "Z_slip_a40", 0.5, 2.5)
EXPERIMENTS = {"martin_moyce": "martin_moyce_1952_surge_front_table2.csv",
               "koshizuka_oka": "koshizuka_oka_1996_surge_front.csv"}
RESIDUAL_HEIGHT = ("martin_moyce_1952_residual_height_table6.csv", 1.5)
T_MAX = 2.5


def _reference(reference_dir, name) -> pd.DataFrame:
    return pd.read_csv(Path(reference_dir) / name, comment="#")


def _rms(errors) -> float:
    errors = np.asarray(errors, dtype=float)
    return float(np.sqrt(np.mean(errors**2))) if errors.size else float("nan")


def front_and_height_errors(series: pd.DataFrame, reference_dir,
                            experiments_from_T: float = 0.0) -> dict:
    """RMS relative front errors [-] against interFoam (front_rms_interfoam) and each
    experiment (front_rms_martin_moyce, front_rms_koshizuka_oka), and the largest relative
    residual-height error against Martin & Moyce (height_max_error). NaN where the run does
    not reach the comparison's range (a run that failed early). The experiments are compared
    over experiments_from_T < T <= 2.5."""
    t_reached = float(series["T"].max()) if len(series) else 0.0
    out = {}
    name, column, t_from, t_to = INTERFOAM
    foam = _reference(reference_dir, name)
    foam = foam[(foam["T"] >= t_from) & (foam["T"] <= min(t_to, t_reached))]
    out["front_rms_interfoam"] = (_rms(relative_errors(series["T"], series["Z"], foam["T"],
                                                       foam[column]))
                                  if t_reached >= t_to - 1e-6 else float("nan"))
    for key, name in EXPERIMENTS.items():
        data = _reference(reference_dir, name)
        data = data[(data["T"] > experiments_from_T) & (data["T"] <= T_MAX)]
        out[f"front_rms_{key}"] = (_rms(relative_errors(series["T"], series["Z"], data["T"],
                                                        data["Z"]))
                                   if t_reached >= T_MAX - 1e-6 else float("nan"))
    name, tau_max = RESIDUAL_HEIGHT
    data = _reference(reference_dir, name)
    data = data[(data["tau"] > 0) & (data["tau"] <= tau_max)]
    reached = float(series["tau"].max()) if len(series) else 0.0
    out["height_max_error"] = (float(np.abs(relative_errors(series["tau"], series["H"],
                                                            data["tau"], data["H"])).max())
                               if reached >= tau_max - 1e-6 else float("nan"))
    return out
