"""Mixing metrics on hand-built configurations."""

import numpy as np
import pytest

from sph_dem.mixing import (dispersion, lacey_index, mixing_series,
                            resting_fraction, segregation_index,
                            suspended_fraction)


def _grid(n_side, per_cell, dim=2):
    """per_cell particles at the centre of each of n_side^dim unit cells."""
    axes = [np.arange(n_side) + 0.5] * dim
    centres = np.stack(np.meshgrid(*axes, indexing='ij'), -1).reshape(-1, dim)
    return np.repeat(centres, per_cell, axis=0)


@pytest.mark.parametrize('dim', [2, 3])
def test_lacey_is_zero_when_every_cell_is_pure(dim):
    x = _grid(4, 10, dim)
    is_a = x[:, 0] < 2.0          # left half A, right half B
    assert lacey_index(x, is_a, [0] * dim, [4] * dim, 4) == 0.0


def test_lacey_is_one_for_a_random_mixture():
    """200,000 particles, 30 % A at random, on 100 cells: N / (N - 1) =
    1.000005 by hand (relabelling_spread), whose spread over relabellings is
    7.5e-5 (measured, 200 draws); this draw reads 1.0000505."""
    rng = np.random.default_rng(1)
    x = rng.uniform(0, 1, (200000, 2))
    is_a = rng.uniform(size=len(x)) < 0.3
    assert lacey_index(x, is_a, [0, 0], [1, 1], 10) == \
        pytest.approx(200000 / 199999, abs=3e-4)


def test_lacey_by_hand():
    # Two cells of 4: cell 0 holds 3 A, cell 1 holds 1 A; p = 1/2.
    x = np.array([[0.25, 0.5]] * 4 + [[0.75, 0.5]] * 4)
    is_a = np.array([1, 1, 1, 0, 1, 0, 0, 0], bool)
    variance = (4 * 0.25 ** 2 + 4 * 0.25 ** 2) / 8
    s0, sr = 0.25, 0.25 / 4
    assert lacey_index(x, is_a, [0, 0], [1, 1], [2, 1]) == \
        pytest.approx((s0 - variance) / (s0 - sr))


def test_lacey_needs_both_populations():
    with pytest.raises(ValueError, match='both populations'):
        lacey_index(np.zeros((3, 2)), [True] * 3, [0, 0], [1, 1], 2)


def test_lacey_refuses_cells_of_one_particle():
    # Four particles, each alone in its cell: S_R^2 = S_0^2, the index 0/0.
    x = np.array([[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]])
    with pytest.raises(ValueError, match='fewer cells'):
        lacey_index(x, [True, False, True, False], [0, 0], [1, 1], 2)


def test_mixing_series_needs_a_rest_speed_with_velocities():
    x = np.zeros((1, 4, 2))
    with pytest.raises(ValueError, match='rest_speed'):
        mixing_series(x, [True, False] * 2, 0.1, [0, 0], [1, 1], 2, 1.0,
                      velocities=x)


def test_dispersion_suspension_and_segregation():
    x = np.array([[0.0, 0.1], [2.0, 0.1], [0.0, 1.0], [2.0, 1.0]])
    std, mean = dispersion(x)
    np.testing.assert_allclose(std, [1.0, 0.45])
    np.testing.assert_allclose(mean, [1.0, 0.55])
    # Radius 0.1: the two at y = 0.1 rest on the floor.
    assert suspended_fraction(x[:, 1], 0.1) == 0.5
    # A bed two particles high (one resting on the other, both still), one
    # particle settling at 0.3 m/s and one drifting at 0.01 m/s alone in the
    # fluid: two of four at rest, though only one touches the floor.
    bed = np.array([[0.0, 0.1], [0.0, 0.3], [1.0, 0.5], [2.0, 0.5]])
    v = np.array([[0.0, 0.0], [0.001, 0.0], [0.0, -0.3], [0.0, -0.01]])
    assert suspended_fraction(bed[:, 1], 0.1) == pytest.approx(3 / 4)
    assert resting_fraction(bed, v, 0.1, 0.05) == pytest.approx(2 / 4)
    # Lifted 0.02 (two tenths of a radius) off the floor, the bed floats.
    assert resting_fraction(bed + [0.0, 0.02], v, 0.1, 0.05) == 0.0
    # Raised by 0.011, the top particle is beyond 0.1 R = 0.01 of the lower
    # one and does not rest; with a clearance of 0.12 R it does.
    top = bed.copy()
    top[1, 1] += 0.011
    assert resting_fraction(top, v, 0.1, 0.05) == pytest.approx(1 / 4)
    assert resting_fraction(top, v, 0.1, 0.05, clearance=0.12) == \
        pytest.approx(2 / 4)
    is_a = np.array([True, True, False, False])
    assert segregation_index(x, is_a, 0.9) == pytest.approx(1.0)
    assert segregation_index(x, [True, False, False, True], 0.9) == 0.0


