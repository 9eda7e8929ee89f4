"""Peer comparison with PySPH: the same 2-D dam break, same machine, same run (issue 3).

    python benchmarks/peer_pysph.py [--quick] [--steps 20] [--repeats 3] [--rounds 5]

Writes benchmarks/results/peer_pysph.csv (code, mode, n_particles, steps, wall_s,
particle_steps_per_s, ratio_vs_pysph, ratio_vs_pysph_pec) and peer_pysph.png.

PySPH (PyPI ``pysph``) is installed into its own virtual environment benchmarks/.venv-pysph the
first time (it builds from source, a few minutes); it is never a dependency of scoursph.

Both codes start from the very same particles: scoursph's initial columns of
config/scenes/dam_break.yaml at dx = a / across (fluid column 2 across^2 particles, three layers
of fixed wall particles), handed to the PySPH case (benchmarks/_pysph_dam_break.py) in an .npz
file. Kernel Wendland C2 (PySPH: WendlandQuintic), h = 1.5 dx, fixed step count, 2 threads
(NUMBA_NUM_THREADS=2 / OMP_NUM_THREADS=2 with PySPH's --openmp), timing after compilation and
warm-up, the same OpenMP waiting for both (``openmp_environment``). One step is one full time step of a two-stage predictor-corrector with two force
evaluations (scoursph's midpoint scheme; PySPH's EPECIntegrator, the reference of
ratio_vs_pysph). PySPH's scheme default, PECIntegrator, does one evaluation per step (its
predictor reuses the previous step's rates); it is timed too (mode ``pec``, ratio_vs_pysph_pec).

scoursph modes:
- paper: the scene as written (renormalized gradients, delta-SPH, XSPH 0.01, Adami walls);
- lean: the physics of PySPH's WCSPH scheme as closely as scoursph's options allow:
  numerics.method=lean (no renormalization, no geometry sweep), artificial viscosity
  alpha = 0.1, XSPH eps = 0.5, no density diffusion;
- lean_pec: lean with numerics.integrator=lagged_predictor, one evaluation per step like
  PySPH's PECIntegrator (compared with mode ``pec``).
Remaining differences are listed in docs/benchmarks.md ("Peer comparison with PySPH").

The machine is shared, so each code runs in its own process, alternately (the order reversed
every other round), for --rounds rounds; wall_s is the median over the rounds of each process's
median of --repeats timed repeats, and the ratios are ratios of those medians. particle_steps_per_s counts all particles, walls included.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
RESULTS = HERE / "results"
SCENE = ROOT / "config" / "scenes" / "dam_break.yaml"
VENV = HERE / ".venv-pysph"
VENV_PYTHON = VENV / "bin" / "python"
SIZES = {"25k": 100, "90k": 200}          # particles across a: 24 818 and 89 618 particles
QUICK_SIZES = {"5k": 40}
THREADS = 2
ALPHA = 0.1                                 # PySPH WCSPHScheme's default artificial viscosity
PYSPH_XSPH = 0.5                            # WCSPHScheme's XSPHCorrection eps (fixed)
MODES = {
    "paper": [],
    "lean": ["numerics.method=lean", f"numerics.artificial_viscosity={ALPHA}",
             f"numerics.xsph={PYSPH_XSPH}", "numerics.density_diffusion=0"],
}
MODES["lean_pec"] = MODES["lean"] + ["numerics.integrator=lagged_predictor"]
PYSPH_MODES = ("epec", "pec")


# -- PySPH environment ---------------------------------------------------------------------
def ensure_pysph() -> None:
    """Create benchmarks/.venv-pysph with PySPH in it unless it is already there."""
    check = [str(VENV_PYTHON), "-c", "import pysph, pysph.sph.scheme"]
    if VENV_PYTHON.exists() and subprocess.run(check, capture_output=True).returncode == 0:
        return
    print(f"installing PySPH into {VENV} (builds from source, a few minutes) ...", flush=True)
    subprocess.run([sys.executable, "-m", "venv", "--clear", str(VENV)], check=True)
    pip = [str(VENV_PYTHON), "-m", "pip", "install", "--quiet"]
    subprocess.run(pip + ["--upgrade", "pip", "setuptools", "wheel"], check=True)
    subprocess.run(pip + ["pysph"], check=True)
    subprocess.run(check, check=True)


# -- the shared initial particles ----------------------------------------------------------
def scoursph_case(across: int, overrides=()):
    from scoursph.scene import load_scene
    from scoursph.scene.initial import initial_columns

    scene = load_scene(SCENE, [f"resolution.dx={0.1 / across}", *overrides])
    return scene, initial_columns(scene)


def write_particles(across: int, path: Path) -> dict:
    """Write scoursph's initial particles and constants for the PySPH case; return counts."""
    scene, cols = scoursph_case(across)
    water = scene.materials["water"]
    h = scene.h
    np.savez(path, x=cols["x"], z=cols["z"], u=cols["u"], w=cols["w"], rho=cols["rho"],
             mass=cols["mass"], kind=cols["kind"].astype(np.int8), h=h,
             hdx=scene.config["resolution"]["h_over_dx"], c0=scene.sound_speed,
             rho0=water.density, nu=water.viscosity, gravity=np.array(scene.gravity),
             # scoursph's first (acoustic) step: courant h / c; PySPH runs with it fixed
             dt=scene.numerics.get("courant", 0.25) * h / scene.sound_speed)
    return {"n_particles": len(cols["x"]), "n_fluid": int(np.sum(cols["kind"] == 0)),
            "h": h, "dx": scene.dx}


