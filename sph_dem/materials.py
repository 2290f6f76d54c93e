r"""Materials and the pair properties of Hertz-Mindlin contact.

.. math::
    \frac{1}{E^*} = \frac{1-\nu_i^2}{E_i} + \frac{1-\nu_j^2}{E_j}, \quad
    \frac{1}{G^*} = \frac{2-\nu_i}{G_i} + \frac{2-\nu_j}{G_j}, \quad
    \frac{1}{R^*} = \frac{1}{R_i} + \frac{1}{R_j}, \quad
    \frac{1}{m^*} = \frac{1}{m_i} + \frac{1}{m_j}

with :math:`G = E / (2 (1 + \nu))`; a plane wall has infinite radius and
mass, so there :math:`R^* = R_i` and :math:`m^* = m_i`. The contact loops
evaluate these per pair (:mod:`sph_dem.contact`).
"""

from dataclasses import dataclass
from functools import lru_cache
from math import log, pi, sqrt

from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from . import contact
from .validation import require_non_negative, require_positive


@dataclass(frozen=True)
class Material:
    """An elastic solid: Young's modulus E [Pa], Poisson ratio nu, density
    rho [kg/m^3]."""
    E: float
    nu: float
    rho: float = 0.0

    def __post_init__(self):
        require_positive('E', self.E, 'Give Young\'s modulus in Pa.')
        if not 0.0 <= self.nu < 0.5:
            raise ValueError('nu (Poisson ratio) must be in [0, 0.5), got %r'
                             % (self.nu,))
        require_non_negative('rho', self.rho)

    @property
    def G(self):
        return self.E / (2.0 * (1.0 + self.nu))


def effective_modulus(a, b):
    """E* of two :class:`Material` s (the formula the contact loops use,
    :func:`sph_dem.contact.effective_modulus`)."""
    return contact.effective_modulus(a.E, a.nu, b.E, b.nu)


def hertz_contact_time(E_star, R_star, m_star, v):
    """Duration of an elastic Hertz impact at relative normal speed v."""
    return 2.868 * (m_star ** 2 / (R_star * E_star ** 2 * v)) ** 0.2


def pair_effective(radius, mass):
    """Effective radius R* and mass m* of every pair of the kinds of
    spheres (arrays ``radius``, ``mass``, one entry a kind), as matrices."""
    r_i, r_j = radius[:, None], radius[None, :]
    m_i, m_j = mass[:, None], mass[None, :]
    return r_i * r_j / (r_i + r_j), m_i * m_j / (m_i + m_j)


def pair_contact_times(E_star, radius, mass, v):
    """:func:`hertz_contact_time` of every pair of the kinds of spheres, as
    a matrix."""
    return hertz_contact_time(E_star, *pair_effective(radius, mass), v)


def hertz_max_overlap(E_star, R_star, m_star, v):
    return (15 * m_star * v ** 2 / (16 * E_star * R_star ** 0.5)) ** 0.4


def squeezed_row(radii, clearance, gap, particle, wall):
    r"""A row of spheres (or unit-depth disks) of ``radii`` pressed between
    two walls ``clearance`` apart, such as a prescribed stirrer's face at
    its turn and the tank wall, each contact engaging ``gap`` before the
    surfaces touch (:class:`sph_dem.body_contact.BodyContact`).

    The walls squeeze the row by
    :math:`s = \sum 2R_k + (n+1)\,g - \text{clearance}` whatever the force,
    and at rest one force :math:`F` runs through its :math:`n+1` elastic
    Hertz contacts, :math:`\sum_c (F/k_c)^{2/3} = s` with
    :math:`k_c = \tfrac43 E^*_c\sqrt{R^*_c}`.

    Returns ``(F, depths)``: the force [N, or N/m for disks] and each
    contact's depth from where it engages [m], wall first. Zero force when
    the row fits (:math:`s \le 0`). A depth beyond ``gap`` is an overlap
    of the surfaces."""
    radii = [float(r) for r in radii]
    e_pair = effective_modulus(particle, particle)
    e_wall = effective_modulus(particle, wall)
    stiffness = ([4.0 / 3.0 * e_wall * sqrt(radii[0])] +
                 [4.0 / 3.0 * e_pair * sqrt(a * b / (a + b))
                  for a, b in zip(radii, radii[1:])] +
                 [4.0 / 3.0 * e_wall * sqrt(radii[-1])])
    squeeze = 2.0 * sum(radii) + (len(radii) + 1) * gap - clearance
    if squeeze <= 0.0:
        return 0.0, [0.0] * len(stiffness)

    def depth(F):
        return sum((F / k) ** (2.0 / 3.0) for k in stiffness)

    F = brentq(lambda F: depth(F) - squeeze, 0.0,
               max(stiffness) * squeeze ** 1.5)
    return F, [(F / k) ** (2.0 / 3.0) for k in stiffness]


