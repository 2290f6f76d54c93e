r"""Adami et al. (2012) generalised wall boundary condition (paper eqs. 13-15).

Walls and immersed bodies (:mod:`sph_dem.coupling`) are layers of ghost
particles that fill the kernel support behind the fluid. Each step their
velocity and pressure are extrapolated from the neighbouring fluid, so that
the fluid sees no-slip and no-penetration at a wall that may move and
accelerate.

A wall particle array carries its own (prescribed) velocity ``u, v, w`` and
acceleration ``au, av, aw``, and the extrapolated ghost state
``ug, vg, wg``, ``p``, ``rho`` with the kernel sum ``wij``.
"""

from math import ceil

from compyle.api import declare
from pysph.sph.equation import Equation


class AdamiWallState(Equation):
    r"""Ghost velocity, pressure and density of wall particles from the fluid.

    Adami et al. (2012), eqs. 22-23 and 27-28 (paper eqs. 13-15):

    .. math::
        \tilde{\mathbf{v}}_w = \frac{\sum_f \mathbf{v}_f W_{wf}}{\sum_f W_{wf}},
        \qquad \mathbf{v}^g_w = 2\mathbf{v}_w - \tilde{\mathbf{v}}_w

    .. math::
        p_w = \frac{\sum_f p_f W_{wf} + (\mathbf{g} - \mathbf{a}_w)\cdot
        \sum_f \rho_f \mathbf{x}_{wf} W_{wf}}{\sum_f W_{wf}}, \qquad
        \rho_w = \rho_0 \left(\frac{p_w}{K} + 1\right)

    where :math:`\mathbf{a}_w` is the wall's own acceleration (``au, av, aw``
    of the wall array; zero for a fixed wall) and the density inverts the
    linear equation of state :class:`sph_dem.fluid.LinearEOS`.

    PySPH splits this into ``SetWallVelocity`` and ``SolidWallPressureBC``,
    which each zero and accumulate the same ``wij`` and so cannot share a
    group (the sum doubles). One equation does both in a single neighbour
    pass, which is correct in any grouping and saves a loop.
    """

    def __init__(self, dest, sources, rho0, c0, gx=0.0, gy=0.0, gz=0.0):
        self.rho0 = rho0
        self.K = rho0 * c0 * c0
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_p, d_ug, d_vg, d_wg, d_wij):
        d_p[d_idx] = 0.0
        d_ug[d_idx] = 0.0
        d_vg[d_idx] = 0.0
        d_wg[d_idx] = 0.0
        d_wij[d_idx] = 0.0

    def loop(self, d_idx, s_idx, d_p, d_ug, d_vg, d_wg, d_wij,
             d_au, d_av, d_aw, s_p, s_rho, s_u, s_v, s_w, WIJ, XIJ):
        gdotx = ((self.gx - d_au[d_idx]) * XIJ[0] +
                 (self.gy - d_av[d_idx]) * XIJ[1] +
                 (self.gz - d_aw[d_idx]) * XIJ[2])
        d_p[d_idx] += (s_p[s_idx] + s_rho[s_idx] * gdotx) * WIJ
        d_ug[d_idx] += s_u[s_idx] * WIJ
        d_vg[d_idx] += s_v[s_idx] * WIJ
        d_wg[d_idx] += s_w[s_idx] * WIJ
        d_wij[d_idx] += WIJ

    def post_loop(self, d_idx, d_p, d_rho, d_u, d_v, d_w,
                  d_ug, d_vg, d_wg, d_wij):
        if d_wij[d_idx] > 1e-14:
            d_p[d_idx] /= d_wij[d_idx]
            d_ug[d_idx] /= d_wij[d_idx]
            d_vg[d_idx] /= d_wij[d_idx]
            d_wg[d_idx] /= d_wij[d_idx]
        d_ug[d_idx] = 2.0 * d_u[d_idx] - d_ug[d_idx]
        d_vg[d_idx] = 2.0 * d_v[d_idx] - d_vg[d_idx]
        d_wg[d_idx] = 2.0 * d_w[d_idx] - d_wg[d_idx]
        d_rho[d_idx] = self.rho0 * (d_p[d_idx] / self.K + 1.0)


