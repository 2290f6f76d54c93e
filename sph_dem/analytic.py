"""Closed-form solutions the examples and tests compare against."""

import numpy as np


def poiseuille_series(y, t, F, nu, L, n_terms=200):
    r"""Start-up of body-force driven flow between plates at y = 0 and L
    (Morris, Fox & Zhu 1997, eq. 21, with the sign the print drops):

    .. math::
        u(y,t) = \frac{F}{2\nu} y (L - y) - \sum_{n=0}^{\infty}
        \frac{4 F L^2}{\nu \pi^3 (2n+1)^3}
        \sin\left(\frac{(2n+1)\pi y}{L}\right)
        \exp\left(-\frac{(2n+1)^2 \pi^2 \nu t}{L^2}\right)

    The sum is the sine series of the steady parabola, so u(y, 0) = 0.
    """
    y = np.asarray(y, dtype=float)
    k = 2 * np.arange(n_terms) + 1.0
    terms = (4 * F * L * L / (nu * np.pi ** 3 * k ** 3) *
             np.sin(np.outer(y, k) * np.pi / L) *
             np.exp(-k * k * np.pi ** 2 * nu * t / (L * L)))
    return F / (2 * nu) * y * (L - y) - terms.sum(axis=1)


def hydrostatic_pressure(y, rho0, g, H):
    """Pressure of fluid at rest with its free surface at y = H."""
    return rho0 * g * (H - np.asarray(y, dtype=float))
