"""Submerged sediment slopes (issue 5): one steeper than the friction angle fails, one clearly
milder holds; the capped viscosity alone cannot hold the mild one (why freezing is needed).

Criterion (infinite cohesionless Mohr-Coulomb slope): stable iff slope angle < phi = 41 deg;
the cohesion chi = 10 Pa only holds faces below 9 mm (one particle). Scenes
config/scenes/sediment_slope_{steep,mild}.yaml: banks of 60 and 25 deg, 0.08 m high on a
0.02 m bed layer, under 0.2 m of water, dx = 0.01 m.
"""
import numpy as np
import pytest

from scoursph.io import read_snapshot
from scoursph.post import bank
from scoursph.post.bank import displacement, sediment_by_pid
from scoursph.run import run_scene
from scoursph.scene import load_scene, settings_of

from ..conftest import SCENES

DX, FLOOR, TOP, PHI_DEG = 0.01, 0.02, 0.1, 41.0


def face_angle(snapshot) -> float:
    return bank.face_angle(snapshot, DX, FLOOR, TOP)


def run(tmp_path_factory, name, *overrides):
    out = tmp_path_factory.mktemp(name)
    scene = load_scene(SCENES / f"{name}.yaml", list(overrides))
    assert run_scene(scene, out, progress=False).status == "complete"
    return read_snapshot(out, 0), read_snapshot(out, -1)


@pytest.fixture(scope="module")
def steep(tmp_path_factory):
    return run(tmp_path_factory, "sediment_slope_steep")


@pytest.fixture(scope="module")
def mild(tmp_path_factory):
    return run(tmp_path_factory, "sediment_slope_mild")


def test_mild_slope_holds(mild):
    first, last = mild
    moved = displacement(first, last)
    print(f"25 deg: largest displacement {moved.max() / DX:.3f} dx in 1.5 s, "
          f"face {face_angle(first):.1f} -> {face_angle(last):.1f} deg")
    assert moved.max() < 0.5 * DX          # holds: nothing moves half a particle (measured 0.35)


def test_steep_slope_fails(steep):
    first, last = steep
    moved = displacement(first, last)
    print(f"60 deg: largest displacement {moved.max() / DX:.2f} dx, "
          f"{int((moved > 0.5 * DX).sum())} of {moved.size} moved > 0.5 dx in 1.5 s, "
          f"face {face_angle(first):.1f} -> {face_angle(last):.1f} deg")
    # fails: the face slumps by more than a particle (measured 1.5 dx, 31 particles; the mild
    # slope: 0.35 dx, none) and flattens (measured 56.3 -> 45.2 deg in 1.5 s)
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    assert face_angle(last) < face_angle(first) - 4.0


def test_sediment_mass_conserved_on_slopes(steep, mild):
    for first, last in (steep, mild):
        a, b = sediment_by_pid(first), sediment_by_pid(last)
        assert np.array_equal(a["pid"], b["pid"]) and a["mass"].sum() == b["mass"].sum()


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured with the Shields surface test (the default): "
                   "the 60 deg bank stops at 47.9 deg after 5 s (42.5-44.2 with the strain-rate "
                   "test); a surface particle re-freezes once its own acceleration is inside "
                   "the Coulomb cone (docs/granular.md)")
def test_collapsed_steep_slope_relaxes_to_the_friction_angle(tmp_path_factory):
    first, last = run(tmp_path_factory, "sediment_slope_steep", "output.end_time=5.0",
                      "output.interval=0.5")
    angle = face_angle(last)
    print(f"60 deg bank after 5 s: face {angle:.1f} deg (phi = {PHI_DEG} deg)")
    assert abs(angle - PHI_DEG) < 6.0    # angle of repose = phi within 6 deg (measured 42.5, 44.2)


@pytest.mark.slow
def test_capped_viscosity_alone_does_not_hold_the_mild_slope(tmp_path_factory):
    first, last = run(tmp_path_factory, "sediment_slope_mild",
                      "materials.sand.freeze_unyielded=false")
    moved = displacement(first, last)
    print(f"25 deg without freezing: largest displacement {moved.max() / DX:.1f} dx, face "
          f"{face_angle(last):.1f} deg")
    assert moved.max() > 5.0 * DX          # measured 12.6 dx in 1.5 s: it flows out flat


