"""Rule run_study_case: run one case of a study and write what the study measures of it.

    python -m scoursph.steps.run_study_case SCENE.yaml RUN_DIR OUT.json [--set key=value ...]
           --params JSON

Unlike run_sph, a run that the solver stops (``UnstableRun``) is a result here, not an
error: a stability study maps where that happens. OUT.json holds the run's status, the time
and message of a failure, wall time [s], steps, particles and particle-steps, the dam-break
front and residual-height errors (``post.dam_break_accuracy``), the density error (of the
collapse, T <= 2.5, and of the whole run), the wall-pressure noise after the impact on the far wall and the study's class of the run
(``post.stability``). params: column_width_m, reference_dir, rho_ref_kg_m3, sensor
{x_wall_m, z_from_m, z_to_m}; with measure = bed (a T21 case) instead the bed's pressure
scatter over the snapshots from from_time_s, and the class from the solver's checks alone. Exit status 0 (complete or stopped), 2 for a scene that is
refused before the run (the message names the key).
"""
import argparse
import json
import sys
from pathlib import Path

import pandas as pd

from ..post.dam_break_accuracy import T_MAX, front_and_height_errors
from ..io import read_snapshot, snapshot_count
from ..post.stability import (bed_pressure_scatter, classify, pressure_noise, sensor_pressure,
                              snapshot_density_error)
from ..post.surge import surge_row
from ..run import provenance as run_provenance
from ..run import run_scene
from ..scene import SceneError, load_scene
from . import common

GRAVITY = 9.81  # m/s^2


def particles_file(run_dir: Path) -> Path:
    """particles.h5 of a completed run, particles.h5.partial of one the solver stopped."""
    done = run_dir / "particles.h5"
    return done if done.exists() else run_dir / "particles.h5.partial"


def measure_bed(run_dir: Path, params: dict) -> dict:
    """The T21 bed: the pressure scatter about a straight line in z (``post.stability``)."""
    scatter, fits = bed_pressure_scatter(particles_file(run_dir), params.get("from_time_s", 0.0))
    return {"bed_pressure_scatter_Pa": scatter, "bed_column_fits": fits}


def measure(run_dir: Path, params: dict) -> dict:
    """The dam-break measures, from one pass over the snapshots."""
    if params.get("measure", "dam_break") == "bed":
        return measure_bed(run_dir, params)
    path = particles_file(run_dir)
    width, rho_ref, sensor = params["column_width_m"], params["rho_ref_kg_m3"], params["sensor"]
    rows = []
    for k in range(snapshot_count(path)):
        ds = read_snapshot(path, k)
        rows.append({**surge_row(ds, width, GRAVITY),
                     "density_error": snapshot_density_error(ds, rho_ref),
                     "p_Pa": sensor_pressure(ds, sensor["x_wall_m"], sensor["z_from_m"],
                                             sensor["z_to_m"])})
    series = pd.DataFrame(rows)
    out = front_and_height_errors(series, params["reference_dir"])
    # the class reads the density error of the collapse (T <= 2.5), before any impact
    collapse = series["T"] <= T_MAX
    out["density_error"] = float(series["density_error"][collapse].max())
    out["density_error_whole_run"] = float(series["density_error"].max())
    pressure_scale = rho_ref * GRAVITY * 2.0 * width     # rho g H, H = 2a
    impact, noise = pressure_noise(series[["t_s", "p_Pa"]], pressure_scale)
    out.update(impact_time_s=impact, wall_pressure_noise_rho_g_H=noise,
               reached_T=float(series["T"].max()))
    return out


def run(scene_path, run_dir, out_json, overrides, params) -> int:
    try:
        scene = load_scene(scene_path, overrides)
    except SceneError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    run_dir = Path(run_dir)
    summary = run_scene(scene, run_dir, progress=False,
                        checkpoint_dir=run_dir / "checkpoints")
    result = {"status": summary.status, "message": summary.message,
              "failure_time_s": summary.time if summary.status != "complete" else None,
              "wall_time_s": summary.wall_time_s, "steps": summary.steps,
              "particles": summary.particles,
              "particle_steps": summary.steps * summary.particles,
              "overrides": list(overrides)}
    result.update(measure(run_dir, params))
    if "density_error" in result:
        result["class"] = classify(summary.status, result["density_error"],
                                   result["front_rms_interfoam"])
    else:    # the bed measure: the solver's own checks decide
        result["class"] = "stable" if summary.status == "complete" else "failed"
    prov = common.provenance({**params, "overrides": list(overrides)},
                             [particles_file(run_dir)])
    prov["scene"] = prov["scene"] or run_provenance(scene)["scene"]   # a stopped run's file
    common.write_json(result, out_json, prov)
    print(f"{Path(out_json).stem}: {result['class']} ({summary.status}), "
          f"{summary.wall_time_s:.1f} s wall")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("run_dir")
    parser.add_argument("out_json")
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--params", default="{}")
    args = parser.parse_args(argv)
    Path(args.out_json).parent.mkdir(parents=True, exist_ok=True)
    return run(args.scene, args.run_dir, args.out_json, args.set, json.loads(args.params))


if __name__ == "__main__":
    sys.exit(main())