def scoursph_neighbours(across: int, steps: int) -> tuple:
    """Mean number of neighbours (itself excluded) of a fluid particle in lean mode, at t = 0
    and after ``steps`` steps (pairs of the neighbour table closer than 2h)."""
    from scoursph.sph.model import Model, state_from_columns
    from scoursph.sph.state import KIND_FLUID

    scene, cols = scoursph_case(across, MODES["lean"])
    state = state_from_columns(cols)
    model = Model(scene, state.capacity)

    def mean_count():
        """Neighbours closer than 2h (the table also holds the Verlet skin)."""
        import numpy as np
        n = state.n
        fluid = np.flatnonzero(state.kind[:n] == KIND_FLUID)
        table = model.neighbours[fluid]
        filled = np.arange(table.shape[1])[None, :] < model.count[fluid][:, None]
        x, z = state.x[:n], state.z[:n]
        r2 = (x[fluid][:, None] - x[table]) ** 2 + (z[fluid][:, None] - z[table]) ** 2
        return float(np.sum(filled & (r2 < (2.0 * model.h) ** 2)) / len(fluid))

    model.find_neighbours(state)
    at_start = mean_count()
    for _ in range(steps):
        model.step(state)
    return at_start, mean_count()


# -- one measurement, each in its own process ----------------------------------------------
def openmp_environment() -> dict:
    """The same OpenMP waiting for both codes (both use GNU libgomp): scoursph's setting
    (GOMP_SPINCOUNT = 5000 unless the caller set GOMP_SPINCOUNT or OMP_WAIT_POLICY)."""
    import scoursph  # noqa: F401  (sets GOMP_SPINCOUNT in os.environ on import)
    return {key: os.environ[key] for key in ("GOMP_SPINCOUNT", "OMP_WAIT_POLICY")
            if key in os.environ}


def run_scoursph(across: int, mode: str, steps: int, repeats: int) -> dict:
    env = {**os.environ, **openmp_environment(), "NUMBA_NUM_THREADS": str(THREADS)}
    cmd = [sys.executable, str(HERE / "_dam_break_steps.py"), "--across", str(across),
           "--steps", str(steps), "--repeats", str(repeats)]
    for item in MODES[mode]:
        cmd += ["--set", item]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def run_pysph(particles: Path, mode: str, steps: int, repeats: int) -> dict:
    env = {**os.environ, **openmp_environment(), "OMP_NUM_THREADS": str(THREADS)}
    cmd = [str(VENV_PYTHON), str(HERE / "_pysph_dam_break.py"), "--particles", str(particles),
           "--steps", str(steps), "--repeats", str(repeats), "--integrator", mode,
           "--alpha", str(ALPHA), "--openmp"]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"PySPH case failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