def bank_over_60_s(tmp_path_factory, name, label):
    """Displacements [m] of a bank's particles over 60 s and its face angles (printed)."""
    first, last = run(tmp_path_factory, name, "output.end_time=60.0", "output.interval=10.0")
    moved = displacement(first, last)
    print(f"{label}, 60 s: largest displacement {moved.max() / DX:.3f} dx, "
          f"{int((moved > 0.5 * DX).sum())} of {moved.size} moved > 0.5 dx, "
          f"face {face_angle(first):.1f} -> {face_angle(last):.1f} deg")
    return moved, face_angle(first), face_angle(last)


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured: one of 197 particles moved 0.544 dx in "
                   "60 s (face 23.1 -> 23.5 deg); the target is 0.5 dx (docs/granular.md)")
def test_mild_slope_holds_for_60_s(tmp_path_factory):
    # mobile-bed issue, section 1: a submerged 25 deg bank (phi = 41 deg) does not creep
    # beyond 0.5 dx in 60 s with the scene defaults
    moved, _, _ = bank_over_60_s(tmp_path_factory, "sediment_slope_mild", "25 deg")
    assert moved.max() < 0.5 * DX


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured with the Shields surface test (the default): "
                   "the face goes 45.0 -> 43.1 deg in 60 s (40.7 with the strain-rate test; "
                   "the test asks for 4 deg), 20 of 154 particles beyond 0.5 dx; the slumping "
                   "face re-freezes early (docs/granular.md)")
def test_50_degree_slope_fails(tmp_path_factory):
    # 9 deg above the friction angle: the face must slump (more than a particle, 15 of the
    # bank's particles beyond 0.5 dx, as for the 60 deg bank) and flatten by 4 deg in 60 s
    moved, before, after = bank_over_60_s(tmp_path_factory, "sediment_slope_50deg", "50 deg")
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    assert after < before - 4.0


# -- resting sediment (materials.<sand>.skip_resting, sph/resting_sediment.py) ----------------
SKIP_RESTING = "materials.sand.skip_resting=true"


@pytest.fixture(scope="module")
def steep_resting(tmp_path_factory):
    return run(tmp_path_factory, "sediment_slope_steep", SKIP_RESTING)


@pytest.fixture(scope="module")
def mild_resting(tmp_path_factory):
    return run(tmp_path_factory, "sediment_slope_mild", SKIP_RESTING)


def test_slopes_keep_their_verdicts_when_resting_sediment_is_skipped(steep, mild, steep_resting,
                                                                     mild_resting):
    """Leaving the resting bed out of the step changes neither verdict (the criteria of the
    two tests above), and the steep face slumps to the same angle within 1 deg."""
    moved = displacement(*mild_resting)
    assert moved.max() < 0.5 * DX
    moved = displacement(*steep_resting)
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    full, skipped = face_angle(steep[1]), face_angle(steep_resting[1])
    print(f"60 deg slope after 1.5 s: face {full:.2f} deg computing every particle, "
          f"{skipped:.2f} deg skipping the resting ones")
    assert abs(full - skipped) < 1.0
    for first, last in (steep_resting, mild_resting):
        a, b = sediment_by_pid(first), sediment_by_pid(last)
        assert np.array_equal(a["pid"], b["pid"]) and a["mass"].sum() == b["mass"].sum()


BED_LOAD = "materials.sand.surface_transport=bed_load"


def test_slopes_keep_their_verdicts_with_the_bed_load_surface(tmp_path_factory, steep):
    """surface_transport: bed_load changes nothing under water at rest (the Shields test holds
    the surface layer, which keeps the full static test): the mild bank holds and the steep
    one fails by the criteria above, and its face slumps to the same angle within 1 deg
    (measured 48.2 deg both ways). With the static test along the water's direction for the
    held surface too, the steep bank held (56.3 -> 56.9 deg, 5 particles beyond 0.5 dx)."""
    mild_bed_load = run(tmp_path_factory, "sediment_slope_mild", BED_LOAD)
    steep_bed_load = run(tmp_path_factory, "sediment_slope_steep", BED_LOAD)
    assert displacement(*mild_bed_load).max() < 0.5 * DX
    moved = displacement(*steep_bed_load)
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    assert abs(face_angle(steep[1]) - face_angle(steep_bed_load[1])) < 1.0


BED_CONTACT = ("numerics.bed_continuity=normal", "materials.sand.static_test=bed_contact")


