"""Dry granular column collapse, aspect ratio a = H_i / L_i = 1 (issue 5), dx = 5 mm.

Published 2-D references (docs/granular.md, "Dry column collapse, a = 1", lists what was
checked and where):
  - Balmforth & Kerswell 2005 (J. Fluid Mech. 538:399-428), abstract, checked: wide channels
    (L_f - L_i) / L_i ~ a^(0.9 +- 0.1), H_i / H_f ~ a^0.6; the prefactors depend on the
    material, so no single band exists for the paper's sand (phi = 41 deg).
  - Lube et al. 2005 (Phys. Rev. E 72:041301): (L_f - L_i) / L_i = 1.2 a for a < 1.8, and
    Lajeunesse et al. 2005 (Phys. Fluids 17:103302): about a. NOT VERIFIED: neither text was
    found in the sources searched. The band BAND = [1.0, 1.2] at a = 1 is kept as the
    comparison usually quoted for glass beads and sand, not as a checked number. The same
    holds for "H_f = H_i for a < 1.15" (Lube et al.).

What the model gives (docs/granular.md has the full table):
  - paper constants (phi = 41 deg, eta_max = 0.01 m^2/s, freezing on), the scene default:
    run-out 0.34 after 1 s and still creeping (0.27 L_i/s), H_f / H_i = 0.996. Eq. 4 sits on
    its cap below s_c = tau_y / (rho_g eta_max), about 32 1/s at mid-depth, above the
    collapse's shear rates (about sqrt(g / H_i) = 10 1/s). The freezing test "unyielded"
    (s < s_c) then holds for the moving wedge too, which is stopped whenever it stops
    accelerating: the face erodes layer by layer. The number depends on dx (0.24 at 10 mm,
    0.19 at 2.5 mm). The asserted bounds are a REGRESSION BOUND, not the published target.
  - the same rule with the cap raised to 1 m^2/s (s_c about 0.3 1/s): an inertial collapse
    that stops by 0.4 s. The deposit no longer depends on the cap (0.615 at 1 m^2/s, 0.623 at
    3 m^2/s; 0.566 and 0.567 at dx = 10 mm). Run-out 0.62 at phi = 41 deg, 0.75 at 30 deg and
    1.16 at 22 deg, the friction of glass beads: the band needs the lower angle (slow test).
"""
import numpy as np
import pytest

from scoursph.figures.granular_collapse import deposit, plot_collapse_deposit
from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.bank import sediment_by_pid

from ..conftest import run_scene_file

SCENE = "granular_column_collapse"
L_I, H_I, DX = 0.1, 0.1, 0.005
BAND = (1.0, 1.2)      # (L_f - L_i) / L_i at a = 1 as usually quoted: UNVERIFIED (docstring)
BAND_LABEL = "band usually quoted, 1.0-1.2 L_i\n(Lube, Lajeunesse 2005; unverified)"
# the scene's rule with the cap raised until the deposit no longer depends on it
CONVERGED_CAP = ("materials.sand.eta_max=1.0",)
PHI_SWEEP = (41, 30, 22)
EXPECTED_RUNOUT = {41: 0.615, 30: 0.751, 22: 1.156}   # measured, dx = 5 mm, t = 1 s


def snapshot_at(run, time):
    """Index of the snapshot nearest to time [s]."""
    times = [read_snapshot(run, k).attrs["time"] for k in range(snapshot_count(run))]
    return int(np.argmin(np.abs(np.array(times) - time)))


def ratios(run, index=-1, dx=DX):
    """(L_f - L_i) / L_i, H_f / H_i and time [s] of one snapshot."""
    snap = read_snapshot(run, index)
    front, height = deposit(snap, dx)
    return (front - L_I) / L_I, height / H_I, snap.attrs["time"]


def front_speed(run, dx=DX, since=0.5):
    """Mean front speed from t = since to the last snapshot [L_i/s]."""
    runout, _, time = ratios(run, -1, dx)
    earlier, _, time_earlier = ratios(run, snapshot_at(run, since), dx)
    return (runout - earlier) / (time - time_earlier)


def assert_mass_conserved(run):
    a, b = sediment_by_pid(read_snapshot(run, 0)), sediment_by_pid(read_snapshot(run, -1))
    assert np.array_equal(a["pid"], b["pid"]) and a["mass"].sum() == b["mass"].sum()


