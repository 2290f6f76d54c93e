r"""Time-step limits (paper eq. 45, in dimensionally correct form).

.. math::
    \Delta t = \min\left(0.25 \frac{h}{c_0 + |U|},\;
    0.125 \frac{h^2}{\nu},\; 0.25 \sqrt{\frac{h}{|\mathbf{g}|}}\right)

The paper prints the viscous limit as :math:`0.125 h^2 \nu` and the body
force limit as :math:`0.25 \sqrt{h |g|}`; neither is a time.
"""

from math import sqrt, inf


def fluid_time_step_limits(h, c0, u_max=0.0, nu=0.0, g=0.0):
    """Return a dict of the acoustic (``cfl``), viscous (``viscous``) and
    body-force (``body_force``) limits; a missing physics gives ``inf``."""
    limits = {'cfl': 0.25 * h / (c0 + abs(u_max))}
    limits['viscous'] = 0.125 * h * h / nu if nu > 0.0 else inf
    limits['body_force'] = 0.25 * sqrt(h / abs(g)) if g != 0.0 else inf
    return limits


def describe_time_step(limits):
    """One line naming the chosen step and what limits it."""
    name = min(limits, key=limits.get)
    parts = ', '.join('%s %.3e s' % (k, v) for k, v in limits.items()
                      if v != inf)
    return 'time step %.4e s, limited by %s (%s)' % (limits[name], name, parts)
