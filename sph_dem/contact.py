r"""DEM contact between spheres (disks in 2D) and plane walls
(paper sections 3.1-3.2, eqs. 33-39).

For spheres *i* and *j* with centres :math:`\mathbf{x}_i, \mathbf{x}_j`:
overlap :math:`\delta = R_i + R_j - |\mathbf{x}_{ij}|`, normal
:math:`\mathbf{n} = \mathbf{x}_{ij}/|\mathbf{x}_{ij}|` pointing from *j* to
*i*, contact point at :math:`\mathbf{x}_i - R_i \mathbf{n}`, and relative
velocity of the contact point

.. math::
    \mathbf{v}_{c} = \mathbf{v}_i - \mathbf{v}_j + \boldsymbol{\omega}_i
    \times (-R_i\mathbf{n}) - \boldsymbol{\omega}_j \times (R_j \mathbf{n}).

**Normal** (Hertz; the paper prints :math:`k_r\delta\,\mathbf{n}`, but the
Hertz stiffness grows with the overlap), with :math:`\delta^{1/4}` damping:

.. math::
    F_n = \max\left(0,\; k_n \delta^{3/2} - \alpha \sqrt{m^* k_n}\,
    \delta^{1/4}\, \mathbf{v}_c\cdot\mathbf{n}\right), \qquad
    k_n = \tfrac{4}{3} E^* \sqrt{R^*}

where :math:`\alpha` is solved once from the requested restitution
(:func:`sph_dem.materials.hertz_damping_coefficient`), so the measured
restitution equals the requested one at any speed and stiffness.

**Tangential** (eqs. 35-39): a spring with history
:math:`\boldsymbol{\xi}` per contact pair, rotated onto the current tangent
plane every step and advanced by the tangential velocity,
:math:`k_t = 8 G^* \sqrt{R^*\delta}`,
:math:`\mathbf{F}_t = -k_t\boldsymbol{\xi} - \gamma_t \mathbf{v}_t`,
capped at :math:`\mu F_n` (Coulomb; the spring is then reset to the capped
force). Forces on *j* are equal and opposite because *j* integrates the
opposite history. Torque on *i*: :math:`(-R_i\mathbf{n}) \times
\mathbf{F}_t`.

Velocities in the contact laws are the end-of-step predictions
``up, vp, wp`` and ``wxp, wyp, wzp`` set by
:class:`sph_dem.integrator.SphereStep` (half-step velocity plus half a step
of the previous force): the half-step velocity itself lags by half a step,
which made the measured restitution of a strongly damped impact (e = 0.1)
4-6 % low at 50 steps per contact.

The sphere-sphere history lives in ``n_slots`` slots per sphere:
``tng_id`` holds the partner's ``dem_id`` (a per-sphere serial number set
by the scheme; PySPH's ``gid`` is only set in parallel runs), ``tng_x, tng_y, tng_z`` its
displacement and ``tng_seen`` whether it touched this step; the history
against plane wall *k* is slot *k* of ``tw_x, tw_y, tw_z``. A
slot is taken on first touch and freed on separation; a sphere with more
simultaneous contacts than slots sets ``contact_overflow`` and the run
stops with a clear message (:class:`sph_dem.validation.Watchdog`).
"""

from math import sqrt

from compyle.api import declare
from pysph.sph.equation import Equation


def hertz_normal_force(delta=0.0, vn=0.0, kn=0.0, gamma=0.0):
    r"""Hertz normal force with :math:`\delta^{1/4}` damping, never
    attractive; ``vn`` < 0 when the pair approaches."""
    fn = kn * delta * sqrt(delta) - gamma * sqrt(sqrt(delta)) * vn
    if fn < 0.0:
        fn = 0.0
    return fn


def effective_modulus(Ei=0.0, pi=0.0, Ej=0.0, pj=0.0):
    """E* of two materials (E, Poisson ratio); see sph_dem.materials."""
    return 1.0 / ((1.0 - pi * pi) / Ei + (1.0 - pj * pj) / Ej)


