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
    rng = np.random.default_rng(1)
    x = rng.uniform(0, 1, (200000, 2))
    is_a = rng.uniform(size=len(x)) < 0.3
    assert lacey_index(x, is_a, [0, 0], [1, 1], 10) == \
        pytest.approx(1.0, abs=0.03)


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
                      (2, 1), depth=1.0, velocities=v, rest_speed=0.05)
    assert s['lacey'] == [0.0, pytest.approx(2.0)]
    assert s['suspended'] == [0.0, 1.0]
    assert s['resting'] == [1.0, 0.0]
    assert s['mean_up'] == [pytest.approx(0.1), pytest.approx(1.1)]
    assert s['segregation'] == [pytest.approx(0.5), 0.0]
    assert s['layering'] == [0.0, 0.0]
    assert 'std_z' not in s


def test_layering_of_two_layers_a_thin_sheet_and_a_mixture():
    """Two equal uniform layers, A on top: sqrt(3) by hand (centroids H/2
    apart, sigma = H / sqrt(12)), whatever the thickness H or the height of
    the cloud; A below: -sqrt(3); alternating rows: about 0."""
    from sph_dem.mixing import layering_index
    n = 2000
    for H, base in ((1.0, 0.0), (0.05, 3.0)):
        y = base + (np.arange(n) + 0.5) * H / n
        is_a = y > base + 0.5 * H
        assert layering_index(y, is_a) == pytest.approx(np.sqrt(3), rel=1e-5)
        assert layering_index(y, ~is_a) == pytest.approx(-np.sqrt(3),
                                                         rel=1e-5)
        assert abs(layering_index(y, np.arange(n) % 2 == 0)) < 2e-3
