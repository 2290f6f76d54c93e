"""Guards for bad input and a watchdog for runs that go unstable.

Input checks raise ``ValueError`` naming the parameter and the fix; they are
called from schemes and examples before any particles are made or kernels
compiled. The watchdog runs after steps and raises :class:`SimulationUnstable`
when a particle array holds NaN or a particle leaves the domain; the
application then keeps the outputs written so far.
"""

import numpy as np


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
