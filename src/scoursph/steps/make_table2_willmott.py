"""Rule make_table2_willmott: Table 2, the Willmott index (Eq. 7) of the T21 run, with the
paper's values beside ours and what each of ours was compared against.

    python -m scoursph.steps.make_table2_willmott --in model_grids=G.nc --in model_bed=bed.nc
           --in summary=summary.json
           (--in reference_grids=G2.nc --in reference_bed=bed2.nc     # another run, or
            --in measured_bed=... --in measured_velocity=... --in measured_turbulence=...)
           --out csv=table2_willmott.csv --out md=table2_willmott.md --params JSON

params: equilibrium_time_s, mean_window_s [s], u_c_m_s, window (the hole) and the labels
model_label / reference_label. The laboratory data of Ben Meftah & Mossa (2006) are not
bundled; they are read from data/measurements/ when a user supplies them (README there).
Without them every index compares the model run with the reference run (the finest
resolution) over the hole, at the latest time both reach. Table 1's point values z_s and h_s
are given as relative errors, not as an index.
"""
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..post.comparison import (bed_agreement, field_agreement, point_agreement,
                               window_statistics)
from . import common

PAPER = {"bed profile z_b": 0.90, "velocity magnitude V": 0.85, "velocity direction alpha": 0.75,
         "turbulence intensity U'": 0.89, "turbulence intensity W'": 0.88,
         "turbulent kinetic energy K": 0.88}
FIELD_ROWS = {"velocity magnitude V": "V", "velocity direction alpha": "alpha",
              "turbulence intensity U'": "U_prime", "turbulence intensity W'": "W_prime",
              "turbulent kinetic energy K": "K_norm"}
MEASURED_COLUMNS = {"V": "V_m_s", "alpha": "alpha_deg", "U_prime": "U_prime",
                    "W_prime": "W_prime", "K_norm": "K_norm"}


def bed_profile_at(bed_ds, time: float):
    """(x from the sill [m], z_b [m], record time [s]) of the bed record nearest ``time``."""
    times = bed_ds["time"].values
    k = int(np.argmin(np.abs(times - time)))
    x = bed_ds["x"].values - bed_ds.attrs.get("x_origin", 0.0)
    return x, bed_ds["z_b"].values[k], float(times[k])


def row(variable, summary, against):
    return {"variable": variable, "I_W": summary.get("willmott_index", np.nan),
            "I_W_paper": PAPER.get(variable, np.nan), "compared_against": against,
            "n": summary.get("n", 0), "rmse": summary.get("rmse", np.nan),
            "bias": summary.get("bias", np.nan), "note": summary.get("note", "")}


def against_run(inputs, params):
    """Rows of the model run against the reference run."""
    model = common.read_netcdf(inputs["model_grids"])
    reference = common.read_netcdf(inputs["reference_grids"])
    t_end = min(params["equilibrium_time_s"], float(model["time"].values[-1]),
                float(reference["time"].values[-1]))
    t_from = t_end - params["mean_window_s"]
    u_c, window = params["u_c_m_s"], params["window"]
    stats_m = window_statistics(model, t_from, t_end, u_c)
    stats_r = window_statistics(reference, t_from, t_end, u_c)
    label = (f"run {params['reference_label']} (finest resolution), t = "
             f"{stats_r.attrs['t_from']:g}-{stats_r.attrs['t_to']:g} s, "
             f"{stats_r.attrs['snapshots']} snapshots")
    rows = []
    bed_m, bed_r = (common.read_netcdf(inputs[k]) for k in ("model_bed", "reference_bed"))
    if bed_m.sizes.get("time", 0) and bed_r.sizes.get("time", 0):
        x_m, z_m, _ = bed_profile_at(bed_m, t_end)
        x_r, z_r, t_r = bed_profile_at(bed_r, t_end)
        rows.append(row("bed profile z_b", bed_agreement(x_m, z_m, x_r, z_r,
                                                         (window["x_min"], window["x_max"])),
                        f"run {params['reference_label']} (finest resolution), bed at t = "
                        f"{t_r:g} s"))
    for variable, summary in zip(FIELD_ROWS, field_agreement(stats_m, stats_r, window).values()):
        rows.append(row(variable, summary, label))
    return rows