@pytest.fixture(scope="module")
def collapse(tmp_path_factory):
    """The scene as it stands: paper constants, freezing on (about 7 s on one thread)."""
    return run_scene_file(SCENE, tmp_path_factory.mktemp("column_collapse"))


def test_collapse_with_paper_constants_is_quasi_static(collapse, verification_dir):
    runout, height, time = ratios(collapse)
    creep = front_speed(collapse)
    print(f"paper constants, a = 1, t = {time:.2f} s: (L_f - L_i)/L_i = {runout:.3f} "
          f"(usual band {BAND[0]}-{BAND[1]}, unverified), H_f/H_i = {height:.3f}, "
          f"front still advancing at {creep:.2f} L_i/s")
    plot_collapse_deposit(
        collapse, verification_dir / "granular_column_collapse_deposit.png", L_I, H_I, BAND,
        BAND_LABEL, SCENE, "defaults: phi 41 deg, eta_max 0.01 m2/s, freezing on",
        title="dry column collapse, a = 1: paper constants (quasi-static, still creeping)",
        note=f"H_f/H_i {height:.3f}")
    # REGRESSION BOUNDS on the measured 0.338 and 0.996, not the published target
    assert abs(runout - 0.34) < 0.06
    assert height > 0.98
    # the deficiency docs/granular.md describes: far below the band, not at rest after 1 s
    assert runout < 0.5 * BAND[0] and creep > 0.1
    assert_mass_conserved(collapse)


def test_converged_cap_gives_an_inertial_collapse_that_stops(tmp_path_factory):
    """The same rule with the cap raised to 1 m^2/s (dx = 10 mm, about 15 s on one thread):
    the front is reached within 0.4 s and then stands still. eta_max = 3 m^2/s gives the same
    deposit (0.567 vs 0.566), so the cap no longer matters."""
    dx = 0.01
    run = run_scene_file(SCENE, tmp_path_factory.mktemp("column_collapse_cap1_dx10"),
                         (*CONVERGED_CAP, f"resolution.dx={dx}"))
    runout, height, _ = ratios(run, -1, dx)
    creep = front_speed(run, dx)
    print(f"eta_max = 1 m^2/s, dx = 10 mm: (L_f - L_i)/L_i = {runout:.3f}, "
          f"H_f/H_i = {height:.3f}, front speed after 0.5 s {creep:.3f} L_i/s")
    assert abs(runout - 0.566) < 0.05          # REGRESSION BOUND on the measured 0.566
    assert abs(creep) < 0.02                   # at rest (paper constants: 0.27 L_i/s)
    assert_mass_conserved(run)


@pytest.fixture(scope="module")
def converged_cap_runs(tmp_path_factory):
    runs = {}
    for phi in PHI_SWEEP:
        out = tmp_path_factory.mktemp(f"column_collapse_cap1_phi{phi}")
        runs[phi] = run_scene_file(SCENE, out, (*CONVERGED_CAP,
                                                f"materials.sand.friction_angle={phi}"))
    return runs


@pytest.mark.slow   # about 7 min on one thread (viscous time step of eta_max = 1 m^2/s)
def test_friction_angle_needed_for_the_band(converged_cap_runs, verification_dir):
    measured = {}
    for phi, run in converged_cap_runs.items():
        runout, height, time = ratios(run)
        creep = front_speed(run)
        measured[phi] = runout
        print(f"eta_max = 1 m^2/s, phi = {phi} deg, t = {time:.2f} s: "
              f"(L_f - L_i)/L_i = {runout:.3f}, H_f/H_i = {height:.3f}, "
              f"front speed after 0.5 s {creep:.3f} L_i/s")
        plot_collapse_deposit(
            run, verification_dir / f"granular_column_collapse_cap1_phi{phi}.png", L_I, H_I,
            BAND, BAND_LABEL, SCENE, f"eta_max 1 m2/s, phi {phi} deg, freezing on",
            title=f"dry column collapse, a = 1: converged cap, phi = {phi} deg",
            note=f"H_f/H_i {height:.3f}")
        assert abs(creep) < 0.02, phi          # at rest
        assert_mass_conserved(run)
    # REGRESSION BOUNDS on the measured values (docs/granular.md)
    for phi, value in EXPECTED_RUNOUT.items():
        assert abs(measured[phi] - value) < 0.06, phi
    # phi = 41 and 30 deg stay below the band; a glass-bead angle (22 deg) lands in it
    assert measured[41] < measured[30] < BAND[0] <= measured[22] <= BAND[1]
