r"""Fully resolved fluid-body coupling (paper section 4, eq. 40).

An immersed rigid body carries dummy particles: the layers of its member
particles within the kernel support of its surface
(:func:`sph_dem.geometry.solid_body`). To the fluid they are Adami wall
particles (:class:`sph_dem.walls.AdamiWallState`) that move with the body,
:math:`\mathbf{v} = \mathbf{v}_{cm} + \boldsymbol{\omega}\times\mathbf{r}`,
and whose pressure is extrapolated with the body's acceleration at the
particle,

.. math::
    \mathbf{a} = \mathbf{a}_{cm} + \boldsymbol{\alpha}\times\mathbf{r} +
    \boldsymbol{\omega}\times(\boldsymbol{\omega}\times\mathbf{r})

(set by :class:`sph_dem.rigid_body.RigidBodies`; the published code drops
:math:`\boldsymbol{\alpha}\times\mathbf{r}`). They are sources of the fluid's
continuity and momentum equations. :class:`FluidForceOnBody` gives each dummy
particle the reaction of what it exerts on the fluid, so the fluid-body
exchange conserves momentum exactly; the bodies sum these member forces into
their force and torque.

**Implicit dummy acceleration.** The dummy pressure depends on the body's
acceleration, which depends on the force that the pressure makes: taken
explicitly from the previous step, this loop amplifies itself when the
dummy layer's share of fluid outweighs the body (light bodies, coarse
resolutions; a body of 0.1 times the fluid density blew up within 40 steps
at D/dx = 8). The dependence is linear, :math:`\partial p_d/\partial
\mathbf{a}_d = -\bar{\mathbf{x}}_d` with :math:`\bar{\mathbf{x}}_d =
\sum_f\rho_f\mathbf{x}_{df}W_{df}/\sum_f W_{df}`, and the force on the
dummy particle changes by :math:`\mathbf{G}_d\,\delta p_d` with
:math:`\mathbf{G}_d = -m_d\sum_f m_f\nabla_d W_{df}/\rho_d^2`.
:class:`FluidForceOnBody` stores both vectors (``xbar_*``, ``gp_*``) and
:meth:`sph_dem.rigid_body.RigidBodies.sum_forces` solves the body's
translational and rotational accelerations together with them (a 6 x 6
system per body; the change of :math:`\rho_d` with :math:`p_d` is neglected).
"""

from pysph.sph.equation import Equation

from .fluid import VISCOUS_ETA


