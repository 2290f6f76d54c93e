r"""Mixing and dispersion metrics of particle populations (paper section 6.7).

All functions take particle centres as an (n, dim) array and work in 2D
and 3D alike.

**Lacey mixing index** (Lacey 1954) of two populations on a grid of cells:
with :math:`p` the overall fraction of population A, :math:`c_k` its
fraction in cell *k* holding :math:`n_k` particles, and the particle-weighted
variance :math:`\sigma^2 = \sum_k n_k (c_k - p)^2 / \sum_k n_k`,

.. math::
    M = \frac{\sigma_0^2 - \sigma^2}{\sigma_0^2 - \sigma_r^2}, \qquad
    \sigma_0^2 = p(1 - p), \qquad \sigma_r^2 = \frac{p(1 - p)}{\bar n},

where :math:`\sigma_0^2` is the variance of a fully segregated state (every
cell pure), :math:`\sigma_r^2` that of a random mixture with
:math:`\bar n` particles a cell. M = 0 when segregated, 1 when randomly
mixed. Only occupied cells count.
"""

import numpy as np


def _cell_index(positions, lo, hi, cells):
    positions = np.atleast_2d(np.asarray(positions, float))
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    cells = np.broadcast_to(np.asarray(cells, int), lo.shape)
    k = np.floor((positions - lo) / (hi - lo) * cells).astype(int)
    k = np.clip(k, 0, cells - 1)
    return np.ravel_multi_index(tuple(k.T), tuple(cells))


def lacey_index(positions, is_a, lo, hi, cells):
    """Lacey mixing index of population A (``is_a`` True) against the rest,
    on ``cells`` cells per axis of the box [lo, hi]. Particles outside the
    box count in the nearest cell. ``is_a`` of shape (k, n) gives k
    labellings of the same particles at once (an array of k indices)."""
    is_a = np.asarray(is_a, bool)
    p = is_a.mean(axis=-1)
    if np.any((p == 0.0) | (p == 1.0)):
        raise ValueError('lacey_index: both populations must be present.')
    cell = _cell_index(positions, lo, hi, cells)
    n = np.bincount(cell)
    occupied = np.flatnonzero(n)
    n = n[occupied]
    if np.all(n == 1):
        raise ValueError('lacey_index: every occupied cell holds one '
                         'particle, so the index is 0/0; use fewer cells.')
    # A's count in each occupied cell, for each labelling (row).
    rows = is_a.reshape(-1, is_a.shape[-1])
    slot = np.arange(len(rows))[:, None] * occupied.size + np.searchsorted(
        occupied, cell)
    a = np.bincount(slot.ravel(), weights=rows.ravel().astype(float),
                    minlength=len(rows) * occupied.size)
    a = a.reshape(is_a.shape[:-1] + occupied.shape)
    variance = np.sum(n * (a / n - p[..., None]) ** 2, axis=-1) / n.sum()
    s0 = p * (1.0 - p)
    sr = s0 / n.mean()
    index = (s0 - variance) / (s0 - sr)
    return float(index) if index.ndim == 0 else index


def dispersion(positions):
    """Standard deviation of the positions along each axis and their mean
    (centre of mass of equal particles): ``(std, mean)``."""
    positions = np.atleast_2d(np.asarray(positions, float))
    return positions.std(axis=0), positions.mean(axis=0)


def suspended_fraction(heights, radius, floor=0.0, clearance=0.1):
    """Fraction of particles whose bottom is more than ``clearance`` times
    their radius above the floor. A particle resting on others in a bed
    counts here as off the floor: :func:`resting_fraction` tells it from one
    carried by the fluid."""
    heights = np.asarray(heights, float)
    radius = np.broadcast_to(np.asarray(radius, float), heights.shape)
    return float(np.mean(heights - radius - floor > clearance * radius))


def resting_fraction(positions, velocities, radius, rest_speed,
                     clearance=0.1, floor=0.0, up=1):
    """Fraction of particles at rest on the floor, directly or through
    other resting particles (a bed): slower than ``rest_speed``, with the
    bottom within ``clearance`` radii of the floor or of a resting
    particle's surface. Slowness alone does not tell: in the model's water
    a light particle settles slowly (density 1050, D/dx = 5: 0.037 m/s in
    still water, the artificial viscosity's doing, docs/stirred_tank.md),
    and one drifting alone in the fluid is not at rest."""
    x = np.atleast_2d(np.asarray(positions, float))
    speed = np.linalg.norm(np.atleast_2d(np.asarray(velocities, float)),
                           axis=1)
    radius = np.broadcast_to(np.asarray(radius, float), speed.shape)
    reach = clearance * radius
    slow = speed < rest_speed
    rest = slow & (x[:, up] - radius - floor <= reach)
    gap = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2) - \
        radius[:, None] - radius[None, :]
    while True:
        carried = slow & ~rest & np.any((gap <= reach[:, None]) &
                                        rest[None, :], axis=1)
        if not carried.any():
            return float(np.mean(rest))
        rest |= carried


def segregation_index(positions, is_a, length):
    """Distance between the centroids of population A and the rest, over
    ``length`` (e.g. the fluid depth): 0 when they share a centroid."""
    positions = np.atleast_2d(np.asarray(positions, float))
    is_a = np.asarray(is_a, bool)
    gap = positions[is_a].mean(axis=0) - positions[~is_a].mean(axis=0)
    return float(np.linalg.norm(gap) / length)