def effective_shear_modulus(Ei=0.0, pi=0.0, Ej=0.0, pj=0.0):
    """G* of two materials, with G = E / (2 (1 + nu))."""
    return 1.0 / ((2.0 - pi) * 2.0 * (1.0 + pi) / Ei +
                  (2.0 - pj) * 2.0 * (1.0 + pj) / Ej)


def rotate_onto_plane(hx=[0.0], hy=[0.0], hz=[0.0], k=0, nx=0.0, ny=0.0,
                      nz=0.0):
    """Rotate the tangential history (hx, hy, hz)[k] onto the plane normal to
    n, keeping its length (the paper's projection of eq. 35 would shrink a
    history whose contact normal turns)."""
    xn = hx[k] * nx + hy[k] * ny + hz[k] * nz
    old = sqrt(hx[k] * hx[k] + hy[k] * hy[k] + hz[k] * hz[k])
    px = hx[k] - xn * nx
    py = hy[k] - xn * ny
    pz = hz[k] - xn * nz
    new = sqrt(px * px + py * py + pz * pz)
    scale = 0.0
    if new > 1e-300:
        scale = old / new
    hx[k] = px * scale
    hy[k] = py * scale
    hz[k] = pz * scale


def mindlin_tangential_force(hx=[0.0], hy=[0.0], hz=[0.0], k=0, nx=0.0,
                             ny=0.0, nz=0.0, vtx=0.0, vty=0.0, vtz=0.0,
                             kt=0.0, gt=0.0, fmax=0.0, dt=0.0, ft=[0.0]):
    """Advance the tangential history (hx, hy, hz)[k] of one contact and put
    its force, -kt xi - gt v_t capped at fmax = mu F_n, in ft[0:3]."""
    rotate_onto_plane(hx, hy, hz, k, nx, ny, nz)
    hx[k] += vtx * dt
    hy[k] += vty * dt
    hz[k] += vtz * dt
    ft[0] = -kt * hx[k] - gt * vtx
    ft[1] = -kt * hy[k] - gt * vty
    ft[2] = -kt * hz[k] - gt * vtz
    mag = sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2])
    if mag > fmax:
        # Slip: cap the force, reset the spring to match it.
        ft[0] *= fmax / mag
        ft[1] *= fmax / mag
        ft[2] *= fmax / mag
        hx[k] = -(ft[0] + gt * vtx) / kt
        hy[k] = -(ft[1] + gt * vty) / kt
        hz[k] = -(ft[2] + gt * vtz) / kt


class DEMBodyForce(Equation):
    r"""Starts the force and torque sums of DEM spheres, or of a rigid
    body's members, from the weight :math:`m\mathbf{g}` (zero torque;
    with g = 0 it zeroes them, as the members' sums need: their bodies add
    their own weight). Must come first in its group."""

    def __init__(self, dest, sources, gx=0.0, gy=0.0, gz=0.0):
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_m, d_fx, d_fy, d_fz, d_tx, d_ty, d_tz):
        d_fx[d_idx] = d_m[d_idx] * self.gx
        d_fy[d_idx] = d_m[d_idx] * self.gy
        d_fz[d_idx] = d_m[d_idx] * self.gz
        d_tx[d_idx] = 0.0
        d_ty[d_idx] = 0.0
        d_tz[d_idx] = 0.0


