"""Guards for bad input and a watchdog for runs that go unstable.

Input checks raise ``ValueError`` naming the parameter and the fix; they are
called from schemes and examples before any particles are made or kernels
compiled. The watchdog runs after steps and raises :class:`SimulationUnstable`
when a particle array holds NaN or a particle leaves the domain; the
application then keeps the outputs written so far.
"""

import numpy as np

from .geometry import whole_multiples


class SimulationUnstable(RuntimeError):
    """Raised by :class:`Watchdog` when a run must stop."""


def require_positive(name, value, fix=''):
    if not (value is not None and np.isfinite(value) and value > 0.0):
        raise ValueError('%s must be a positive number, got %r. %s'
                         % (name, value, fix))


def require_non_negative(name, value, fix=''):
    if not (value is not None and np.isfinite(value) and value >= 0.0):
        raise ValueError('%s must be zero or positive, got %r. %s'
                         % (name, value, fix))


def require_whole_cells(name, value, dx, lengths, fix=''):
    """The option ``name`` (``value``) sets the spacing ``dx``; each of the
    scene's ``lengths`` must be a whole number of spacings."""
    if not whole_multiples(lengths, dx):
        raise ValueError('%s = %r gives dx = %g m, and the lengths %s m are '
                         'not whole multiples of it. %s'
                         % (name, value, dx, [float(v) for v in lengths], fix))


def require_choice(name, value, choices):
    if value not in choices:
        raise ValueError('%s must be one of %s, got %r.'
                         % (name, ', '.join(map(repr, choices)), value))


def require_inside(name, lo, hi, box_lo, box_hi, fix=''):
    """Check that the box [lo, hi] lies inside [box_lo, box_hi] (per axis)."""
    lo, hi = np.atleast_1d(lo), np.atleast_1d(hi)
    box_lo, box_hi = np.atleast_1d(box_lo), np.atleast_1d(box_hi)
    if np.any(lo < box_lo) or np.any(hi > box_hi):
        raise ValueError(
            '%s spans %s..%s, outside the tank %s..%s. %s'
            % (name, lo.tolist(), hi.tolist(), box_lo.tolist(),
               box_hi.tolist(), fix))


class Watchdog:
    """Stops a run that has gone unstable.

    Parameters
    ----------
    bounds : dict
        ``{array_name: (lo, hi)}`` with ``lo`` and ``hi`` sequences of length
        ``dim``: a real particle of that array outside the box has escaped.
    props : sequence
        Properties checked for NaN/inf in every array.
    every : int
        Check every so many steps (and always at the end of a run). A step
        that goes wild can make the neighbour search fail in the very next
        step, so the default checks every step; it costs a few numpy passes.
    """

    def __init__(self, bounds, props=('x', 'y', 'z', 'u', 'v', 'w', 'rho'),
                 every=1):
        self.bounds = bounds
        self.props = props
        self.every = every

    def check(self, particles, t):
        for pa in particles:
            real = pa.tag == 0
            for prop in self.props:
                if prop not in pa.properties:
                    continue
                values = pa.get(prop)[real]
                if not np.all(np.isfinite(values)):
                    bad = np.count_nonzero(~np.isfinite(values))
                    raise SimulationUnstable(
                        '%d non-finite values of %r in %r at t = %.6g s: the '
                        'run went unstable; try a smaller --timestep.'
                        % (bad, prop, pa.name, t))
            if 'contact_overflow' in pa.properties and \
                    np.any(pa.contact_overflow[real]):
                raise SimulationUnstable(
                    'a sphere of %r has more simultaneous contacts than its '
                    '%d tangential-history slots at t = %.6g s: raise '
                    'ContactModel(n_slots=...).'
                    % (pa.name, pa.stride.get('tng_id', 0), t))
            if pa.name in self.bounds:
                lo, hi = self.bounds[pa.name]
                for axis, (a, b) in zip('xyz', zip(lo, hi)):
                    c = pa.get(axis)[real]
                    out = np.count_nonzero((c < a) | (c > b))
                    if out:
                        raise SimulationUnstable(
                            '%d particles of %r left the domain along %s '
                            '(%g..%g) at t = %.6g s.' % (out, pa.name, axis,
                                                         a, b, t))

    def __call__(self, solver):
        if solver.count % self.every == 0:
            self.check(solver.particles, solver.t + solver.dt)


class FluidWatch:
    """Stops a run whose fluid volume drifts or whose fluid enters a body.

    Every ``every`` steps: the fluid volume from density, sum of m / rho
    over real particles, must stay within ``volume_bound`` of its start,
    and no fluid particle may lie inside the bodies ``inside``: a list of
    ``(rigid_bodies, body, inside, centre)`` as for
    :func:`sph_dem.analysis.count_inside_body` (``rigid_bodies`` a
    :class:`~sph_dem.rigid_body.RigidBodies`). Records the largest volume
    change and count seen in ``volume_change`` and ``inside_count``.
    """

    checkpoint_state = ('volume0', 'volume_change', 'inside_count')

    def __init__(self, fluid, inside=(), volume_bound=0.01, every=50):
        self.fluid = fluid
        self.inside = list(inside)
        self.volume_bound = volume_bound
        self.every = every
        self.volume0 = self.volume()
        self.volume_change = 0.0
        self.inside_count = 0

    def volume(self):
        f = self.fluid
        real = f.tag == 0
        return float(np.sum(f.m[real] / f.rho[real]))

    def __call__(self, solver, t):
        if solver.count % self.every:
            return
        from .analysis import count_inside_body
        change = abs(self.volume() / self.volume0 - 1.0)
        self.volume_change = max(self.volume_change, change)
        if change > self.volume_bound:
            raise SimulationUnstable(
                'the fluid volume (from density) changed by %.2f %% at t = '
                '%.4g s (bound %g %%): the fluid is being compressed; raise '
                'the sound speed or lower the stirrer speed.'
                % (100 * change, t, 100 * self.volume_bound))
        for bodies, body, inside, centre in self.inside:
            n = count_inside_body(self.fluid, bodies.array, body, inside,
                                  centre)
            self.inside_count = max(self.inside_count, n)
            if n:
                raise SimulationUnstable(
                    '%d fluid particles inside body %d of %r at t = %.4g s.'
                    % (n, body, bodies.array.name, t))
