r"""Prescribed stirrer motions (paper section 6.6).

A stirrer is a rigid body whose motion is imposed
(:meth:`sph_dem.rigid_body.RigidBodies.prescribe`): each class here is a
callable ``motion(t) -> (velocity, angular_velocity)`` (two 3-vectors) with
a finite acceleration everywhere, since the acceleration enters the Adami
pressure of the stirrer's dummy particles. Any user function of time with
the same signature works too.

The power a stirrer puts into the fluid is :math:`P = \mathbf{F}\cdot
\mathbf{v} + \mathbf{T}\cdot\boldsymbol{\omega}` with the fluid's force and
torque on it (``F_members``, ``T_members``, negated). How far the fluid
turns with an impeller is :func:`swirl`; where along the blades the fluid
takes its torque, :func:`torque_by_radius`.
"""

import numpy as np


def smooth_ramp(s):
    """0 for s <= 0, 1 for s >= 1, and 3 s^2 - 2 s^3 between: a ramp
    whose derivative is continuous (no jump in acceleration)."""
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


class PaddleMotion:
    """A paddle translating along x back and forth between ``x_start`` and
    ``x_end`` (its centre), at ``speed``, starting at ``start`` [s].

    Each stroke accelerates from rest to ``speed`` and back to rest over
    ``ramp`` seconds at either end (smooth ramps), so the paddle reverses
    before it meets a wall and always ends a stroke exactly at its end
    point. A stroke of length L takes L / speed + ramp seconds.
    """

    def __init__(self, speed, x_start, x_end, start=1.0, ramp=0.2):
        if speed <= 0.0 or ramp <= 0.0:
            raise ValueError('PaddleMotion: speed and ramp must be positive, '
                             'got %r and %r.' % (speed, ramp))
        self.speed = speed
        self.length = abs(x_end - x_start)
        self.direction = np.sign(x_end - x_start)
        if self.length < speed * ramp:
            raise ValueError(
                'PaddleMotion: the stroke (%g m) is shorter than the ramps '
                'need (speed * ramp = %g m); lower speed or ramp.'
                % (self.length, speed * ramp))
        self.start = start
        self.ramp = ramp
        self.stroke_time = self.length / speed + ramp

    def speed_in_stroke(self, s):
        """Speed at time s into a stroke: up-ramp, cruise, down-ramp."""
        T, r = self.stroke_time, self.ramp
        return self.speed * min(smooth_ramp(s / r), smooth_ramp((T - s) / r))

    def __call__(self, t):
        tau = t - self.start
        if tau <= 0.0:
            return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
        stroke, s = divmod(tau, self.stroke_time)
        sign = self.direction * (1.0 if int(stroke) % 2 == 0 else -1.0)
        return (sign * self.speed_in_stroke(s), 0.0, 0.0), (0.0, 0.0, 0.0)


class RotatingImpeller:
    """An impeller turning about a fixed shaft along ``axis`` at ``rate``
    [rad/s], spun up smoothly over ``ramp`` seconds from ``start``."""

    def __init__(self, rate, axis=(0.0, 0.0, 1.0), start=0.0, ramp=0.5):
        axis = np.asarray(axis, float)
        if abs(np.linalg.norm(axis) - 1.0) > 1e-9:
            raise ValueError('RotatingImpeller: axis must be a unit vector, '
                             'got %r.' % (axis,))
        if ramp <= 0.0:
            raise ValueError('RotatingImpeller: ramp must be positive (the '
                             'spin-up time in seconds), got %r.' % (ramp,))
        self.rate = rate
        self.axis = axis
        self.start = start
        self.ramp = ramp

    def __call__(self, t):
        w = self.rate * smooth_ramp((t - self.start) / self.ramp)
        return (0.0, 0.0, 0.0), tuple(w * self.axis)


def stirrer_power(F_fluid_on_stirrer, T_fluid_on_stirrer, velocity, omega):
    """Power the stirrer puts into the fluid [W] (per unit depth in 2D):
    minus the rate of work of the fluid's force and torque on it."""
    return -(np.sum(np.asarray(F_fluid_on_stirrer) * velocity, axis=-1) +
             np.sum(np.asarray(T_fluid_on_stirrer) * omega, axis=-1))


def swirl(m, x, y, u, v, centre, r_min=0.0, r_max=np.inf):
    r"""Angular momentum and rotation rate about the axis along z through
    ``centre`` of the masses ``m`` at (x, y) moving at (u, v) whose distance
    r from the axis lies in ``r_min <= r < r_max``:

    .. math::
        L = \sum_a m_a (x'_a v_a - y'_a u_a), \qquad
        \Omega = L / \sum_a m_a r_a^2,

    with x' = x - x_c, y' = y - y_c: L in kg m^2/s (per unit depth in 2D),
    and Omega the rate of the rigid rotation that has the same angular
    momentum [rad/s]. Against an impeller's rate, Omega of the fluid inside
    its blades' circle says how far the fluid turns with it."""
    m, x, y, u, v = (np.asarray(a, float) for a in (m, x, y, u, v))
    dx, dy = x - centre[0], y - centre[1]
    r2 = dx * dx + dy * dy
    inside = (r2 >= r_min * r_min) & (r2 < r_max * r_max)
    L = float(np.sum((m * (dx * v - dy * u))[inside]))
    inertia = float(np.sum((m * r2)[inside]))
    return L, (L / inertia if inertia > 0.0 else 0.0)


def torque_by_radius(x, y, fx, fy, centre, edges):
    r"""Torque about the axis along z through ``centre`` of the forces
    (fx, fy) at (x, y), :math:`T = \sum (x' f_y - y' f_x)`, summed over the
    points whose distance from the axis lies in each band ``edges[i] <= r <
    edges[i + 1]`` [N m; per unit depth in 2D]; points outside the bands
    are left out. With the fluid's forces on an impeller's dummy particles,
    it says how much of the torque each stretch of its blades takes."""
    x, y, fx, fy = (np.asarray(a, float) for a in (x, y, fx, fy))
    dx, dy = x - centre[0], y - centre[1]
    band = np.searchsorted(edges, np.hypot(dx, dy), side='right') - 1
    inside = (band >= 0) & (band < len(edges) - 1)
    return np.bincount(band[inside], weights=(dx * fy - dy * fx)[inside],
                       minlength=len(edges) - 1)