class BoundaryRepulsion(Equation):
    r"""No-penetration safeguard of fluid particles against wall particles
    (and body particles, with the scheme's ``body_guard='proximity'``)
    closer than :math:`r_0` (ours; not in the paper):

    .. math::
        \frac{d\mathbf{v}_a}{dt} \mathrel{+}= \sum_{w:\,r_{aw} < r_0}
        \frac{c_0^2}{r_0}\left(1 - \frac{r_{aw}}{r_0}\right)^2
        \frac{\mathbf{x}_{aw}}{r_{aw}}

    Adami's extrapolated pressure pushes fluid out of a wall only where the
    fluid's pressure is positive. Where it is about zero or negative, at a
    free surface meeting a wall or in the wake of a fast body, nothing
    stops fluid particles creeping into the wall: at 2-3 times the entry
    speed two particles sat 0.5-0.74 spacings inside the cylinder on its
    lee side, a paddle moving at 3 m/s took one into its trailing corner,
    and the 3D cube entry stopped on two particles crept into the side
    walls at the contact line. With the scheme's :math:`r_0 = 0.625 h`
    (0.75 spacings at h = 1.2 dx) the force is zero for fluid particles on
    their lattice spacing from the wall (1 dx or more from every wall
    particle) and begins for a particle at the wall's face between two wall
    particles (0.71 dx from both). With :math:`r_0 = h/2` it began only
    inside the face, where two wall particles' pushes along the wall cancel:
    a film running down a wall at 3 m/s paddle speed put a particle on the
    first wall layer's line at 2.8 s. The stiffness
    :math:`2c_0^2/r_0^2` keeps it stable at the acoustic time step.
    :class:`sph_dem.coupling.FluidForceOnBody` gives bodies its reaction.

    Its potential per wall particle is :math:`(c_0^2/3)(1 - r/r_0)^3`, so
    the barrier is finite: a fluid particle that crosses the first wall
    layer midway between two members, where their pushes lie along the
    wall, climbs :math:`2 (c_0^2/3)(1 - \Delta x/2r_0)^3`, that is
    :math:`0.025\,c_0^2` at :math:`r_0` = 0.75 spacings. Fluid in
    stronger tension can cross. After a slam in the stirred tank at
    :math:`c_0` = 41.6 m/s a particle at -249 kPa, :math:`0.14\,c_0^2`
    in :math:`p/\rho`, crossed the right wall so. With :math:`r_0` = one
    spacing (``repulsion=0.833`` at h = 1.2 dx) the barrier is
    :math:`0.083\,c_0^2`, and the same step passed (docs/stirred_tank.md).
    """

    def __init__(self, dest, sources, c0, r0):
        self.c0sq = c0 * c0
        self.r0 = r0
        super().__init__(dest, sources)

    def loop(self, d_idx, d_au, d_av, d_aw, XIJ, RIJ):
        if RIJ < self.r0 and RIJ > 1e-12:
            s = 1.0 - RIJ / self.r0
            f = self.c0sq * s * s / (self.r0 * RIJ)
            d_au[d_idx] += f * XIJ[0]
            d_av[d_idx] += f * XIJ[1]
            d_aw[d_idx] += f * XIJ[2]


