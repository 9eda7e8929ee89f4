"""One held grain released for one step: does the bed absorb it or break up? (mobile-bed
issue, section 3; docs/granular.md, "The release of a held grain")

    python benchmarks/release_cascade.py [--dx 0.0125] [--theta 0.4]
        [--variant multiphase_relaxed_bed_load_bed_continuity_spreading_contact_lagged_held_tangent]
        [--release-step 3000] [--after 12] [--set KEY=VALUE ...] [--tag _NAME]

The periodic channel of ``bed_load.py`` (its scene, flow settings and variants), stepped in
this process. At step ``--release-step`` the held particle of the second sand row nearest
the middle of the channel is released (frozen = 0) for the step's evaluations, as the static
test releases one whose load touches the limit; the freezing rule decides every other
particle as usual, before and after. For the steps around it the script records the number
of held (frozen = 1) and conveyed (frozen = 2) particles and the median and largest |a| over
the sediment [m/s^2]. Writes results/verification/release_cascade{tag}.csv and .png. One
thread (NUMBA_NUM_THREADS=1 unless set).
"""
import argparse
import inspect
import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from bed_load import VARIANTS  # noqa: E402
from channel_flow import OUT, REPO, flow_settings  # noqa: E402
from scoursph import __version__  # noqa: E402
from scoursph.run import prepare  # noqa: E402
from scoursph.scene import load_scene  # noqa: E402
from scoursph.sph import granular  # noqa: E402
from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT  # noqa: E402

SCENE = REPO / "config" / "scenes" / "channel_sand_bed.yaml"
WATER_BLOCK = 1          # the water's block in the scene's fluid list (as bed_load.py)
DEFAULT_VARIANT = "multiphase_relaxed_bed_load_bed_continuity_spreading_contact_lagged_held_tangent"


class OneRelease:
    """Wraps the freezing rule of ``granular``: releases particle ``index`` in the evaluations
    of one step, after the rule has run."""

    def __init__(self, rule):
        self.rule = rule
        self.frozen_argument = list(inspect.signature(rule.py_func).parameters).index("frozen")
        self.index = -1
        self.evaluations_left = 0

    def __call__(self, *args):
        held = self.rule(*args)
        if self.evaluations_left > 0:
            frozen = args[self.frozen_argument]
            held -= int(frozen[self.index] == 1)
            frozen[self.index] = 0
            self.evaluations_left -= 1
        return held


def second_row_middle(s, dx: float) -> int:
    """The held particle of the second sand row nearest the channel's middle."""
    n = s.n
    sand = np.where((s.phase[:n] == PHASE_SEDIMENT) & (s.kind[:n] == KIND_FLUID)
                    & (s.frozen[:n] == 1))[0]
    top = s.z[sand].max()
    row = sand[np.abs(s.z[sand] - (top - dx)) < 0.3 * dx]
    middle = 0.5 * (s.x[:n].min() + s.x[:n].max())
    return int(row[np.argmin(np.abs(s.x[row] - middle))])


def sediment_state(s, step: int, t: float) -> dict:
    n = s.n
    sand = (s.phase[:n] == PHASE_SEDIMENT) & (s.kind[:n] == KIND_FLUID)
    a = np.hypot(s.ax[:n][sand], s.az[:n][sand])
    return {"step": step, "t_s": t, "held": int((s.frozen[:n][sand] == 1).sum()),
            "conveyed": int((s.frozen[:n][sand] == 2).sum()),
            "median_a_m_s2": float(np.median(a)), "max_a_m_s2": float(a.max())}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, default=0.0125)
    parser.add_argument("--theta", type=float, default=0.4)
    parser.add_argument("--variant", default=DEFAULT_VARIANT, choices=list(VARIANTS))
    parser.add_argument("--release-step", type=int, default=3000)
    parser.add_argument("--before", type=int, default=5, help="steps recorded before it")
    parser.add_argument("--after", type=int, default=12, help="steps recorded after it")
    parser.add_argument("--set", dest="extra", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--tag", default="")
    args = parser.parse_args(argv)
    if args.extra and not args.tag:
        parser.error("--set needs a --tag, so that the probe's table does not overwrite another")
    settings = [setting.replace("{water}", str(WATER_BLOCK)) for setting in
                flow_settings(args.theta, args.dx, 1e3, 1e3) + VARIANTS[args.variant]
                + args.extra]
    scene = load_scene(SCENE, settings)
    s, model = prepare(scene)
    model.evaluate(s)
    release = OneRelease(granular.rheology.freeze_unyielded)
    granular.rheology.freeze_unyielded = release
    rows, t = [], 0.0
    evaluations_per_step = 1 if model.lagged_predictor else 2
    try:
        for step in range(1, args.release_step + args.after + 1):
            if step == args.release_step:
                release.index = second_row_middle(s, args.dx)
                release.evaluations_left = evaluations_per_step
            dt, _ = model.step(s)
            t += dt
            if step >= args.release_step - args.before:
                rows.append({**sediment_state(s, step, t), "released": int(
                    step == args.release_step)})
    finally:
        granular.rheology.freeze_unyielded = release.rule
    table = pd.DataFrame(rows)
    OUT.mkdir(parents=True, exist_ok=True)
    stem = OUT / f"release_cascade{args.tag}"
    table.to_csv(stem.with_suffix(".csv"), index=False)
    print(table.to_string(index=False))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    top.plot(table.step, table.held, "o-", label="held (frozen = 1)")
    top.plot(table.step, table.conveyed, "s-", label="conveyed (frozen = 2)")
    top.axvline(args.release_step, color="k", lw=0.8, ls=":")
    top.set_ylabel("particles")
    top.legend(fontsize=7)
    bottom.semilogy(table.step, table.max_a_m_s2, "o-", label="largest |a| of the sediment")
    bottom.semilogy(table.step, table.median_a_m_s2, "s-", label="median |a|")
    bottom.axvline(args.release_step, color="k", lw=0.8, ls=":", label="one particle released")
    bottom.set_xlabel("step")
    bottom.set_ylabel("|a| [m/s^2]")
    bottom.legend(fontsize=7)
    fig.suptitle(f"{scene.name}, theta = {args.theta:g}, dx = {args.dx * 1000:g} mm, one "
                 f"held particle of row 2 released at step {args.release_step}\n"
                 f"{args.variant}{args.tag}, scoursph {__version__}", fontsize=6)
    fig.tight_layout()
    fig.savefig(stem.with_suffix(".png"), dpi=150)


if __name__ == "__main__":
    main()
