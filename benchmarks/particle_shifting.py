"""Particle shifting on a flow with a known answer: the dam break, with and without.

    python benchmarks/particle_shifting.py [--coefficients 0 4] [--velocity taylor none]
        [--realisations 1] [--out results/verification/particle_shifting]

Runs config/scenes/dam_break.yaml (a/dx = 40, to t = 0.24 s, as the default suite's test) once
per shifting coefficient A (``numerics.particle_shifting``; 0 is the paper's scheme) and, for
A > 0, per velocity rule (``numerics.shifting_velocity``), and measures the surge front against the independent interFoam front (slip walls, a/40, RMS over
T = 0.5-2.5; the default suite's bound is 3 %), against Martin & Moyce (1952) and Koshizuka &
Oka (1996) (RMS and largest error over T <= 2.5) and the residual height against Martin &
Moyce for tau <= 1.5. With ``--realisations N`` each case runs N times, the k-th with the
sound speed's velocity scale times 1 + k 1e-9: a change at round-off level that gives the
case another realisation, so that a difference between cases can be told from round-off.
Writes OUT.csv (one row per run), OUT_summary.csv (median, smallest and largest value of
each measure over a case's realisations) and OUT.png (the fronts).
"""
import argparse
import itertools
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.post.surge import dam_break_series, relative_errors
from scoursph.run import run_scene
from scoursph.scene import load_scene

REPO = Path(__file__).resolve().parents[1]
REFERENCE = REPO / "data/reference"
SCENE = REPO / "config/scenes/dam_break.yaml"
COLUMN_WIDTH = 0.1   # a [m], config/scenes/dam_break.yaml


def reference(name: str) -> pd.DataFrame:
    return pd.read_csv(REFERENCE / name, comment="#")


def rms_and_max(errors) -> tuple[float, float]:
    return float(np.sqrt(np.mean(errors ** 2))), float(np.abs(errors).max())


def measure(series: pd.DataFrame) -> dict:
    row = {}
    foam = reference("interfoam_dam_break_front.csv")
    foam = foam[(foam["T"] >= 0.5) & (foam["T"] <= 2.5)]
    row["interfoam_rms"], row["interfoam_max"] = rms_and_max(
        relative_errors(series["T"], series["Z"], foam["T"], foam["Z_slip_a40"]))
    for key, name in (("martin_moyce", "martin_moyce_1952_surge_front_table2.csv"),
                      ("koshizuka_oka", "koshizuka_oka_1996_surge_front.csv")):
        data = reference(name)
        data = data[(data["T"] > 0) & (data["T"] <= 2.5)]
        row[f"{key}_rms"], row[f"{key}_max"] = rms_and_max(
            relative_errors(series["T"], series["Z"], data["T"], data["Z"]))
    height = reference("martin_moyce_1952_residual_height_table6.csv")
    height = height[height["tau"] <= 1.5]
    row["residual_height_max"] = float(np.abs(relative_errors(
        series["tau"], series["H"], height["tau"], height["H"])).max())
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--coefficients", type=float, nargs="+", default=[0.0, 4.0])
    parser.add_argument("--velocity", nargs="+", default=["taylor", "none"],
                        choices=["taylor", "none"])
    parser.add_argument("--realisations", type=int, default=1)
    parser.add_argument("--out", default=str(REPO / "results/verification/particle_shifting"))
    args = parser.parse_args()
    out = Path(args.out)
    rows, fronts = [], {}
    scale = load_scene(SCENE, []).config["sound_speed"]["velocity_scale"]   # [m/s]
    cases = [(a, v) for a in args.coefficients for v in (args.velocity if a > 0 else ["-"])]
    for (a, velocity), k in itertools.product(cases, range(args.realisations)):
        label = f"A{a:g}" if a == 0 else f"A{a:g}_{velocity}"
        run = out.parent / "particle_shifting_runs" / f"dam_break_{label}_r{k}"
        overrides = ["output.end_time=0.24", "output.interval=0.005",
                     f"numerics.particle_shifting={a}",
                     f"sound_speed.velocity_scale={scale * (1.0 + k * 1e-9)!r}"]
        if a > 0:
            overrides.append(f"numerics.shifting_velocity={velocity}")
        scene = load_scene(SCENE, overrides)
        summary = run_scene(scene, run, progress=False)
        series = dam_break_series(run, COLUMN_WIDTH)
        if k == 0:
            fronts[label] = series
        rows.append({"coefficient_A": a, "shifting_velocity": velocity, "realisation": k,
                     "status": summary.status, **measure(series)})
    table = pd.DataFrame(rows)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out.with_suffix(".csv"), index=False)
    measures = [c for c in table.columns if c.endswith(("_rms", "_max"))]
    spread = table.groupby(["coefficient_A", "shifting_velocity"])[measures].agg(
        ["median", "min", "max"])
    spread.to_csv(out.with_name(out.name + "_summary.csv"))
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, series in fronts.items():
        ax.plot(series["T"], series["Z"], label=f"scoursph, shifting {label}")
    foam = reference("interfoam_dam_break_front.csv")
    ax.plot(foam["T"], foam["Z_slip_a40"], "k--", label="interFoam, slip walls, a/40")
    data = reference("martin_moyce_1952_surge_front_table2.csv")
    ax.plot(data["T"], data["Z"], "ko", ms=3, label="Martin & Moyce (1952)")
    ax.set(xlabel="T = t (2g/a)^1/2 [-]", ylabel="Z = front / a [-]", xlim=(0, 2.6))
    ax.legend(fontsize=8)
    ax.set_title("Dam break with and without particle shifting (benchmarks/particle_shifting.py)",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(out.with_suffix(".png"), dpi=120)
    print(table.to_string(index=False))
    print(spread.T.to_string())


if __name__ == "__main__":
    main()