# -- output --------------------------------------------------------------------------------
def plot(table: pd.DataFrame, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = {("pysph", "epec"): "PySPH WCSPH, EPEC (2 evaluations/step)",
              ("pysph", "pec"): "PySPH WCSPH, PEC (1 evaluation/step)",
              ("scoursph", "lean"): "scoursph lean (2 evaluations/step)",
              ("scoursph", "lean_pec"): "scoursph lean, lagged predictor (1 evaluation/step)",
              ("scoursph", "paper"): "scoursph paper (2 evaluations/step)"}
    order = [("pysph", "epec"), ("pysph", "pec"), ("scoursph", "lean"), ("scoursph", "lean_pec"),
             ("scoursph", "paper")]
    colours = ["#9e9e9e", "#cfcfcf", "#1f77b4", "#aec7e8", "#ff7f0e"]
    sizes = sorted(table["size"].unique(), key=lambda s: table[table["size"] == s]
                   ["n_particles"].iloc[0])
    fig, ax = plt.subplots(figsize=(7, 4.6))
    width = 0.8 / len(order)
    for k, (key, colour) in enumerate(zip(order, colours)):
        values, ratios = [], []
        for size in sizes:
            row = table[(table["size"] == size) & (table["code"] == key[0])
                        & (table["mode"] == key[1])]
            values.append(row["particle_steps_per_s"].iloc[0] / 1e6 if len(row) else 0.0)
            column = "ratio_vs_pysph_pec" if key[1] in ("pec", "lean_pec") else "ratio_vs_pysph"
            ratios.append(row[column].iloc[0] if len(row) else 0.0)
        xs = np.arange(len(sizes)) + (k - (len(order) - 1) / 2) * width
        bars = ax.bar(xs, values, width, color=colour, label=labels[key])
        for bar, ratio in zip(bars, ratios):
            ax.text(bar.get_x() + bar.get_width() / 2, bar.get_height(), f"{ratio:.2f}x",
                    ha="center", va="bottom", fontsize=7)
    names = []
    for size in sizes:
        n = table[(table["size"] == size) & (table["code"] == "scoursph")]["n_particles"]
        names.append(f"{n.iloc[0]:,} particles")
    ax.set_xticks(np.arange(len(sizes)), names)
    ax.set(ylabel="million particle-steps / s (median)",
           title=f"2-D dam break, {THREADS} thread(s), Wendland C2, h = 1.5 dx\n"
                 "(labels: ratio to PySPH with the same evaluations per step, same run)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2)
    ax.set_ylim(top=ax.get_ylim()[1] * 1.08)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    global THREADS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one small size, for checking")
    parser.add_argument("--steps", type=int, default=None, help="timed steps per repeat")
    parser.add_argument("--repeats", type=int, default=3, help="timed repeats per process")
    parser.add_argument("--rounds", type=int, default=None,
                        help="alternating rounds (one process per code and mode each)")
    parser.add_argument("--sizes", nargs="*", default=None, help=f"subset of {list(SIZES)}")
    parser.add_argument("--threads", type=int, default=THREADS,
                        help="threads of both codes (issue 3: 2)")
    args = parser.parse_args()
    THREADS = args.threads
    sizes = QUICK_SIZES if args.quick else {k: SIZES[k] for k in (args.sizes or SIZES)}
    steps = args.steps or (10 if args.quick else 20)
    rounds = args.rounds or (1 if args.quick else 5)

    ensure_pysph()
    RESULTS.mkdir(exist_ok=True)
    rows = []
    loads = []
    began = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        for label, across in sizes.items():
            particles = Path(tmp) / f"dam_break_{across}.npz"
            counts = write_particles(across, particles)
            print(f"\n== {label}: across = {across}, dx = {counts['dx']:.5g} m, "
                  f"h = {counts['h']:.5g} m, {counts['n_particles']} particles "
                  f"({counts['n_fluid']} fluid)", flush=True)
            samples = {("pysph", m): [] for m in PYSPH_MODES}
            samples.update({("scoursph", m): [] for m in MODES})
            info = {}
            for r in range(rounds):
                order = list(samples) if r % 2 == 0 else list(samples)[::-1]
                for key in order:         # alternate codes within every round
                    code, mode = key
                    if code == "pysph":
                        res = run_pysph(particles, mode, steps, args.repeats)
                    else:
                        res = run_scoursph(across, mode, steps, args.repeats)
                    samples[key].append(res["wall_s"])
                    info[key] = res
                    load = os.getloadavg()[0]
                    loads.append(load)
                    print(f"  round {r + 1}: {code:8s} {mode:8s} {res['n_particles']} "
                          f"particles, {steps} steps in {res['wall_s']:.3f} s "
                          f"({res['n_particles'] * steps / res['wall_s'] / 1e6:.3f} "
                          f"M particle-steps/s), load average {load:.1f}", flush=True)
            n_sc = info[("scoursph", "lean")]["n_particles"]
            n_py = info[("pysph", "epec")]["n_particles"]
            ref = info[("pysph", "epec")]
            nb_py0, nb_py = ref["mean_neighbours_t0"], ref["mean_neighbours"]
            nb_sc0, nb_sc = scoursph_neighbours(across, ref["steps_done"])
            print(f"  particles: scoursph {n_sc}, PySPH {n_py} "
                  f"({100 * (n_py / n_sc - 1):+.2f} %)")
            print(f"  mean neighbours per fluid particle (itself excluded, r < 2h): at t = 0 "
                  f"scoursph {nb_sc0:.2f}, PySPH {nb_py0:.2f}; after {ref['steps_done']} "
                  f"steps scoursph (lean) {nb_sc:.2f}, PySPH (EPEC) {nb_py:.2f}", flush=True)
            medians = {key: statistics.median(v) for key, v in samples.items()}
            rate = {key: info[key]["n_particles"] * steps / medians[key] for key in samples}
            best = {key: info[key]["n_particles"] / min(v) for key, v in samples.items()}
            print("  check, best round instead of median (least disturbed by other jobs): "
                  + ", ".join(f"{k[0]} {k[1]} {best[k] / best[('pysph', 'epec')]:.2f}x"
                              for k in samples if k != ("pysph", "epec"))
                  + " PySPH EPEC", flush=True)
            for key in samples:
                rows.append({
                    "code": key[0], "mode": key[1], "n_particles": info[key]["n_particles"],
                    "steps": steps, "wall_s": medians[key], "particle_steps_per_s": rate[key],
                    "ratio_vs_pysph": rate[key] / rate[("pysph", "epec")],
                    "ratio_vs_pysph_pec": rate[key] / rate[("pysph", "pec")],
                    "size": label, "mean_neighbours": nb_py if key[0] == "pysph" else nb_sc})
    table = pd.DataFrame(rows)
    columns = ["code", "mode", "n_particles", "steps", "wall_s", "particle_steps_per_s",
               "ratio_vs_pysph", "ratio_vs_pysph_pec"]
    name = "peer_pysph_quick" if args.quick else "peer_pysph"
    if THREADS != 2:
        name += f"_{THREADS}threads"
    table[columns].to_csv(RESULTS / f"{name}.csv", index=False)
    plot(table, RESULTS / f"{name}.png")
    print("\n" + table[columns].to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    print(f"\nwrote {RESULTS / (name + '.csv')} and .png in {time.perf_counter() - began:.0f} s")
    cores = os.cpu_count() or 1
    print(f"machine: {cores} cores, 1-minute load average during the runs: median "
          f"{statistics.median(loads):.1f}, max {max(loads):.1f}")
    if statistics.median(loads) > cores:
        print("  WARNING: the machine was oversubscribed (load > cores): other jobs shared the "
              "cores, and multi-threaded timings then swing by up to 10x between processes; "
              "rerun when it is quieter")
    targets = {"lean": 2.0, "lean_pec": 2.0, "paper": 1.0}
    for _, row in table[table["code"] == "scoursph"].iterrows():
        peer = "pec" if row["mode"] == "lean_pec" else "epec"
        ratio = row["ratio_vs_pysph_pec" if peer == "pec" else "ratio_vs_pysph"]
        ok = ratio >= targets[row["mode"]]
        print(f"  {row['size']:>4s} {row['mode']:8s}: {ratio:.2f}x PySPH {peer.upper()} "
              f"(target {targets[row['mode']]:.1f}x: {'met' if ok else 'NOT met'}); "
              f"{row['ratio_vs_pysph']:.2f}x EPEC, {row['ratio_vs_pysph_pec']:.2f}x PEC")


if __name__ == "__main__":
    main()