def test_slopes_keep_their_verdicts_with_the_bed_contact_static_test(tmp_path_factory):
    """static_test: bed_contact (T21's bed set with the bed-load surface) leaves out of a held
    surface particle's static test the push into the bed. The mild bank still holds (the
    criterion above: measured 0.42 dx in 1.5 s) and the steep one still fails, more slowly: by
    the criteria above at 5 s rather than 1.5 s (measured 1.20 dx, 20 particles beyond 0.5 dx,
    face 56.3 -> 48.1 deg in 5 s; at 1.5 s 0.89 dx, 8 particles, 51.5 deg; with the whole |a|
    1.50 dx, 34 particles, 46.6 deg in 5 s)."""
    mild = run(tmp_path_factory, "sediment_slope_mild", BED_LOAD, *BED_CONTACT)
    assert displacement(*mild).max() < 0.5 * DX
    steep = run(tmp_path_factory, "sediment_slope_steep", BED_LOAD, *BED_CONTACT,
                "output.end_time=5.0", "output.interval=0.5")
    moved = displacement(*steep)
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    assert face_angle(steep[1]) < face_angle(steep[0]) - 4.0


IMPULSE = "materials.sand.static_release=impulse"


@pytest.mark.slow
def test_slopes_keep_their_verdicts_with_the_impulse_release(tmp_path_factory):
    """static_release: impulse (sph/release_impulse.py) with the bed-contact set: a held grain
    over the limit leaves its pocket once the load's excess has carried it d50 / 2. The mild
    bank still holds (measured 0.39 dx in 1.5 s); the steep one still fails, more slowly: by
    the criteria above at 10 s, not at 5 s (measured 1.29 dx, 23 particles beyond 0.5 dx, face
    56.3 -> 48.4 deg in 10 s; at 5 s 1.00 dx, 14, 51.2 deg; without the option 1.20 dx, 20,
    48.1 deg at 5 s)."""
    mild = run(tmp_path_factory, "sediment_slope_mild", BED_LOAD, *BED_CONTACT, IMPULSE)
    assert displacement(*mild).max() < 0.5 * DX
    steep = run(tmp_path_factory, "sediment_slope_steep", BED_LOAD, *BED_CONTACT, IMPULSE,
                "output.end_time=10.0", "output.interval=0.5")
    moved = displacement(*steep)
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    assert face_angle(steep[1]) < face_angle(steep[0]) - 4.0


# -- T21's bed set (the sand material and numerics of t21_scour.yaml) ------------------------
T21_BED = settings_of(SCENES / "t21_scour.yaml", ["materials.sand", "numerics"])


def test_the_t21_bed_set_holds_the_mild_bank_only_with_its_face_grains_in_the_bed(
        tmp_path_factory):
    """On the lattice's 25 deg face every step corner carries a particle with c = 0.50-0.51
    (Eq. 3 without itself), below c2: with ``freeze_above: c2`` it is no part of the freezing
    rule's bed and, under T21's multiphase pair, slides down the face as Eq. 6's fluid
    (measured 1.1 dx in 1 s, 2.0 dx and 16 particles beyond 0.5 dx in 60 s; with the paper's
    pressure term and continuity 0.37 dx; in 1.5 s 1.24 dx). With ``freeze_above: c1`` it
    belongs to the bed and takes the static test: nothing moves 0.5 dx (measured 0.28 dx in
    1.5 s, 0.41 dx in 60 s: ``benchmarks/bank_verdicts.py``)."""
    c1 = run(tmp_path_factory, "sediment_slope_mild", *T21_BED, "materials.sand.freeze_above=c1")
    c2 = run(tmp_path_factory, "sediment_slope_mild", *T21_BED, "materials.sand.freeze_above=c2")
    print(f"25 deg bank, T21's bed set, 1.5 s: largest displacement "
          f"{displacement(*c1).max() / DX:.3f} dx (c1), {displacement(*c2).max() / DX:.3f} dx (c2)")
    assert displacement(*c1).max() < 0.5 * DX
    assert displacement(*c2).max() > 0.5 * DX


@pytest.mark.slow
def test_the_t21_bed_set_with_its_face_grains_in_the_bed_fails_the_steep_bank(tmp_path_factory):
    """``freeze_above: c1`` with T21's bed set: the 60 deg bank fails by the criteria above,
    more slowly than with c2 (measured: met at 7 s; 1.20 dx, 15 particles beyond 0.5 dx, face
    56.3 -> 47.7 deg at 10 s)."""
    steep = run(tmp_path_factory, "sediment_slope_steep", *T21_BED,
                "materials.sand.freeze_above=c1", "output.end_time=10.0", "output.interval=0.5")
    moved = displacement(*steep)
    assert moved.max() > 1.0 * DX and (moved > 0.5 * DX).sum() >= 15
    assert face_angle(steep[1]) < face_angle(steep[0]) - 4.0
