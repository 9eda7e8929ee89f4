"""Classic hydraulic jump: sequent depth ratio against the Belanger equation (issue 4).

Scene config/scenes/hydraulic_jump.yaml: inflow h1 = 0.03 m at Fr1 = 3.5, free-slip bed (the
Belanger momentum balance has no bed shear), k-epsilon turbulence, an outflow buffer at
x = 2.0 m whose tailgate holds the toe near x = 0.4 m. The outlet depth is therefore not
imposed: it is the depth the SPH momentum balance needs to hold the jump. The reference is
independent of the run: h2 / h1 = (sqrt(1 + 8 Fr1^2) - 1) / 2 with h1, U1 measured upstream of
the toe and h2 past the roller, clear of the outlet (scoursph.post.sequent). The toe is not at
rest (the tailgate's control loop is slow), so Belanger is evaluated in the jump's frame,
Fr1' = (U1 - c) / sqrt(g h1) with c the toe speed; the fixed-frame ratio is printed beside it.
Tolerance 5 % (issue 4) on the median over the snapshots after the start-up (t >= 4 s).

Diagnosis behind this layout (issue-4 note): in the 1.4 m domain at dx = 5 mm the momentum
function int (p/rho + u^2) dz was conserved to 1-3 % from the inflow through the roller, and
fell by 9 % over the last 0.4 m before the outlet, where the old downstream window sat; the
one-sided renormalized viscous term (now pair-symmetric, sph/forces.py) acted as a bed
friction under the eddy viscosity (-16 % over 1.4 m).

Measured (2026-12-15, this test, 22 min on 2 cores, toe binned at 0.05 m as before
e10368e): median ratio 0.956 in the jump's frame (0.878-1.065 per snapshot; 25 snapshots),
0.935 in the fixed frame (which alone would miss 5 %); toe after 4 s at 0.275-0.625 m, moving
downstream at a median 0.05 m/s; tailgate outlet depth median 0.118 m; time-mean momentum
function 0.1124 at the inflow and 0.109-0.110 past the roller (-3 %). A second run of the same
scene (CLI, same settings) with the interpolated toe used now: 0.963 in the jump's frame
(0.957 with the binned toe), 0.931 in the fixed frame; the domain drains from 222 to 190 kg/m
over 4-10 s while the tailgate lowers the outlet, and the toe moves downstream (+0.05 m/s).
A measured remaining sink: the Adami wall pressure grows
with the depth under the roller and pushes the water upstream with 1.7 % of the inflow
momentum flux (numerics.wall_pressure = local removes it; not used here). Without the
tailgate (outlet fixed at the Belanger depth) the jump ran upstream to the inlet in 5 s.

The jump's-frame ratio depends on the toe's drift, which differs between realizations of this
chaotic flow (round-off differences of 1e-16 grow to 4e-6 m in 3000 steps): with the radial
wall contact force, runs of this test gave 0.931-0.959 in the jump's frame (0.926-0.935
fixed), toe drifting downstream at +0.024 to +0.05 m/s.
Why realizations differ: a 24 s run of the same scene shows the tailgate's
proportional-integral loop swinging the water in the domain through 224 -> 189 -> 236 -> 179
kg/m (outlet depth median 0.111 / 0.140 / 0.100 m over 4-10 / 10-16 / 16-24 s), a period of
about 12 s, longer than the 6 s this test averages over; the ratio in the jump's frame is
0.941 / 0.999 / 0.892 over those windows and 0.950 over 4-24 s (0.921 fixed).
What the radial contact force did: along the pair, it dragged the water on the free-slip bed.
Loading snapshots into a model and sweeping with and without the wall pairs, the walls pushed
the water between x = 0.1 and 1.7 m upstream with 7.3 N/m on average over t = 4-10 s (6.5 % of
rho M1 = 112 N/m): contact force 4.6, wall pressure 2.1, viscous 0.24 N/m. That matches the
unsteady momentum balance: M fell by 9.3 % of M1 between the two sections while the momentum
stored between them grew at only 1.7 % of M1. With the contact force along the wall normal
(numerics.wall_contact = normal, now the default) a CLI run with this test's settings gives
1.002 in the jump's frame and 0.972 in the fixed frame, toe at 0.33-0.59 m (median 0.454,
+0.037 m/s), tailgate outlet depth median 0.1345 m against Belanger's 0.1342 m, stored volume
0.168 -> 0.167 m^2, and the balance closes to 0.6 % of M1.
The bound below is the issue's target.

Marked slow (about 22-37 minutes on 2 cores): ``pytest -m slow -k hydraulic_jump``.
"""
import numpy as np
import pytest