def against_measurements(inputs, params):
    """Rows of the model run against the laboratory data in data/measurements/."""
    rows = []
    model = common.read_netcdf(inputs["model_grids"])
    t_end = min(params["equilibrium_time_s"], float(model["time"].values[-1]))
    stats = window_statistics(model, t_end - params["mean_window_s"], t_end, params["u_c_m_s"])
    if "measured_bed" in inputs:
        measured = pd.read_csv(inputs["measured_bed"], comment="#")
        x, z, _ = bed_profile_at(common.read_netcdf(inputs["model_bed"]), t_end)
        rows.append(row("bed profile z_b", bed_agreement(x, z, measured["x_m"], measured["z_b_m"],
                                                         (-np.inf, np.inf)),
                        f"measurements ({Path(inputs['measured_bed']).name})"))
    for key in ("measured_velocity", "measured_turbulence"):
        if key not in inputs:
            continue
        points = pd.read_csv(inputs[key], comment="#")
        if "u_m_s" in points:
            points["V_m_s"] = np.hypot(points["u_m_s"], points["w_m_s"])
            points["alpha_deg"] = np.degrees(np.arctan2(points["w_m_s"], points["u_m_s"]))
        found = point_agreement(stats, points, MEASURED_COLUMNS)
        for variable, name in FIELD_ROWS.items():
            if name in found:
                rows.append(row(variable, found[name],
                                f"measurements ({Path(inputs[key]).name})"))
    return rows


def point_rows(summary: dict):
    rows = []
    for name, label in (("z_s", "maximum scour depth z_s"), ("h_s", "depth over the hole h_s")):
        if summary.get(name) is None:
            continue
        error = summary[f"{name}_relative_error"]
        rows.append({"variable": label, "I_W": np.nan, "I_W_paper": np.nan,
                     "compared_against": f"Table 1 (measured {summary['table1'][name]} m)",
                     "n": 1, "rmse": np.nan, "bias": summary[name] - summary["table1"][name],
                     "note": f"relative error {error:+.1%} (simulated {summary[name]:.4f} m at "
                             f"t = {summary['time']:g} s)"})
    return rows


def markdown(table: pd.DataFrame, params: dict) -> str:
    lines = [f"# Table 2: Willmott index I_W (Eq. 7), {params.get('profile_label', '')}", "",
             "| variable | I_W (ours) | I_W (paper) | compared against | n | note |",
             "|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        ours = "-" if pd.isna(r["I_W"]) else f"{r['I_W']:.2f}"
        paper = "-" if pd.isna(r["I_W_paper"]) else f"{r['I_W_paper']:.2f}"
        lines.append(f"| {r['variable']} | {ours} | {paper} | {r['compared_against']} | "
                     f"{r['n']} | {r['note']} |")
    lines += ["", "The paper's indices compare with the laboratory measurements of Ben Meftah & "
              "Mossa (2006); those are not bundled. Where a row says 'run ...', the index "
              "compares two of our runs, not the laboratory."]
    return "\n".join(lines) + "\n"


def run(inputs, outputs, params):
    measured = any(k.startswith("measured_") for k in inputs)
    rows = against_measurements(inputs, params) if measured else against_run(inputs, params)
    rows += point_rows(json.loads(Path(inputs["summary"]).read_text()))
    table = pd.DataFrame(rows)
    prov = common.provenance(params, [p for k, p in inputs.items() if not k.startswith("measured")])
    common.write_csv(table, outputs["csv"], prov, index=False)
    Path(outputs["md"]).write_text(markdown(table, params)
                                   + f"\n<!-- provenance: {json.dumps(prov)} -->\n")
    return table


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