def test_mixing_series_follows_a_segregated_bed_lifted_into_a_mixture():
    """Record 0: A resting in the left cell, B in the right (Lacey 0,
    nothing suspended, all at rest); record 1: both cells exactly half A,
    everything lifted by 1 and rising (all suspended, none at rest). An
    ordered mixture beats a random one: sigma^2 = 0 gives
    M = s0 / (s0 - s0 / 2) = 2 with 2 particles a cell."""
    bed = np.array([[0.25, 0.1], [0.25, 0.1], [0.75, 0.1], [0.75, 0.1]])
    mixed = bed[[0, 2, 1, 3]] + [0.0, 1.0]
    is_a = np.array([True, True, False, False])
    v = np.zeros((2, 4, 2))
    v[1, :, 1] = 0.5            # all lifted at 0.5 m/s
    s = mixing_series(np.stack([bed, mixed]), is_a, 0.1, (0, 0), (1, 2),
                      (2, 1), depth=1.0, velocities=v, rest_speed=0.05,
                      relabel_draws=0)
    assert s['lacey'] == [0.0, pytest.approx(2.0)]
    assert s['suspended'] == [0.0, 1.0]
    assert s['resting'] == [1.0, 0.0]
    assert s['mean_up'] == [pytest.approx(0.1), pytest.approx(1.1)]
    assert s['segregation'] == [pytest.approx(0.5), 0.0]
    assert s['layering'] == [0.0, 0.0]
    assert 'std_z' not in s
    assert 'lacey_relabelled_sd' not in s
    # Relabelled, 2 A among 4 in two cells of 2: 2 of the 6 labellings are
    # pure (M = 0), 4 put one A in each cell (M = 2), in either record:
    # mean 4/3 = N / (N - 1), sd sqrt(16/6 - 16/9) = 0.9428.
    s = mixing_series(np.stack([bed, mixed]), is_a, 0.1, (0, 0), (1, 2),
                      (2, 1), depth=1.0, relabel_draws=4000)
    assert s['lacey_relabelled_sd'] == [pytest.approx(0.9428, rel=0.03)] * 2


def test_layering_of_two_layers_a_thin_sheet_and_a_mixture():
    """Two equal uniform layers, A on top: sqrt(3) by hand (centroids H/2
    apart, sigma = H / sqrt(12)), whatever the thickness H or the height of
    the cloud; A below: -sqrt(3); alternating rows: -sqrt(12 / (n^2 - 1)),
    about 0."""
    from sph_dem.mixing import layering_index
    n = 2000
    for H, base in ((1.0, 0.0), (0.05, 3.0)):
        y = base + (np.arange(n) + 0.5) * H / n
        is_a = y > base + 0.5 * H
        assert layering_index(y, is_a) == pytest.approx(np.sqrt(3), rel=1e-5)
        assert layering_index(y, ~is_a) == pytest.approx(-np.sqrt(3),
                                                         rel=1e-5)
        # Alternating rows, A one spacing below B: -(H / n) / sigma with
        # sigma = H sqrt(n^2 - 1) / (n sqrt(12)).
        assert layering_index(y, np.arange(n) % 2 == 0) == pytest.approx(
            -np.sqrt(12.0 / (n * n - 1)), rel=1e-9)


def test_relabelling_gives_lacey_mean_n_over_n_minus_1_for_any_cells():
    """Random relabellings of 54 particles, 27 in A: the Lacey index's mean
    is N / (N - 1) = 54 / 53 by hand, on cells evenly filled and on cells
    of 2 to 28 particles alike."""
    from sph_dem.mixing import relabelling_spread
    is_a = np.arange(54) < 27
    even = _grid(3, 6)                                # 9 cells of 6
    uneven = np.repeat(np.array([[0.5, 0.5], [1.5, 0.5], [2.5, 0.5],
                                 [0.5, 1.5], [1.5, 1.5]]),
                       [28, 12, 8, 4, 2], axis=0)
    for x in (even, uneven):
        mean, sd = relabelling_spread(
            lambda a: lacey_index(x, a, [0, 0], [3, 3], 3), is_a,
            draws=20000)
        # 20000 draws: the mean's standard error is sd / 141 (sd < 0.5).
        assert mean == pytest.approx(54 / 53, abs=4 * sd / 141)
        assert 0.05 < sd < 0.5


def test_relabelling_gives_layering_sd_by_hand_for_any_heights():
    """sqrt(N / (N - 1) (1 / n_A + 1 / n_B)): 0.2747 for 27 and 27, 0.3134
    for 40 and 14 (N = 54), about a mean of 0, for uniform and for bunched
    heights alike."""
    from sph_dem.mixing import (layering_chance_sd, layering_index,
                                relabelling_spread)
    rng = np.random.default_rng(3)
    for y in (rng.uniform(0, 1, 54), np.r_[np.zeros(50), np.ones(4)]):
        for n_a, expected in ((27, 0.27472), (40, 0.31345)):
            is_a = np.arange(54) < n_a
            mean, sd = relabelling_spread(
                lambda a: layering_index(y, a), is_a, draws=20000)
            assert layering_chance_sd(n_a, 54 - n_a) == pytest.approx(
                expected, abs=5e-6)
            # 20000 draws: the sd's relative standard error is 0.5 %.
            assert sd == pytest.approx(expected, rel=0.02)
            assert abs(mean) < 4 * sd / 141
