"""Child process of benchmarks/peer_pysph.py: PySPH's WCSPH scheme on the scoursph dam break.

Runs inside benchmarks/.venv-pysph (PySPH is never a dependency of scoursph). The particles
come from an .npz file written by the parent from scoursph's own initial columns, so both codes
start from the very same positions, masses and (hydrostatic) densities: fluid column a = 0.1 m
wide, 2a high, tank 8a long, three layers of fixed wall particles, h = 1.5 dx.

PySPH set-up (its Application / WCSPHScheme API, not its dam_break_2d example, which ignores
--dx/--hdx when it sets h and mass):
- kernel WendlandQuintic (the Wendland C2 kernel, support 2h), h = hdx dx with hdx = 1.5;
- WCSPHScheme with gamma = 1 (Tait's equation with gamma = 1 is the linear equation of state
  p = c0^2 (rho - rho0) of scoursph), c0 = scoursph's sound speed, Monaghan artificial
  viscosity alpha (default 0.1) and beta = 0, laminar viscosity nu, no tensile correction,
  no delta-SPH, no Hughes-Graham correction, fixed h, continuity density; XSPH eps = 0.5
  (WCSPHScheme's built-in XSPHCorrection value);
- walls: the scheme's solid particles (density from the continuity equation with fluid
  sources, pressure from the equation of state: "dynamic" boundary particles);
- integrator: EPECIntegrator (evaluate, predict dt/2, evaluate, correct: two force
  evaluations per time step, the same as scoursph's midpoint predictor-corrector) or
  PECIntegrator (the scheme's default: one evaluation per step, the predictor reuses the
  previous step's rates); WCSPHStep for every array; fixed dt;
- neighbours: linked-list NNPS (PySPH's default), OpenMP when --openmp is given.

Timing: the solver is set up (code generation and compilation, cached in ~/.pysph), the
initial accelerations computed and --warmup steps taken; then --repeats times --steps steps
of the solver's integrator are timed (the body of PySPH's Solver.solve loop without output or
callbacks). Prints one JSON line: n_particles, n_fluid, steps, wall_s (median), walls,
mean_neighbours_t0 and mean_neighbours (per fluid particle, itself excluded, all arrays, at
t = 0 and after all steps_done steps), setup_s.

    python _pysph_dam_break.py --particles init.npz --steps 20 --repeats 3 [--openmp]
"""
import argparse
import json
import os
import statistics
import sys
import tempfile
import time

import numpy as np

from pysph.base.kernels import WendlandQuintic
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.sph.integrator import EPECIntegrator, PECIntegrator
from pysph.sph.scheme import WCSPHScheme

INTEGRATORS = {"epec": EPECIntegrator, "pec": PECIntegrator}


class ScoursphDamBreak(Application):
    """The dam break of config/scenes/dam_break.yaml, particles read from an .npz file."""

    def __init__(self, case, **kw):
        self.case = case
        super().__init__(**kw)

    def create_scheme(self):
        c = self.case
        return WCSPHScheme(
            ["fluid"], ["boundary"], dim=2, rho0=c["rho0"], c0=c["c0"], h0=c["h"],
            hdx=c["hdx"], gamma=1.0, gx=c["gravity"][0], gy=c["gravity"][1],
            alpha=c["alpha"], beta=0.0, nu=c["nu"], tensile_correction=False,
            hg_correction=False, update_h=False, delta_sph=False, summation_density=False)

    def configure_scheme(self):
        c = self.case
        self.scheme.configure_solver(
            kernel=WendlandQuintic(dim=2), integrator_cls=INTEGRATORS[c["integrator"]],
            dt=c["dt"], tf=1.0e9, adaptive_timestep=False, fixed_h=True, pfreq=1 << 30)

    def create_particles(self):
        c = self.case
        arrays = []
        for name, select in (("fluid", c["kind"] == 0), ("boundary", c["kind"] == 1)):
            pa = get_particle_array(
                name=name, x=c["x"][select], y=c["z"][select], u=c["u"][select],
                v=c["w"][select], rho=c["rho"][select], m=c["mass"][select],
                h=np.full(int(select.sum()), c["h"]))
            arrays.append(pa)
        self.scheme.setup_properties(arrays)
        return arrays


def mean_fluid_neighbours(app) -> float:
    """Mean number of neighbours (all arrays, itself excluded) of a fluid particle."""
    from cyarray.carray import UIntArray

    nnps = app.nnps
    nnps.update()
    names = [pa.name for pa in app.particles]
    dst = names.index("fluid")
    n_fluid = app.particles[dst].get_number_of_particles()
    nbrs = UIntArray()
    total = 0
    for src in range(len(names)):
        for i in range(n_fluid):
            nnps.get_nearest_particles(src, dst, i, nbrs)
            total += nbrs.length
    return (total - n_fluid) / n_fluid       # the fluid query finds the particle itself


