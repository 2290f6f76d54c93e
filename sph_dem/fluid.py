r"""Weakly-compressible SPH terms for the fluid (paper section 2, eqs. 8-12).

Sign conventions follow PySPH: ``XIJ = x_a - x_b``, ``VIJ = v_a - v_b`` and
``DWIJ`` is the gradient of :math:`W_{ab}` with respect to :math:`x_a`.

Every momentum term *adds* to ``au, av, aw``; :class:`PressureGradient`
zeroes them in ``initialize`` and so must come first in its group (the scheme
guarantees this).

Re-used from PySPH, because they are exactly the paper's formulas:

- :class:`ContinuityEquation` is
  :class:`pysph.sph.wc.transport_velocity.ContinuityEquation` (eq. 8).
- :class:`LaminarViscosity` is :class:`pysph.sph.wc.viscosity.LaminarViscosity`
  (Morris et al. 1997, fluid-fluid pairs), used with ``eta = VISCOUS_ETA``.

The viscous terms regularise :math:`1/r^2` as :math:`1/(r^2 + \eta h^2)`.
PySPH's customary :math:`\eta = 0.01` lowers the viscosity felt between
nearest neighbours by about 1 % at every resolution (``h = dx``), an error
that does not converge away: in the Poiseuille benchmark it leaves a 0.6 %
error at ``dx = 1/60`` and 1.0 % at ``dx = 1/20`` (measured). ``eta = 1e-3``
only guards against coincident particles and brings those errors to 0.07 %
and 0.4 %.
"""

from pysph.sph.equation import Equation
from pysph.sph.wc.transport_velocity import ContinuityEquation
from pysph.sph.wc.viscosity import LaminarViscosity

__all__ = [
    'ContinuityEquation', 'LaminarViscosity', 'LinearEOS', 'PressureGradient',
    'LaminarViscosityGhost', 'MonaghanArtificialViscosity', 'BodyForce',
    'DensityDiffusion', 'VISCOUS_ETA',
]

VISCOUS_ETA = 1e-3


class DensityDiffusion(Equation):
    r"""Density diffusion of delta-SPH (Molteni & Colagrossi 2009, eq. 9)
    with the hydrostatic correction of Fourtakas et al. (2019, eq. 14),
    added to the continuity equation between fluid particles.

    .. math::
        \frac{d\rho_a}{dt} \mathrel{+}= \delta h c_0 \sum_b 2\left[
        (\rho_a - \rho_b) - \frac{\rho_0\, \mathbf{g}\cdot\mathbf{x}_{ab}}
        {c_0^2}\right] \frac{\mathbf{x}_{ab}\cdot\nabla_a W_{ab}}
        {|\mathbf{x}_{ab}|^2 + 0.01 h^2} \frac{m_b}{\rho_b}

    The second term is the density difference of the hydrostatic state
    under the linear EOS, so a fluid at rest is left untouched while the
    checkerboard pressure noise that grows at tank corners is damped.
    Not in the paper; ``delta = 0`` leaves it out of the scheme.
    """

    def __init__(self, dest, sources, delta, c0, rho0, gx=0.0, gy=0.0,
                 gz=0.0):
        self.delta = delta
        self.c0 = c0
        self.rho0 = rho0
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def loop(self, d_idx, s_idx, d_rho, s_rho, s_m, d_arho, XIJ, DWIJ,
             R2IJ, EPS, HIJ):
        gdotx = self.gx * XIJ[0] + self.gy * XIJ[1] + self.gz * XIJ[2]
        drho = (d_rho[d_idx] - s_rho[s_idx] -
                self.rho0 * gdotx / (self.c0 * self.c0))
        xdotdw = XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2]
        d_arho[d_idx] += (self.delta * HIJ * self.c0 * 2.0 * drho * xdotdw /
                          (R2IJ + EPS) * s_m[s_idx] / s_rho[s_idx])


class LinearEOS(Equation):
    r"""Linear equation of state (eq. 12).

    .. math::
        p_a = K \left(\frac{\rho_a}{\rho_0} - 1\right), \qquad
        K = \rho_0 c_0^2

    with the artificial sound speed :math:`c_0 = 10\, V_{max}`.
    """

    def __init__(self, dest, sources, rho0, c0):
        self.rho0 = rho0
        self.K = rho0 * c0 * c0
        super().__init__(dest, sources)

    def loop(self, d_idx, d_rho, d_p):
        d_p[d_idx] = self.K * (d_rho[d_idx] / self.rho0 - 1.0)