class HertzSphereContact(Equation):
    r"""Frictionless Hertz contact between spheres (normal force only):
    the module docstring's :math:`F_n` along :math:`\mathbf{n}`,

    .. math::
        \mathbf{F}_i \mathrel{+}= \max\left(0,\; k_n \delta^{3/2} -
        \alpha \sqrt{m^* k_n}\,\delta^{1/4}\, \mathbf{v}_{ij}\cdot
        \mathbf{n}\right)\mathbf{n}, \qquad k_n = \tfrac{4}{3} E^*
        \sqrt{R^*}

    with :math:`\mathbf{v}_{ij}` from the predicted velocities ``up, vp,
    wp`` (spin adds nothing along :math:`\mathbf{n}`).
    ``alpha`` is the dimensionless normal damping for the pair restitution.
    Sources may be the destination itself (the pair with itself is skipped)
    or other sphere arrays.
    """

    def __init__(self, dest, sources, alpha):
        self.alpha = alpha
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [hertz_normal_force, effective_modulus]

    def loop(self, d_idx, s_idx, d_rad, s_rad, d_m, s_m, d_E, s_E,
             d_poisson, s_poisson, d_up, d_vp, d_wp, s_up, s_vp, s_wp,
             d_fx, d_fy, d_fz, XIJ, RIJ):
        overlap = d_rad[d_idx] + s_rad[s_idx] - RIJ
        if overlap > 0.0 and RIJ > 1e-12:
            nx = XIJ[0] / RIJ
            ny = XIJ[1] / RIJ
            nz = XIJ[2] / RIJ
            e_star = effective_modulus(d_E[d_idx], d_poisson[d_idx],
                                       s_E[s_idx], s_poisson[s_idx])
            r_star = d_rad[d_idx] * s_rad[s_idx] / (d_rad[d_idx] +
                                                     s_rad[s_idx])
            m_star = d_m[d_idx] * s_m[s_idx] / (d_m[d_idx] + s_m[s_idx])
            kn = 4.0 / 3.0 * e_star * sqrt(r_star)
            vn = ((d_up[d_idx] - s_up[s_idx]) * nx +
                  (d_vp[d_idx] - s_vp[s_idx]) * ny +
                  (d_wp[d_idx] - s_wp[s_idx]) * nz)
            fn = hertz_normal_force(overlap, vn, kn,
                                    self.alpha * sqrt(m_star * kn))
            d_fx[d_idx] += fn * nx
            d_fy[d_idx] += fn * ny
            d_fz[d_idx] += fn * nz