def layering_index(heights, is_a):
    r"""How far population A lies above the rest, on the scale of the cloud
    itself: :math:`(\bar y_A - \bar y_B) / \sigma_y`, with
    :math:`\sigma_y` the standard deviation of all the heights. It follows
    the cloud wherever it moves and however thin it spreads, which a Lacey
    grid of fixed cells does not. 0 for populations mixed in height,
    :math:`\sqrt{3}` for two equal uniform layers with A on top (the
    centroids are half the thickness H apart and :math:`\sigma_y =
    H/\sqrt{12}`), negative when A lies below; 0 for a cloud at one
    height."""
    heights = np.asarray(heights, float)
    is_a = np.asarray(is_a, bool)
    spread = heights.std()
    if spread == 0.0:
        return 0.0
    return float((heights[is_a].mean() - heights[~is_a].mean()) / spread)


def relabelling_spread(metric, is_a, draws=1000, seed=0):
    r"""Mean and standard deviation of ``metric(labels)`` over ``draws``
    random relabellings of the particles that keep the number in population
    A: what the metric reads for the same positions when chance alone
    decides the populations. A value within a standard deviation or two of
    that mean does not tell the state from a random mixture.

    Two are known exactly, for N particles, :math:`n_A` of them in A. The
    Lacey index's mean is :math:`N/(N - 1)` for any positions and cells
    (1.019 for 54 particles): with the cell counts fixed, a cell of
    :math:`n_k` holds a hypergeometric share of A, of variance
    :math:`p(1-p)(N-n_k)/(n_k(N-1))`, so that :math:`E\sigma^2 =
    p(1-p)(C-1)/(N-1)` over :math:`C` occupied cells, against
    :math:`\sigma_r^2 = p(1-p)C/N`. The layering index's standard
    deviation is :math:`\sqrt{N/(N-1)\,(1/n_A + 1/n_B)}` for any heights
    (0.2747 for 27 and 27), about a mean of 0."""
    values = [metric(a) for a in random_relabellings(is_a, draws, seed)]
    return float(np.mean(values)), float(np.std(values))


def layering_chance_sd(n_a, n_b):
    r"""The layering index's standard deviation over random relabellings
    of :math:`n_A + n_B = N` particles, whatever their heights
    (:func:`relabelling_spread`): :math:`\sqrt{N/(N-1)\,(1/n_A + 1/n_B)}`,
    0.2747 for 27 and 27. The difference of the two populations' mean
    heights over a random split has variance
    :math:`\sigma_y^2 N/(N-1)\,(1/n_A + 1/n_B)` (sampling without
    replacement), and the index divides it by :math:`\sigma_y`."""
    n = n_a + n_b
    return float(np.sqrt(n / (n - 1) * (1 / n_a + 1 / n_b)))


def random_relabellings(is_a, draws, seed=0):
    """``draws`` random permutations of the labels ``is_a``, as rows."""
    rng = np.random.default_rng(seed)
    is_a = np.asarray(is_a, bool)
    return rng.permuted(np.broadcast_to(is_a, (draws, is_a.size)), axis=1)


def mixing_series(positions, is_a, radius, lo, hi, cells, depth,
                  clearance=0.1, floor=0.0, up=1, velocities=None,
                  rest_speed=None, relabel_draws=500):
    """The metrics above for each record of ``positions`` (shape
    ``(n_records, n, dim)``): Lacey index on ``cells`` over [lo, hi],
    spreads and mean height (axis ``up``), suspended fraction, the
    segregation of population A over ``depth`` and its layering; with
    ``velocities`` (the same shape) the fraction resting on the floor or in
    a bed (:func:`resting_fraction`); and the standard deviation of the
    Lacey index over ``relabel_draws`` random relabellings of each record
    (``lacey_relabelled_sd``, to about 4 % with 500; their mean is
    N / (N - 1), :func:`relabelling_spread`; 0 leaves it out). Returns a
    dict of lists."""
    if velocities is not None and rest_speed is None:
        raise ValueError('mixing_series: velocities need rest_speed, the '
                         'speed below which a supported particle rests.')
    series = {k: [] for k in ('lacey', 'std_x', 'std_y', 'std_z', 'mean_up',
                              'suspended', 'resting', 'segregation',
                              'layering', 'lacey_relabelled_sd')}
    dim = np.shape(positions)[-1]
    for record, x in enumerate(positions):
        std, mean = dispersion(x)
        series['lacey'].append(lacey_index(x, is_a, lo, hi, cells))
        if relabel_draws:
            series['lacey_relabelled_sd'].append(float(np.std(lacey_index(
                x, random_relabellings(is_a, relabel_draws, record), lo, hi,
                cells))))
        for k, axis in enumerate('xyz'[:dim]):
            series['std_' + axis].append(float(std[k]))
        series['mean_up'].append(float(mean[up]))
        series['suspended'].append(suspended_fraction(
            x[:, up], radius, floor, clearance))
        if velocities is not None:
            series['resting'].append(resting_fraction(
                x, velocities[record], radius, rest_speed, clearance, floor,
                up))
        series['segregation'].append(segregation_index(x, is_a, depth))
        series['layering'].append(layering_index(x[:, up], is_a))
    return {k: v for k, v in series.items() if v}