def _orderings(radii):
    """Each distinct ordering of the multiset ``radii`` once."""
    if len(radii) <= 1:
        yield tuple(radii)
        return
    for first in sorted(set(radii)):
        rest = list(radii)
        rest.remove(first)
        for tail in _orderings(rest):
            yield (first,) + tail


def worst_squeezed_row(sizes, clearance, gap, particle, wall, max_row=6):
    """The row of disks (or spheres) of radii among ``sizes``, in any order,
    that a :func:`squeezed_row` between walls ``clearance`` apart presses
    deepest beyond the contact ``gap``, among the rows of up to ``max_row``
    disks that fit there with their disks touching (to round-off: a row
    that just fits counts): a longer row cannot form, it is pushed apart
    sideways as the walls close.

    Returns ``(overlap, radii)``: the deepest contact's depth beyond the
    gap over the smaller radius at that contact (negative while the
    surfaces are apart; ``-1`` when no row is pressed at all), and that
    row's radii, wall first."""
    from itertools import combinations_with_replacement
    fits = clearance * (1.0 + 1e-9)
    worst, row = -1.0, ()
    n = 1
    while n <= max_row and 2.0 * n * min(sizes) <= fits:
        for combo in combinations_with_replacement(sorted(sizes), n):
            if 2.0 * sum(combo) > fits:
                continue
            for radii in _orderings(combo):
                F, depths = squeezed_row(radii, clearance, gap, particle,
                                         wall)
                if F == 0.0:
                    continue
                ends = (radii[0],) + tuple(map(min, radii, radii[1:])) + \
                    (radii[-1],)
                deepest = max((d - gap) / r for d, r in zip(depths, ends))
                if deepest > worst:
                    worst, row = deepest, tuple(radii)
        n += 1
    return worst, row


# ----------------------------------------------------------------------------
# Restitution

def _restitution_of(alpha):
    r"""Restitution of the dimensionless Hertz impact with damping

    .. math:: x'' = -\max(0,\; x^{3/2} + \alpha\, x^{1/4} x'),
              \quad x(0) = 0,\ x'(0) = 1,

    returned as the speed of separation. It does not depend on the impact
    speed, masses or moduli: every dimensional impact with
    :math:`F_n = k_n\delta^{3/2} + \alpha \sqrt{m^* k_n}\,\delta^{1/4}\dot\delta`
    reduces to it.
    """
    def rhs(t, s):
        x, v = max(s[0], 0.0), s[1]
        return [v, -max(0.0, x ** 1.5 + alpha * x ** 0.25 * v)]

    def back_at_zero(t, s):
        return s[0]
    back_at_zero.terminal = True
    back_at_zero.direction = -1
    sol = solve_ivp(rhs, (0.0, 50.0), [1e-12, 1.0], events=back_at_zero,
                    rtol=1e-11, atol=1e-13, max_step=0.01)
    return -sol.y_events[0][0][1]


@lru_cache(maxsize=None)
def hertz_damping_coefficient(e):
    r"""The dimensionless normal damping :math:`\alpha` that gives exactly
    the restitution ``e`` with the Hertz law with :math:`\delta^{1/4}`
    damping (Tsuji et al. 1992 form). Solved once numerically from
    :func:`_restitution_of`: the closed forms used by other codes
    (:math:`\beta = \ln e / \sqrt{\ln^2 e + \pi^2}` from the linear spring)
    give restitutions several per cent off the requested one.
    """
    if not 0.0 < e <= 1.0:
        raise ValueError('restitution must be in (0, 1], got %r' % (e,))
    if e == 1.0:
        return 0.0
    return brentq(lambda a: _restitution_of(a) - e, 0.0, 20.0, xtol=1e-12)


def tangential_damping_coefficient(e):
    r"""Tangential damping factor :math:`2\sqrt{5/6}\,|\beta|`,
    :math:`\beta = \ln e / \sqrt{\ln^2 e + \pi^2}` (Tsuji et al. 1992), so
    that :math:`\gamma_t = 2\sqrt{5/6}|\beta|\sqrt{m^* k_t}`."""
    if e >= 1.0:
        return 0.0
    beta = log(e) / sqrt(log(e) ** 2 + pi ** 2)
    return 2.0 * sqrt(5.0 / 6.0) * abs(beta)