class HertzMindlinSphereContact(Equation):
    r"""Hertz normal force with damping, tangential spring with per-pair
    history and Coulomb friction, between spheres (module docstring).

    Parameters
    ----------
    alpha : float
        Dimensionless normal damping for the pair restitution.
    beta_t : float
        Tangential damping factor, :math:`\gamma_t = \beta_t\sqrt{m^*k_t}`.
    mu : float
        Coulomb friction coefficient (> 0; use
        :class:`HertzSphereContact` when there is no friction).
    n_slots : int
        History slots per sphere (stride of the ``tng_*`` arrays).
    """

    def __init__(self, dest, sources, alpha, beta_t, mu, n_slots):
        self.alpha = alpha
        self.beta_t = beta_t
        self.mu = mu
        self.n_slots = n_slots
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [hertz_normal_force, effective_modulus,
                effective_shear_modulus, rotate_onto_plane,
                mindlin_tangential_force]

    def initialize(self, d_idx, d_tng_seen, d_tng_n):
        i = declare('int')
        for i in range(d_tng_n[d_idx]):
            d_tng_seen[d_idx * self.n_slots + i] = 0

    def loop(self, d_idx, s_idx, d_rad, s_rad, d_m, s_m, d_E, s_E,
             d_poisson, s_poisson, d_up, d_vp, d_wp, s_up, s_vp, s_wp,
             d_wxp, d_wyp, d_wzp, s_wxp, s_wyp, s_wzp,
             d_fx, d_fy, d_fz, d_tx, d_ty, d_tz, s_dem_id, d_tng_id,
             d_tng_x, d_tng_y, d_tng_z, d_tng_seen, d_tng_n,
             d_contact_overflow, XIJ, RIJ, dt):
        i, slot, start = declare('int', 3)
        ft = declare('matrix(3)')
        overlap = d_rad[d_idx] + s_rad[s_idx] - RIJ
        if overlap > 0.0 and RIJ > 1e-12:
            nx = XIJ[0] / RIJ
            ny = XIJ[1] / RIJ
            nz = XIJ[2] / RIJ
            ri = d_rad[d_idx]
            rj = s_rad[s_idx]
            # Contact-point velocity: v_i - v_j + w_i x (-ri n) - w_j x (rj n)
            vcx = d_up[d_idx] - s_up[s_idx] - \
                ri * (d_wyp[d_idx] * nz - d_wzp[d_idx] * ny) - \
                rj * (s_wyp[s_idx] * nz - s_wzp[s_idx] * ny)
            vcy = d_vp[d_idx] - s_vp[s_idx] - \
                ri * (d_wzp[d_idx] * nx - d_wxp[d_idx] * nz) - \
                rj * (s_wzp[s_idx] * nx - s_wxp[s_idx] * nz)
            vcz = d_wp[d_idx] - s_wp[s_idx] - \
                ri * (d_wxp[d_idx] * ny - d_wyp[d_idx] * nx) - \
                rj * (s_wxp[s_idx] * ny - s_wyp[s_idx] * nx)
            vn = vcx * nx + vcy * ny + vcz * nz
            vtx = vcx - vn * nx
            vty = vcy - vn * ny
            vtz = vcz - vn * nz

            e_star = effective_modulus(d_E[d_idx], d_poisson[d_idx],
                                       s_E[s_idx], s_poisson[s_idx])
            g_star = effective_shear_modulus(d_E[d_idx], d_poisson[d_idx],
                                             s_E[s_idx], s_poisson[s_idx])
            r_star = ri * rj / (ri + rj)
            m_star = d_m[d_idx] * s_m[s_idx] / (d_m[d_idx] + s_m[s_idx])
            kn = 4.0 / 3.0 * e_star * sqrt(r_star)
            fn = hertz_normal_force(overlap, vn, kn,
                                    self.alpha * sqrt(m_star * kn))

            # Find this pair's history slot, or take a new one.
            start = d_idx * self.n_slots
            slot = -1
            for i in range(d_tng_n[d_idx]):
                if d_tng_id[start + i] == s_dem_id[s_idx]:
                    slot = start + i
            if slot < 0:
                if d_tng_n[d_idx] < self.n_slots:
                    slot = start + d_tng_n[d_idx]
                    d_tng_n[d_idx] += 1
                    d_tng_id[slot] = s_dem_id[s_idx]
                    d_tng_x[slot] = 0.0
                    d_tng_y[slot] = 0.0
                    d_tng_z[slot] = 0.0
                else:
                    d_contact_overflow[d_idx] = 1
            ft[0] = 0.0
            ft[1] = 0.0
            ft[2] = 0.0
            if slot >= 0:
                d_tng_seen[slot] = 1
                kt = 8.0 * g_star * sqrt(r_star * overlap)
                mindlin_tangential_force(
                    d_tng_x, d_tng_y, d_tng_z, slot, nx, ny, nz, vtx, vty,
                    vtz, kt, self.beta_t * sqrt(m_star * kt), self.mu * fn,
                    dt, ft)

            d_fx[d_idx] += fn * nx + ft[0]
            d_fy[d_idx] += fn * ny + ft[1]
            d_fz[d_idx] += fn * nz + ft[2]
            # Torque (-ri n) x F_t
            d_tx[d_idx] += -ri * (ny * ft[2] - nz * ft[1])
            d_ty[d_idx] += -ri * (nz * ft[0] - nx * ft[2])
            d_tz[d_idx] += -ri * (nx * ft[1] - ny * ft[0])

    def post_loop(self, d_idx, d_tng_id, d_tng_x, d_tng_y, d_tng_z,
                  d_tng_seen, d_tng_n):
        # Drop the history of pairs that no longer touch (keep slot order).
        i, kept, start = declare('int', 3)
        start = d_idx * self.n_slots
        kept = 0
        for i in range(d_tng_n[d_idx]):
            if d_tng_seen[start + i] == 1:
                d_tng_id[start + kept] = d_tng_id[start + i]
                d_tng_x[start + kept] = d_tng_x[start + i]
                d_tng_y[start + kept] = d_tng_y[start + i]
                d_tng_z[start + kept] = d_tng_z[start + i]
                d_tng_seen[start + kept] = 1
                kept += 1
        for i in range(kept, d_tng_n[d_idx]):
            d_tng_id[start + i] = -1
        d_tng_n[d_idx] = kept


