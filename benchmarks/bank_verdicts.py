"""Submerged sand banks over 60 s with T21's bed set: does the 25 deg bank hold and the 50 deg
bank fail? (mobile-bed issue, section 1)

    python benchmarks/bank_verdicts.py [--banks 25 50 60] [--bed-set t21 defaults]
        [--end-time 60] [--interval 5] [--jobs 2] [--set KEY=VALUE ... --tag _NAME]

The banks of config/scenes/sediment_slope_mild.yaml (25 deg), sediment_slope_50deg.yaml and
sediment_slope_steep.yaml (60 deg), 0.08 m high on a 0.02 m layer under 0.2 m of still water,
dx = 10 mm, the paper's sand (phi = 41 deg). ``--bed-set t21`` gives them the sand material
and the numerics of config/scenes/t21_scour.yaml (read from that file, so the set follows
the scene), ``defaults`` the scenes as they are. One run per (bank, set), one thread each,
``--jobs`` at a time, under results/verification/bank_verdicts/. Measured at every snapshot
with ``scoursph.post.bank``: the largest displacement since the start [dx], the particles
beyond 0.5 dx, the face angle [deg]; the verdicts ``holds`` (nothing moved 0.5 dx) and
``fails`` (more than 1 dx, at least 15 particles beyond 0.5 dx, the face 4 deg flatter) and
the first snapshot at which the failure criteria were met. A bank milder than phi must hold,
a steeper one must fail. Writes results/verification/bank_verdicts{tag}.csv (every snapshot)
and .png.
"""
import argparse
from concurrent.futures import ThreadPoolExecutor

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from channel_flow import OUT, REPO, run_case
from scoursph import __version__
from scoursph.io import read_snapshot, snapshot_count
from scoursph.post import bank
from scoursph.scene import settings_of

SCENES = REPO / "config" / "scenes"
BANKS = {25: "sediment_slope_mild", 50: "sediment_slope_50deg", 60: "sediment_slope_steep"}
DX, FLOOR, TOP, PHI_DEG = 0.01, 0.02, 0.1, 41.0


def t21_bed_set() -> list:
    """--set values that give a bank scene the sand material and the numerics of t21_scour.yaml."""
    return settings_of(SCENES / "t21_scour.yaml", ["materials.sand", "numerics"])


def run_bank(run, angle: int, settings: list, end_time: float, interval: float) -> None:
    run_case(f"{BANKS[angle]}.yaml", run, [f"output.end_time={end_time}",
                                           f"output.interval={interval}", *settings],
             water_block=1)


def measure(run, angle: int, bed_set: str) -> list:
    first = read_snapshot(run, 0)
    face_before = bank.face_angle(first, DX, FLOOR, TOP)
    rows, failed_at = [], None
    for index in range(snapshot_count(run)):
        snapshot = read_snapshot(run, index)
        moved = bank.displacement(first, snapshot)
        face = bank.face_angle(snapshot, DX, FLOOR, TOP)
        fails = bank.fails(moved, DX, face_before, face)
        t = float(snapshot.attrs.get("time", index))
        if fails and failed_at is None:
            failed_at = t
        rows.append({"bank_deg": angle, "bed_set": bed_set, "t_s": t,
                     "largest_displacement_dx": moved.max() / DX,
                     "beyond_half_dx": int((moved > 0.5 * DX).sum()), "particles": moved.size,
                     "face_deg": face, "holds": bank.holds(moved, DX), "fails": fails,
                     "first_failed_s": failed_at})
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--banks", type=int, nargs="+", default=[25, 50], choices=list(BANKS))
    parser.add_argument("--bed-set", nargs="+", default=["t21"], choices=["t21", "defaults"])
    parser.add_argument("--end-time", type=float, default=60.0)
    parser.add_argument("--interval", type=float, default=5.0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--measure-only", action="store_true")
    parser.add_argument("--set", dest="extra", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--tag", default="")
    args = parser.parse_args(argv)
    if args.extra and not args.tag:
        parser.error("--set needs a --tag, so that the probe's runs do not overwrite the set's")
    cases = [(angle, bed_set) for bed_set in args.bed_set for angle in args.banks]

    def one(case):
        angle, bed_set = case
        settings = (t21_bed_set() if bed_set == "t21" else []) + args.extra
        run = OUT / "bank_verdicts" / f"{angle}deg_{bed_set}{args.tag}"
        if not args.measure_only:
            run_bank(run, angle, settings, args.end_time, args.interval)
        return measure(run, angle, bed_set)

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        table = pd.DataFrame([row for rows in pool.map(one, cases) for row in rows])
    stem = OUT / f"bank_verdicts{args.tag}"
    table.to_csv(stem.with_suffix(".csv"), index=False)
    last = table.groupby(["bank_deg", "bed_set"]).tail(1)
    print(last.to_string(index=False))
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.8))
    for (angle, bed_set), rows in table.groupby(["bank_deg", "bed_set"]):
        label = f"{angle} deg, {bed_set}{args.tag}"
        left.plot(rows.t_s, rows.largest_displacement_dx, "o-", ms=3, label=label)
        right.plot(rows.t_s, rows.face_deg, "o-", ms=3, label=label)
    left.axhline(0.5, color="k", lw=0.8, ls=":", label="hold: below 0.5 dx")
    left.axhline(1.0, color="k", lw=0.8, ls="--", label="fail: above 1 dx")
    right.axhline(PHI_DEG, color="k", lw=0.8, ls=":", label="friction angle 41 deg")
    left.set_xlabel("t [s]")
    left.set_ylabel("largest displacement [dx]")
    right.set_xlabel("t [s]")
    right.set_ylabel("face angle [deg]")
    left.legend(fontsize=6)
    right.legend(fontsize=6)
    fig.suptitle(f"submerged banks ({', '.join(BANKS[a] for a in args.banks)}.yaml), dx = 10 mm, "
                 f"phi = 41 deg; t21: the sand and numerics of t21_scour.yaml; "
                 f"scoursph {__version__}", fontsize=6)
    fig.tight_layout()
    fig.savefig(stem.with_suffix(".png"), dpi=150)


if __name__ == "__main__":
    main()
