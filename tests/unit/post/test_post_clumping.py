"""post.clumping: clumped particles and the water below the sand top, on a built snapshot
whose answer is known by construction."""
import numpy as np
import pandas as pd

from scoursph.post.clumping import clumping, nearest_distances

DX = 0.01


def snapshot_with_a_sunk_clump():
    # sand rows at z < 0 and water rows above, 20 columns; then two water particles put
    # 0.05 dx apart, 4.5 dx below the sand top, and one lone water particle 0.5 dx below it
    i, k = np.meshgrid(np.arange(20), np.arange(-8, 6), indexing="ij")
    x, z = (i.ravel() + 0.5) * DX, (k.ravel() + 0.5) * DX
    phase = (z < 0).astype(np.int8)
    extra_x = np.array([0.1, 0.1 + 0.05 * DX, 0.155])
    extra_z = np.array([-4.3 * DX, -4.3 * DX, -0.3 * DX])
    return pd.DataFrame({"x": np.r_[x, extra_x], "z": np.r_[z, extra_z],
                         "phase": np.r_[phase, np.zeros(3, np.int8)],
                         "kind": np.zeros(len(x) + 3, np.int8)})


def test_counts_the_clump_and_the_water_in_the_bed():
    counts = clumping(snapshot_with_a_sunk_clump(), DX)
    # the two clump members (0.05 dx apart; every lattice pair is at least 0.2 dx off the
    # extra particles and 1 dx apart otherwise); the lone particle is 0.8 dx below the
    # sand top (-0.5 dx), not more than 2 dx
    assert counts == {"water_clumped": 2, "sand_clumped": 0, "water_in_bed": 2,
                      "water_in_bed_clumped": 2}


def test_nearest_distances_wrap_across_a_periodic_x_only():
    # two points 0.02 m apart across the seam of a 0.4 m period, a third 0.3 m above one of
    # them: periodic in x the pair is nearest (0.02 m); without the period 0.3 m and 0.38 m;
    # z never wraps (0.3 m stays 0.3 m however tall the column)
    x = np.array([0.01, 0.39, 0.01])
    z = np.array([0.0, 0.0, 0.3])
    assert np.allclose(nearest_distances(x, z, period_x=0.4), [0.02, 0.02, 0.3], atol=1e-12)
    assert np.allclose(nearest_distances(x, z), [0.3, 0.38, 0.3], atol=1e-12)