class HertzPlaneContact(Equation):
    r"""Frictionless Hertz contact of spheres with the fixed plane wall
    through ``point`` with unit ``normal`` pointing into the domain:
    :math:`\delta = R_i - (\mathbf{x}_i - \mathbf{p})\cdot\mathbf{n}`,
    :math:`R^* = R_i`, :math:`m^* = m_i` (infinite wall radius and mass).
    One instance per plane; ``E_wall`` and ``poisson_wall`` are the wall's
    material.
    """

    def __init__(self, dest, sources, point, normal, E_wall, poisson_wall,
                 alpha):
        self.px, self.py, self.pz = [float(c) for c in point]
        self.nx, self.ny, self.nz = [float(c) for c in normal]
        self.E_wall = E_wall
        self.poisson_wall = poisson_wall
        self.alpha = alpha
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [hertz_normal_force, effective_modulus]

    def loop(self, d_idx, d_x, d_y, d_z, d_up, d_vp, d_wp, d_rad, d_m, d_E,
             d_poisson, d_fx, d_fy, d_fz):
        overlap = d_rad[d_idx] - ((d_x[d_idx] - self.px) * self.nx +
                                  (d_y[d_idx] - self.py) * self.ny +
                                  (d_z[d_idx] - self.pz) * self.nz)
        if overlap > 0.0:
            e_star = effective_modulus(d_E[d_idx], d_poisson[d_idx],
                                       self.E_wall, self.poisson_wall)
            kn = 4.0 / 3.0 * e_star * sqrt(d_rad[d_idx])
            vn = (d_up[d_idx] * self.nx + d_vp[d_idx] * self.ny +
                  d_wp[d_idx] * self.nz)
            fn = hertz_normal_force(overlap, vn, kn,
                                    self.alpha * sqrt(d_m[d_idx] * kn))
            d_fx[d_idx] += fn * self.nx
            d_fy[d_idx] += fn * self.ny
            d_fz[d_idx] += fn * self.nz