def front_series(fluid, advance, dt, until_s, every_s, dx, setup_s) -> dict:
    """Run to until_s [s]; the surge front every every_s: the third largest fluid x plus
    dx/2 [m from the back wall at x = 0], as scoursph's ``post.surge.surge_front``."""
    def front():
        x = np.sort(fluid.get("x"))
        return float(x[-3] + 0.5 * dx)

    times, fronts, t, steps = [0.0], [front()], 0.0, 0
    tic = time.perf_counter()
    while t < until_s - 1e-12:
        count = max(1, int(round(every_s / dt)))
        advance(count)
        t += count * dt
        steps += count
        if not np.all(np.isfinite(fluid.get("rho"))):
            return {"status": "unstable", "failure_time_s": t, "t_s": times, "front_m": fronts,
                    "steps": steps, "wall_time_s": time.perf_counter() - tic}
        times.append(t)
        fronts.append(front())
    return {"status": "complete", "t_s": times, "front_m": fronts, "steps": steps,
            "wall_time_s": time.perf_counter() - tic, "setup_s": setup_s}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--particles", required=True, help=".npz from peer_pysph.py")
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--warmup", type=int, default=3)
    parser.add_argument("--integrator", choices=sorted(INTEGRATORS), default="epec")
    parser.add_argument("--alpha", type=float, default=0.1)
    parser.add_argument("--openmp", action="store_true")
    parser.add_argument("--until-s", type=float, default=0.0,
                        help="run to this time [s] recording the surge front instead of timing")
    parser.add_argument("--front-every-s", type=float, default=0.005)
    args = parser.parse_args()

    data = np.load(args.particles)
    case = {key: data[key] for key in ("x", "z", "u", "w", "rho", "mass", "kind")}
    case.update(h=float(data["h"]), hdx=float(data["hdx"]), c0=float(data["c0"]),
                rho0=float(data["rho0"]), nu=float(data["nu"]),
                gravity=[float(g) for g in data["gravity"]], dt=float(data["dt"]),
                alpha=args.alpha, integrator=args.integrator)

    out_dir = tempfile.mkdtemp(prefix="pysph_dam_break_")
    argv = ["--disable-output", "-q", "-d", out_dir, "--nnps", "ll"]
    argv.append("--openmp" if args.openmp else "--no-openmp")
    start = time.perf_counter()
    app = ScoursphDamBreak(case, fname="scoursph_dam_break", output_dir=out_dir)
    app.setup(argv)                                 # generates and compiles the code
    neighbours_t0 = mean_fluid_neighbours(app)
    solver = app.solver
    solver.integrator.initial_acceleration(solver.t, solver.dt)
    t, dt = solver.t, solver.dt

    def advance(count):
        nonlocal t
        for _ in range(count):
            solver.integrator.step(t, dt)
            t += dt

    fluid = app.particles[[pa.name for pa in app.particles].index("fluid")]
    if args.until_s > 0.0:
        series = front_series(fluid, advance, dt, args.until_s, args.front_every_s,
                              case["h"] / case["hdx"], time.perf_counter() - start)
        series["n_particles"] = sum(pa.get_number_of_particles() for pa in app.particles)
        print(json.dumps(series))
        return
    advance(args.warmup)
    setup_s = time.perf_counter() - start
    walls = []
    for _ in range(args.repeats):
        tic = time.perf_counter()
        advance(args.steps)
        walls.append(time.perf_counter() - tic)
    fluid = app.particles[[pa.name for pa in app.particles].index("fluid")]
    if not np.all(np.isfinite(fluid.get("rho"))):
        sys.exit("PySPH run went non-finite")
    n_particles = sum(pa.get_number_of_particles() for pa in app.particles)
    print(json.dumps({
        "n_particles": n_particles, "n_fluid": fluid.get_number_of_particles(),
        "steps": args.steps, "wall_s": statistics.median(walls), "walls": walls,
        "mean_neighbours_t0": neighbours_t0, "mean_neighbours": mean_fluid_neighbours(app),
        "steps_done": args.warmup + args.repeats * args.steps, "setup_s": setup_s,
        "threads": os.environ.get("OMP_NUM_THREADS"), "dt": dt,
        "rho_max_over_rho0": float(fluid.get("rho").max() / case["rho0"])}))


if __name__ == "__main__":
    main()