class PressureGradient(Equation):
    r"""Symmetric pressure gradient of the momentum equation (eq. 9).

    .. math::
        \frac{d\mathbf{v}_a}{dt} = -\sum_b m_b \left(\frac{p_a}{\rho_a^2} +
        \frac{p_b}{\rho_b^2}\right) \nabla_a W_{ab}

    Sources are fluid and wall (ghost) particles; ghost particles carry the
    Adami pressure and density set by :class:`sph_dem.walls.AdamiWallState`.
    Zeroes the accelerations: it must be the first momentum term of a group.
    """

    def initialize(self, d_idx, d_au, d_av, d_aw):
        d_au[d_idx] = 0.0
        d_av[d_idx] = 0.0
        d_aw[d_idx] = 0.0

    def loop(self, d_idx, s_idx, d_p, d_rho, d_au, d_av, d_aw,
             s_m, s_p, s_rho, DWIJ):
        rhoa = d_rho[d_idx]
        rhob = s_rho[s_idx]
        pab = d_p[d_idx] / (rhoa * rhoa) + s_p[s_idx] / (rhob * rhob)
        mb = s_m[s_idx]
        d_au[d_idx] += -mb * pab * DWIJ[0]
        d_av[d_idx] += -mb * pab * DWIJ[1]
        d_aw[d_idx] += -mb * pab * DWIJ[2]


class LaminarViscosityGhost(Equation):
    r"""Morris et al. (1997) laminar viscosity against wall/body particles,
    with the no-slip ghost velocity of Adami et al. (2012), eq. 23.

    .. math::
        \frac{d\mathbf{v}_a}{dt} = \sum_w \frac{4 \nu m_w}{\rho_a + \rho_w}
        \frac{\mathbf{x}_{aw}\cdot\nabla_a W_{aw}}{|\mathbf{x}_{aw}|^2 +
        \eta h^2} (\mathbf{v}_a - \mathbf{v}^g_w),
        \qquad \mathbf{v}^g_w = 2\mathbf{v}_w - \tilde{\mathbf{v}}_w

    Same formula as :class:`LaminarViscosity`; PySPH's version uses the wall
    particle's own velocity, which gives a partial slip at the wall, so this
    one reads the ghost velocity ``ug, vg, wg`` instead.
    """

    def __init__(self, dest, sources, nu, eta=VISCOUS_ETA):
        self.nu = nu
        self.eta = eta
        super().__init__(dest, sources)

    def loop(self, d_idx, s_idx, s_m, d_rho, s_rho, d_u, d_v, d_w,
             d_au, d_av, d_aw, s_ug, s_vg, s_wg, DWIJ, XIJ, R2IJ, HIJ):
        xdotdw = DWIJ[0] * XIJ[0] + DWIJ[1] * XIJ[1] + DWIJ[2] * XIJ[2]
        tmp = (s_m[s_idx] * 4.0 * self.nu * xdotdw /
               ((d_rho[d_idx] + s_rho[s_idx]) *
                (R2IJ + self.eta * HIJ * HIJ)))
        d_au[d_idx] += tmp * (d_u[d_idx] - s_ug[s_idx])
        d_av[d_idx] += tmp * (d_v[d_idx] - s_vg[s_idx])
        d_aw[d_idx] += tmp * (d_w[d_idx] - s_wg[s_idx])


class MonaghanArtificialViscosity(Equation):
    r"""Monaghan (1992) artificial viscosity (eqs. 10-11), constant sound
    speed.

    .. math::
        \frac{d\mathbf{v}_a}{dt} = -\sum_b m_b \Pi_{ab} \nabla_a W_{ab},
        \quad
        \Pi_{ab} = \begin{cases} \dfrac{-\alpha c_0 \mu_{ab}}{\bar\rho_{ab}}
        & \mathbf{v}_{ab}\cdot\mathbf{x}_{ab} < 0 \\ 0 & \text{otherwise}
        \end{cases}, \quad
        \mu_{ab} = \frac{h\, \mathbf{v}_{ab}\cdot\mathbf{x}_{ab}}
        {|\mathbf{x}_{ab}|^2 + 0.01 h^2}

    PySPH's ``MonaghanArtificialViscosity`` zeroes the acceleration and needs
    a per-particle sound speed array; with a constant :math:`c_0` neither is
    wanted, so this is our own.
    """

    def __init__(self, dest, sources, alpha, c0):
        self.alpha = alpha
        self.c0 = c0
        super().__init__(dest, sources)

    def loop(self, d_idx, s_idx, s_m, d_au, d_av, d_aw,
             VIJ, XIJ, HIJ, R2IJ, RHOIJ1, EPS, DWIJ):
        vdotx = VIJ[0] * XIJ[0] + VIJ[1] * XIJ[1] + VIJ[2] * XIJ[2]
        piab = 0.0
        if vdotx < 0.0:
            muab = HIJ * vdotx / (R2IJ + EPS)
            piab = -self.alpha * self.c0 * muab * RHOIJ1
        mb = s_m[s_idx]
        d_au[d_idx] += -mb * piab * DWIJ[0]
        d_av[d_idx] += -mb * piab * DWIJ[1]
        d_aw[d_idx] += -mb * piab * DWIJ[2]


class BodyForce(Equation):
    r"""Constant body force per unit mass (gravity or a driving force),
    :math:`d\mathbf{v}_a/dt \mathrel{+}= \mathbf{g}`.

    Added in ``post_loop`` so that it survives the zeroing done by
    :class:`PressureGradient`.
    """

    def __init__(self, dest, sources, gx=0.0, gy=0.0, gz=0.0):
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_au, d_av, d_aw):
        d_au[d_idx] += self.gx
        d_av[d_idx] += self.gy
        d_aw[d_idx] += self.gz