class HertzMindlinPlaneContact(Equation):
    r"""Hertz-Mindlin contact (normal, tangential history, Coulomb) of
    spheres with the fixed plane wall number ``k``; the history of wall *k*
    is slot *k* of the ``tw_x, tw_y, tw_z`` arrays (stride ``n_planes``),
    zeroed when the sphere leaves the wall. Same law as
    :class:`HertzMindlinSphereContact` with :math:`R^* = R_i`,
    :math:`m^* = m_i` and a wall at rest.
    """

    def __init__(self, dest, sources, k, n_planes, point, normal, E_wall,
                 poisson_wall, alpha, beta_t, mu):
        self.k = k
        self.n_planes = n_planes
        self.px, self.py, self.pz = [float(c) for c in point]
        self.nx, self.ny, self.nz = [float(c) for c in normal]
        self.E_wall = E_wall
        self.poisson_wall = poisson_wall
        self.alpha = alpha
        self.beta_t = beta_t
        self.mu = mu
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [hertz_normal_force, effective_modulus,
                effective_shear_modulus, rotate_onto_plane,
                mindlin_tangential_force]

    def loop(self, d_idx, d_x, d_y, d_z, d_up, d_vp, d_wp, d_wxp, d_wyp,
             d_wzp, d_rad, d_m, d_E, d_poisson, d_fx, d_fy, d_fz, d_tx, d_ty,
             d_tz, d_tw_x, d_tw_y, d_tw_z, dt):
        slot = declare('int')
        ft = declare('matrix(3)')
        slot = d_idx * self.n_planes + self.k
        nx = self.nx
        ny = self.ny
        nz = self.nz
        ri = d_rad[d_idx]
        overlap = ri - ((d_x[d_idx] - self.px) * nx +
                        (d_y[d_idx] - self.py) * ny +
                        (d_z[d_idx] - self.pz) * nz)
        if overlap <= 0.0:
            d_tw_x[slot] = 0.0
            d_tw_y[slot] = 0.0
            d_tw_z[slot] = 0.0
        else:
            # Contact-point velocity v_i + w_i x (-ri n); the wall is at rest.
            vcx = d_up[d_idx] - ri * (d_wyp[d_idx] * nz - d_wzp[d_idx] * ny)
            vcy = d_vp[d_idx] - ri * (d_wzp[d_idx] * nx - d_wxp[d_idx] * nz)
            vcz = d_wp[d_idx] - ri * (d_wxp[d_idx] * ny - d_wyp[d_idx] * nx)
            vn = vcx * nx + vcy * ny + vcz * nz
            vtx = vcx - vn * nx
            vty = vcy - vn * ny
            vtz = vcz - vn * nz
            e_star = effective_modulus(d_E[d_idx], d_poisson[d_idx],
                                       self.E_wall, self.poisson_wall)
            g_star = effective_shear_modulus(d_E[d_idx], d_poisson[d_idx],
                                             self.E_wall, self.poisson_wall)
            m = d_m[d_idx]
            kn = 4.0 / 3.0 * e_star * sqrt(ri)
            fn = hertz_normal_force(overlap, vn, kn,
                                    self.alpha * sqrt(m * kn))

            kt = 8.0 * g_star * sqrt(ri * overlap)
            mindlin_tangential_force(
                d_tw_x, d_tw_y, d_tw_z, slot, nx, ny, nz, vtx, vty, vtz, kt,
                self.beta_t * sqrt(m * kt), self.mu * fn, dt, ft)

            d_fx[d_idx] += fn * nx + ft[0]
            d_fy[d_idx] += fn * ny + ft[1]
            d_fz[d_idx] += fn * nz + ft[2]
            d_tx[d_idx] += -ri * (ny * ft[2] - nz * ft[1])
            d_ty[d_idx] += -ri * (nz * ft[0] - nx * ft[2])
            d_tz[d_idx] += -ri * (nx * ft[1] - ny * ft[0])


def surface_weight(t2=0.0, area=0.0, dim=3):
    r"""Weight of one surface particle in the contact of a sphere with a
    particle-made surface: its patch ``area`` (length in 2D) times the cubic
    spline in the ``dim - 1`` tangential dimensions, of the squared
    tangential offset ``t2``, with the spacing ``h = area^(1/(dim-1))`` as
    smoothing length, so that the weights of a flat lattice sum to one."""
    h = area
    if dim == 3:
        h = sqrt(area)
    q = sqrt(t2) / h
    w = 0.0
    if q < 1.0:
        w = 1.0 - 1.5 * q * q + 0.75 * q * q * q
    elif q < 2.0:
        w = 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q)
    if dim == 3:
        return w * 10.0 / (7.0 * 3.141592653589793)
    return w * 2.0 / 3.0


def patch_contact_force(xn=0.0, r2=0.0, area=0.0, rad=0.0, m=0.0,
                        e_star=0.0, vn=0.0, alpha=0.0, dim=3):
    """Weighted Hertz force of one surface patch on a sphere whose centre is
    ``xn`` above the patch plane and ``sqrt(r2)`` from the patch particle;
    ``vn`` is the normal relative velocity (negative when approaching)."""
    overlap = rad - xn
    if overlap <= 0.0 or xn <= 0.0:
        return 0.0
    # The tangential offset squared; rounding can make it slightly negative
    # for a centre on the patch's normal, whose weight is the largest.
    t2 = r2 - xn * xn
    if t2 < 0.0:
        t2 = 0.0
    w = surface_weight(t2, area, dim)
    if w <= 0.0:
        return 0.0
    kn = 4.0 / 3.0 * e_star * sqrt(rad)
    return w * hertz_normal_force(overlap, vn, kn, alpha * sqrt(m * kn))