from scoursph.figures.hydraulic_jump import plot_hydraulic_jump
from scoursph.io import read_log, read_snapshot, snapshot_count
from scoursph.post.depth import depth_profile, momentum_function_profile
from scoursph.post.sequent import sequent_depth_table
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import SCENES

H1, U1, H2_BELANGER, OUTLET_X = 0.03, 1.899, 0.1342, 2.0   # scene hydraulic_jump (Fr1 = 3.5)
END_TIME, START_UP = 10.0, 4.0                  # [s]


def mean_profiles(run, start_up, bins):
    """Time means over t >= start_up of the depth [m] and the momentum function [m^3/s^2]."""
    depths, momenta = [], []
    for index in range(snapshot_count(run)):
        ds = read_snapshot(run, index)
        if ds.attrs["time"] < start_up:
            continue
        w = ds.kind.values == 0
        x, z, u = ds.x.values[w], ds.z.values[w], ds.u.values[w]
        centres, depth, _ = depth_profile(x, z, u, bins, 0.0, ds.dx)
        pressure, velocity = momentum_function_profile(x, u, ds.p.values[w], ds.rho.values[w],
                                                       ds.mass.values[w], bins)
        depths.append(depth)
        momenta.append(pressure + velocity)
    return centres, np.nanmean(depths, axis=0), np.mean(momenta, axis=0)


@pytest.mark.slow
def test_sequent_depths_follow_belanger_and_the_toe_stays_inside(tmp_path, verification_dir):
    scene = load_scene(SCENES / "hydraulic_jump.yaml", [f"output.end_time={END_TIME}",
                                                       "output.interval=0.25"])
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "complete", summary.message
    table = sequent_depth_table(tmp_path, H1, H2_BELANGER, OUTLET_X, START_UP)
    log = read_log(tmp_path)
    centres, depth, momentum = mean_profiles(tmp_path, START_UP, np.arange(0, OUTLET_X + 1e-9, 0.05))
    print(f"toe after {START_UP} s [m]: median {table.toe_m.median():.3f}, range "
          f"{table.toe_m.min():.3f}-{table.toe_m.max():.3f}; toe speed median "
          f"{table.toe_speed_m_s.median():+.3f} m/s")
    if "outlet_depth_m" in log:
        late = log["t"] >= START_UP
        print(f"outlet depth after {START_UP} s [m]: median "
              f"{log['outlet_depth_m'][late].median():.4f} (Belanger h2: {H2_BELANGER})")
    print("time-mean momentum function [m^3/s^2] every 0.2 m:", np.round(momentum[::4], 4).tolist())
    print(table.round(4).to_string())
    print(f"measured / Belanger, median: jump frame {table.ratio_jump_frame.median():.3f}, "
          f"fixed frame {table.ratio_fixed_frame.median():.3f} ({len(table)} snapshots)")
    plot_hydraulic_jump(table, log, centres, depth, H1, H2_BELANGER, START_UP,
                        verification_dir / "hydraulic_jump_toe_and_depth.png",
                        "hydraulic_jump", f"tests (slow, {END_TIME:g} s)", momentum, U1)
    assert len(table) >= 10                 # a toe inside the domain in every counted snapshot
    assert table.toe_m.between(0.0, OUTLET_X).all()
    assert abs(table.ratio_jump_frame.median() - 1.0) < 0.05        # issue 4: within 5 %
