"""Dam break over a mobile bed (issue 5): plot of the eroded bed at a few times, mass check.

Scene config/scenes/water_sediment_dam_break.yaml (sand of Spinewine & Zech 2007, material
data in data/reference/spinewine_zech_2007_mobile_bed_dambreak_materials.csv). The plot goes
to results/verification/granular_dam_break_bed.png; no measured bed profile is compared.

The paper's method without artificial viscosity. Before the wall contact force (sph/forces.py)
this run stopped as unstable at t = 0.16-0.18 s: a water particle at the back wall near the
falling free surface (x = 0.002 m, z = 0.137 m) reached rho = 796 kg/m^3 (acoustic tension,
density check at 50 %), and the scene needed alpha = 0.1; now it runs to 0.6 s without it.
"""
import numpy as np
import pytest

from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.bank import sediment_by_pid
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import SCENES

BED, DX = 0.04, 0.005


def bed_surface(snapshot, width=0.6):
    """Top of the sediment in each dx-wide column [m] (particle edge)."""
    sed = sediment_by_pid(snapshot)
    column = np.floor(sed["x"] / DX).astype(int)
    xs = np.arange(int(width / DX)) * DX + 0.5 * DX
    tops = np.array([sed["z"][column == c].max() + 0.5 * DX if (column == c).any() else 0.0
                     for c in range(int(width / DX))])
    return xs, tops


@pytest.mark.slow
def test_dam_break_erodes_the_bed(tmp_path_factory, verification_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = tmp_path_factory.mktemp("mobile_bed_dam_break")
    assert run_scene(load_scene(SCENES / "water_sediment_dam_break.yaml"), out,
                     progress=False).status == "complete"
    count = snapshot_count(out)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    last = read_snapshot(out, -1)
    keep = last.kind.values == 0
    top.scatter(last.x.values[keep], last.z.values[keep], s=1,
                c=np.where(last.phase.values[keep] == 1, "tab:brown", "tab:blue"))
    top.set(ylabel="z [m]", title=f"particles at t = {last.attrs['time']:.2f} s", aspect="equal")
    for index in sorted({0, count // 3, 2 * count // 3, count - 1}):
        snap = read_snapshot(out, index)
        xs, tops = bed_surface(snap)
        bottom.plot(xs, tops, lw=1, label=f"t = {snap.attrs['time']:.2f} s")
    bottom.set(xlabel="x [m]", ylabel="bed surface [m]", ylim=(0.0, 0.07))
    bottom.legend(fontsize=7)
    fig.savefig(verification_dir / "granular_dam_break_bed.png", dpi=150, bbox_inches="tight")
    plt.close(fig)
    xs, final = bed_surface(last)
    eroded = (BED - final[(xs > 0.02) & (xs < 0.58)]).max()
    print(f"largest erosion depth {eroded / DX:.1f} dx after {last.attrs['time']:.2f} s")
    a, b = sediment_by_pid(read_snapshot(out, 0)), sediment_by_pid(last)
    assert np.array_equal(a["pid"], b["pid"]) and a["mass"].sum() == b["mass"].sum()
    assert eroded > DX     # the surge scours the bed by more than one particle