class HertzSurfaceContact(Equation):
    r"""Frictionless Hertz contact of spheres with the surface of a rigid
    body made of particles (a tank, a stirrer, any shape).

    Each surface particle *j* (patch ``area`` > 0, the spacing in 2D;
    outward unit normal ``nx, ny, nz``) stands for a plane patch: the sphere's
    overlap with it is :math:`\delta_j = R_i - (\mathbf{x}_i - \mathbf{x}_j)
    \cdot\mathbf{n}_j`, and its share of the Hertz force (with
    :math:`R^* = R_i`, :math:`m^* = m_i`) is weighted by
    :func:`surface_weight` of the tangential offset. On a flat or gently
    curved surface the weights sum to one, so the force is that of the
    smooth surface and does not ripple as the sphere slides from particle
    to particle (contacting each particle as a small sphere would).
    The reaction on the body is :class:`HertzSurfaceReaction`.
    """

    def __init__(self, dest, sources, alpha, dim):
        self.alpha = alpha
        self.dim = dim
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [hertz_normal_force, effective_modulus, surface_weight,
                patch_contact_force]

    def loop(self, d_idx, s_idx, d_rad, d_m, d_E, d_poisson, s_E, s_poisson,
             d_up, d_vp, d_wp, s_u, s_v, s_w, s_nx, s_ny, s_nz, s_area,
             d_fx, d_fy, d_fz, XIJ, R2IJ):
        if s_area[s_idx] > 0.0:
            nx = s_nx[s_idx]
            ny = s_ny[s_idx]
            nz = s_nz[s_idx]
            vn = ((d_up[d_idx] - s_u[s_idx]) * nx +
                  (d_vp[d_idx] - s_v[s_idx]) * ny +
                  (d_wp[d_idx] - s_w[s_idx]) * nz)
            fn = patch_contact_force(
                XIJ[0] * nx + XIJ[1] * ny + XIJ[2] * nz, R2IJ, s_area[s_idx],
                d_rad[d_idx], d_m[d_idx],
                effective_modulus(d_E[d_idx], d_poisson[d_idx], s_E[s_idx],
                                  s_poisson[s_idx]),
                vn, self.alpha, self.dim)
            d_fx[d_idx] += fn * nx
            d_fy[d_idx] += fn * ny
            d_fz[d_idx] += fn * nz


class HertzSurfaceReaction(Equation):
    r"""The reaction of :class:`HertzSurfaceContact` on the surface
    particles of the body (destination), equal and opposite particle by
    particle; the body sums it into its force and torque."""

    def __init__(self, dest, sources, alpha, dim):
        self.alpha = alpha
        self.dim = dim
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [hertz_normal_force, effective_modulus, surface_weight,
                patch_contact_force]

    def loop(self, d_idx, s_idx, s_rad, s_m, s_E, s_poisson, d_E, d_poisson,
             s_up, s_vp, s_wp, d_u, d_v, d_w, d_nx, d_ny, d_nz, d_area,
             d_fx, d_fy, d_fz, XIJ, R2IJ):
        if d_area[d_idx] > 0.0:
            nx = d_nx[d_idx]
            ny = d_ny[d_idx]
            nz = d_nz[d_idx]
            vn = ((s_up[s_idx] - d_u[d_idx]) * nx +
                  (s_vp[s_idx] - d_v[d_idx]) * ny +
                  (s_wp[s_idx] - d_w[d_idx]) * nz)
            # Here XIJ = x_surface - x_sphere.
            fn = patch_contact_force(
                -(XIJ[0] * nx + XIJ[1] * ny + XIJ[2] * nz), R2IJ,
                d_area[d_idx], s_rad[s_idx], s_m[s_idx],
                effective_modulus(s_E[s_idx], s_poisson[s_idx], d_E[d_idx],
                                  d_poisson[d_idx]),
                vn, self.alpha, self.dim)
            d_fx[d_idx] -= fn * nx
            d_fy[d_idx] -= fn * ny
            d_fz[d_idx] -= fn * nz
