"""The observed order of convergence from three resolutions."""

import numpy as np

from sph_dem.analysis import observed_order

SPACINGS = (1 / 4, 1 / 5, 1 / 6)   # dx / D at D/dx = 4, 5, 6


def test_three_second_order_solutions_give_order_two_and_the_limit():
    # f = 3 + 0.5 h^2: 3.03125, 3.02, 3.0138889; the refinement ratios
    # (1.25, 1.2) differ, so p is not log((f1 - f2) / (f2 - f3)) / log(r).
    values = [3 + 0.5 * h ** 2 for h in SPACINGS]
    assert abs(values[0] - 3.03125) < 1e-12
    p, limit = observed_order(SPACINGS, values)
    assert abs(p - 2.0) < 1e-8
    assert abs(limit - 3.0) < 1e-10


def test_first_order_solutions_decreasing_towards_the_limit():
    # f = 1 - 2 h: 0.5, 0.6, 0.6667.
    p, limit = observed_order(SPACINGS, [1 - 2 * h for h in SPACINGS])
    assert abs(p - 1.0) < 1e-8
    assert abs(limit - 1.0) < 1e-10


def test_oscillating_or_diverging_solutions_have_no_order():
    # Oscillating: the differences change sign. Diverging: they grow
    # (0.1 then 0.2), while any p > 0 makes them shrink.
    for values in ([1.0, 1.2, 1.1], [1.0, 1.1, 1.3]):
        p, limit = observed_order(SPACINGS, values)
        assert np.isnan(p) and np.isnan(limit)