class FluidForceOnBody(Equation):
    r"""Force of the fluid on a body's dummy particle *d* (eq. 40 plus the
    viscous and artificial-viscous parts): minus the force that *d* exerts
    on each fluid particle *f* through :class:`sph_dem.fluid.
    PressureGradient`, :class:`sph_dem.fluid.LaminarViscosityGhost` and
    :class:`sph_dem.fluid.MonaghanArtificialViscosity`,

    .. math::
        \mathbf{F}_d = -m_d \sum_f m_f \left[\left(\frac{p_d}{\rho_d^2} +
        \frac{p_f}{\rho_f^2} + \Pi_{df}\right)\nabla_d W_{df} +
        \frac{4\nu}{\rho_d + \rho_f}\frac{\mathbf{x}_{df}\cdot\nabla_d
        W_{df}}{|\mathbf{x}_{df}|^2 + \eta h^2}(\mathbf{v}_f -
        \mathbf{v}^g_d)\right]

    (:math:`\nabla_d W_{df} = -\nabla_f W_{fd}`, so each pair's forces are
    equal and opposite). ``nu = 0`` or ``alpha = 0`` drop their term at
    compile time. Adds to ``fx, fy, fz``; the group must first zero them
    (:class:`sph_dem.contact.DEMBodyForce`). Also sums the sensitivities
    :math:`\bar{\mathbf{x}}_d` and :math:`\mathbf{G}_d` of the implicit
    dummy acceleration (module docstring), with ``wij`` from
    :class:`sph_dem.walls.AdamiWallState`. With ``r0`` > 0, also the
    reaction of :class:`sph_dem.walls.BoundaryRepulsion` on the fluid
    particles nearer than ``r0``,

    .. math::
        \mathbf{F}_d \mathrel{+}= \sum_{f:\, r_{df} < r_0} m_f\, c_0^2
        \left(1 - \frac{r_{df}}{r_0}\right)^2
        \frac{\mathbf{x}_{df}}{r_0\, r_{df}}.
    """

    def __init__(self, dest, sources, nu=0.0, alpha=0.0, c0=0.0,
                 eta=VISCOUS_ETA, r0=0.0):
        self.nu = nu
        self.alpha = alpha
        self.c0 = c0
        self.eta = eta
        self.r0 = r0
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_xbar_x, d_xbar_y, d_xbar_z, d_gp_x,
                   d_gp_y, d_gp_z):
        d_xbar_x[d_idx] = 0.0
        d_xbar_y[d_idx] = 0.0
        d_xbar_z[d_idx] = 0.0
        d_gp_x[d_idx] = 0.0
        d_gp_y[d_idx] = 0.0
        d_gp_z[d_idx] = 0.0

    def loop(self, d_idx, s_idx, d_m, d_p, d_rho, d_ug, d_vg, d_wg, d_fx,
             d_fy, d_fz, d_wij, d_xbar_x, d_xbar_y, d_xbar_z, d_gp_x, d_gp_y,
             d_gp_z, s_m, s_p, s_rho, s_u, s_v, s_w, DWIJ, XIJ, VIJ, WIJ,
             R2IJ, HIJ, RHOIJ1, EPS, RIJ):
        rhod = d_rho[d_idx]
        rhof = s_rho[s_idx]
        mdmf = d_m[d_idx] * s_m[s_idx]
        if d_wij[d_idx] > 1e-14:
            wf = rhof * WIJ / d_wij[d_idx]
            d_xbar_x[d_idx] += wf * XIJ[0]
            d_xbar_y[d_idx] += wf * XIJ[1]
            d_xbar_z[d_idx] += wf * XIJ[2]
        d_gp_x[d_idx] += -mdmf * DWIJ[0] / (rhod * rhod)
        d_gp_y[d_idx] += -mdmf * DWIJ[1] / (rhod * rhod)
        d_gp_z[d_idx] += -mdmf * DWIJ[2] / (rhod * rhod)
        pdf = d_p[d_idx] / (rhod * rhod) + s_p[s_idx] / (rhof * rhof)
        if self.alpha > 0.0:
            vdotx = VIJ[0] * XIJ[0] + VIJ[1] * XIJ[1] + VIJ[2] * XIJ[2]
            if vdotx < 0.0:
                pdf += (-self.alpha * self.c0 * HIJ * vdotx /
                        (R2IJ + EPS) * RHOIJ1)
        d_fx[d_idx] += -mdmf * pdf * DWIJ[0]
        d_fy[d_idx] += -mdmf * pdf * DWIJ[1]
        d_fz[d_idx] += -mdmf * pdf * DWIJ[2]
        if self.nu > 0.0:
            xdotdw = DWIJ[0] * XIJ[0] + DWIJ[1] * XIJ[1] + DWIJ[2] * XIJ[2]
            visc = (-mdmf * 4.0 * self.nu * xdotdw /
                    ((rhod + rhof) * (R2IJ + self.eta * HIJ * HIJ)))
            d_fx[d_idx] += visc * (s_u[s_idx] - d_ug[d_idx])
            d_fy[d_idx] += visc * (s_v[s_idx] - d_vg[d_idx])
            d_fz[d_idx] += visc * (s_w[s_idx] - d_wg[d_idx])
        if RIJ < self.r0 and RIJ > 1e-12:
            s = 1.0 - RIJ / self.r0
            rep = s_m[s_idx] * self.c0 * self.c0 * s * s / (self.r0 * RIJ)
            d_fx[d_idx] += rep * XIJ[0]
            d_fy[d_idx] += rep * XIJ[1]
            d_fz[d_idx] += rep * XIJ[2]


class SurfaceRepulsionReaction(Equation):
    r"""Reaction of :class:`sph_dem.walls.SurfaceRepulsion` on the body's
    outer member *b* that pushed each fluid particle *a*:

    .. math::
        \mathbf{F}_b \mathrel{+}= -\sum_{a:\,b\text{ nearest}}
        m_a\, a_{\mathrm{push},a}\,\mathbf{n}_b

    with :math:`a_{\mathrm{push},a}` the push the fluid particle received
    (``guard_a``, spring and damping). The fluid particle keeps the ``key``
    of its nearest surface particle (unique over all the scene's bodies),
    so each push has one reaction. Adds to ``fx, fy, fz`` after they are
    zeroed (:class:`sph_dem.contact.DEMBodyForce`).
    """

    def loop(self, d_idx, s_idx, d_key, d_fx, d_fy, d_fz, s_m, s_guard_a,
             s_guard_key, s_guard_nx, s_guard_ny, s_guard_nz):
        if s_guard_key[s_idx] == d_key[d_idx]:
            f = -s_m[s_idx] * s_guard_a[s_idx]
            d_fx[d_idx] += f * s_guard_nx[s_idx]
            d_fy[d_idx] += f * s_guard_ny[s_idx]
            d_fz[d_idx] += f * s_guard_nz[s_idx]