class SurfaceRepulsion(Equation):
    r"""No-penetration safeguard of fluid particles against a body's
    surface (ours; not in the paper): a critically damped push along the
    surface's outward normal that acts only on fluid inside the surface,

    .. math::
        \frac{d\mathbf{v}_a}{dt} \mathrel{+}= \max\left(0,\,
        -k\,s_a - 2\sqrt{k}\,v_{n,a}\right) \mathbf{n}_b
        \quad (s_a < 0,\ r_{ab} < r_0), \qquad k = \frac{c_0^2}{r_0^2},

    .. math::
        s_a = \max_k\,(\mathbf{x}_a - \mathbf{x}_b)\cdot\mathbf{n}_{b,k}
        - d_b, \qquad v_{n,a} = (\mathbf{v}_a - \mathbf{v}_b)\cdot
        \mathbf{n}_b,

    with *b* the member of the body's outer layer nearest to *a*,
    :math:`\mathbf{n}_b` the outward normal of the body's surface there
    and :math:`d_b` the member's depth below the surface along it (``nx,
    ny, nz`` and ``depth``, :func:`sph_dem.geometry.add_surface_layer`;
    ``depth`` is zero deeper in). :math:`s_a` is the fluid particle's
    height above the surface's tangent plane. At an edge or a corner of a
    box two or three faces' nearest points are as near (``nx2``, ...,
    ``nz3``, zero elsewhere): the body there is the intersection of their
    half-spaces, and :math:`s_a` the largest height, with
    :math:`\mathbf{n}_b` that face's normal. One tangent plane there, that
    of either face, would put fluid above the other face, outside, below
    the plane: the floating box blew up at 1 s so.

    :class:`BoundaryRepulsion` pushes fluid that comes within
    :math:`r_0` of any body particle. On a curved, moving body the fluid's
    lattice does not fit the body's, fluid outside the surface comes that
    close all the time, and the reaction brakes the body: with it a
    density-500 cylinder entering water at D/dx = 20 penetrated 0.078 D RMS
    from BEM, 0.035 D without it (docs/validation.md). Here the surface is
    the body's own (``inside``), not its lattice fill, whose staircase
    corners stand out of a curved surface into the fluid. The push also
    needs the fluid particle within :math:`r_0` of *b*: any fluid particle
    that crosses the outer layer passes within 0.71 spacings of one of its
    members, inside :math:`r_0` = 0.75 spacings, while the fluid beside a
    member, on its lattice point one spacing away, is left alone.

    Its stiffness :math:`c_0^2/r_0^2` stops fluid running in at up to
    :math:`0.67 c_0` within half a spacing, and is stable at the acoustic
    time step. The damping is critical and never pulls: a particle pushed
    out leaves the surface without the spring's energy. An undamped spring
    gave that energy back: at D/dx = 50 and no artificial viscosity, a lone
    fluid particle in tension on the cylinder's upper side swung in and out
    of the surface, faster at each swing, ran 4 spacings into the body at
    48 m/s, and was thrown out of the tank at 62 m/s (docs/validation.md).
    Only the nearest outer member pushes, so that a fluid particle near
    several is pushed once. The loop finds it and keeps its estimate in the
    fluid's ``guard_*`` properties, ``guard_a`` the push;
    :class:`sph_dem.coupling.SurfaceRepulsionReaction` gives that member
    (known by its ``key``) the reaction.
    """

    def __init__(self, dest, sources, c0, r0):
        self.k = c0 * c0 / (r0 * r0)
        self.damping = 2.0 * c0 / r0
        self.r0 = r0
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_guard_r, d_guard_s, d_guard_key):
        d_guard_r[d_idx] = 1e30
        d_guard_s[d_idx] = 0.0
        d_guard_key[d_idx] = -1.0

    def loop(self, d_idx, s_idx, d_guard_r, d_guard_s, d_guard_vn,
             d_guard_nx, d_guard_ny, d_guard_nz, d_guard_key, s_nx, s_ny,
             s_nz, s_nx2, s_ny2, s_nz2, s_nx3, s_ny3, s_nz3, s_depth, s_key,
             XIJ, VIJ, RIJ):
        n = declare('matrix(9)')
        k = declare('int')
        if s_depth[s_idx] > 0.0 and RIJ < d_guard_r[d_idx]:
            d_guard_r[d_idx] = RIJ
            d_guard_key[d_idx] = s_key[s_idx]
            n[0], n[1], n[2] = s_nx[s_idx], s_ny[s_idx], s_nz[s_idx]
            n[3], n[4], n[5] = s_nx2[s_idx], s_ny2[s_idx], s_nz2[s_idx]
            n[6], n[7], n[8] = s_nx3[s_idx], s_ny3[s_idx], s_nz3[s_idx]
            # At an edge or a corner the body is the intersection of the
            # faces' half-spaces: the height is the largest over the planes.
            d_guard_s[d_idx] = -1e30
            for k in range(3):
                if n[3 * k] * n[3 * k] + n[3 * k + 1] * n[3 * k + 1] + \
                        n[3 * k + 2] * n[3 * k + 2] > 0.5:
                    height = (XIJ[0] * n[3 * k] + XIJ[1] * n[3 * k + 1] +
                              XIJ[2] * n[3 * k + 2] - s_depth[s_idx])
                    if height > d_guard_s[d_idx]:
                        d_guard_s[d_idx] = height
                        d_guard_nx[d_idx] = n[3 * k]
                        d_guard_ny[d_idx] = n[3 * k + 1]
                        d_guard_nz[d_idx] = n[3 * k + 2]
                        d_guard_vn[d_idx] = (VIJ[0] * n[3 * k] +
                                             VIJ[1] * n[3 * k + 1] +
                                             VIJ[2] * n[3 * k + 2])

    def post_loop(self, d_idx, d_au, d_av, d_aw, d_guard_r, d_guard_s,
                  d_guard_vn, d_guard_a, d_guard_nx, d_guard_ny, d_guard_nz):
        d_guard_a[d_idx] = 0.0
        if d_guard_s[d_idx] < 0.0 and d_guard_r[d_idx] < self.r0:
            d_guard_a[d_idx] = max(0.0, -self.k * d_guard_s[d_idx] -
                                   self.damping * d_guard_vn[d_idx])
            d_au[d_idx] += d_guard_a[d_idx] * d_guard_nx[d_idx]
            d_av[d_idx] += d_guard_a[d_idx] * d_guard_ny[d_idx]
            d_aw[d_idx] += d_guard_a[d_idx] * d_guard_nz[d_idx]


def wall_layers(kernel, hdx):
    """Number of ghost layers that cover the kernel support: at least 3.

    The support radius is ``kernel.radius_scale * hdx * dx``; a fluid
    particle half a spacing from the wall sees ``radius_scale * hdx - 0.5``
    spacings into it, so ``ceil(radius_scale * hdx)`` layers are enough.
    """
    return max(3, int(ceil(kernel.radius_scale * hdx - 1e-9)))
