r"""Rigid bodies made of member particles (paper section 3, eqs. 16-31).

A body is one record: mass :math:`M`, centre of mass :math:`\mathbf{x}`,
velocity :math:`\mathbf{v}`, orientation :math:`\mathbf{R}` (body to global
frame), angular momentum :math:`\mathbf{L}`, body-frame inertia
:math:`\mathbf{I}_b` and its inverse, plus member particles with fixed
body-frame offsets :math:`\bar{\mathbf{r}}`:

.. math::
    \mathbf{x}_m = \mathbf{x} + \mathbf{R}\bar{\mathbf{r}}_m, \quad
    \mathbf{v}_m = \mathbf{v} + \boldsymbol{\omega}\times\mathbf{R}
    \bar{\mathbf{r}}_m, \quad
    \boldsymbol{\omega} = \mathbf{R}\mathbf{I}_b^{-1}\mathbf{R}^T\mathbf{L}
    \quad \text{(eqs. 27-28)}

Force and torque are summed from the members' ``fx, fy, fz`` (the fluid's
force; gravity and the body contacts are added per body) with
``numpy.bincount`` over ``body_id``: the cost grows with
the number of particles, not bodies times particles. Inertia comes from the
sampled members, :math:`\mathbf{I} = \sum_m m_m (|\mathbf{r}|^2\mathbf{1} -
\mathbf{r}\mathbf{r}^T)` (eq. 19), unless given (analytic for spheres and
disks).

Time stepping, in the kick-drift-kick of
:class:`sph_dem.integrator.RigidBodyKDKIntegrator`: half kicks of
:math:`\mathbf{v}` and :math:`\mathbf{L}`; the drift rotates by the midpoint
angular velocity, :math:`\mathbf{R}^{n+1} = \exp(\Delta t\,[\boldsymbol
{\omega}^{n+1/2}]_\times)\mathbf{R}^n` (Rodrigues' formula, with
:math:`\boldsymbol{\omega}^{n+1/2}` from :math:`\mathbf{L}^{n+1/2}` at the
half-rotated orientation, found by fixed-point iteration), and keeps
:math:`\mathbf{R}` orthonormal by a polar decomposition. PySPH's own
``pysph.sph.rigid_body`` has no orientation state and reduces per body in a
Python loop, so this is our own.

The body records are mirrored into a PySPH particle array (one particle per
body, ``R`` with stride 9) so that they are written with the outputs.
"""

from dataclasses import dataclass

import numpy as np
from pysph.base.utils import get_particle_array

BODY_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'R', 'Lx', 'Ly', 'Lz',
               'wx', 'wy', 'wz', 'fx', 'fy', 'fz', 'tx', 'ty', 'tz', 'pid',
               'gid', 'tag')


@dataclass(frozen=True)
class MassProperties:
    """Mass [kg] (per unit depth in 2D), centre of mass and inertia (3 x 3,
    about the centre, in the initial orientation) of a solid body, when its
    member particles are only the dummy layers near its surface."""
    mass: float
    centre: tuple
    inertia: np.ndarray


def cross_rows(a, b):
    """a × b row by row, for (n, 3) arrays (either may be one 3-vector).
    The multiplications and subtractions of ``np.cross`` in its order, so
    the same bits, without its general broadcasting (``moveaxis`` and the
    like): under ``cProfile``, ``np.cross`` took a quarter of the steps of a
    one-body run (docs/stirred_tank.md). The contact loops, which cross one
    pair of 3-vectors at a time, use the cheaper
    :func:`sph_dem.body_contact.cross` instead."""
    a0, a1, a2 = a.T
    b0, b1, b2 = b.T
    return np.array((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2,
                     a0 * b1 - a1 * b0)).T


def _skew(w):
    """[w]x for an (n, 3) array: (n, 3, 3)."""
    K = np.zeros((len(w), 3, 3))
    K[:, 0, 1], K[:, 0, 2] = -w[:, 2], w[:, 1]
    K[:, 1, 0], K[:, 1, 2] = w[:, 2], -w[:, 0]
    K[:, 2, 0], K[:, 2, 1] = -w[:, 1], w[:, 0]
    return K


def rotation(w, dt):
    """exp(dt [w]x) by Rodrigues' formula, for each row of w."""
    theta = np.linalg.norm(w, axis=1) * dt
    K = _skew(w * dt)
    small = theta < 1e-12
    s = np.where(small, 1.0, np.sin(theta) / np.where(small, 1.0, theta))
    c = np.where(small, 0.5, (1 - np.cos(theta)) /
                 np.where(small, 1.0, theta) ** 2)
    return np.eye(3) + s[:, None, None] * K + c[:, None, None] * (K @ K)


def orthonormalise(R):
    """Nearest rotation matrices (polar decomposition)."""
    u, _, vt = np.linalg.svd(R)
    return u @ vt


class RigidBodies:
    """Rigid bodies whose members are the particles of one array.

    Parameters
    ----------
    members : ParticleArray
        Member particles, with an integer ``body_id`` property (0..n-1),
        masses ``m``, positions, and velocities (the initial body velocity
        is their mass-weighted mean; the spin comes from ``omega``).
    name : str
        Name of the PySPH array that mirrors the body records.
    inertia : sequence of (3, 3) arrays, optional
        Body-frame inertia of each body about its centre of mass; computed
        from the members if omitted.
    omega : (n, 3) array, optional
        Initial angular velocities; the members' velocities are then set to
        the rigid motion.
    mass_properties : list of :class:`MassProperties`, optional
        Mass, centre and inertia of each solid body, for members that are
        the dummy particles of an immersed body (their ``m`` is the fluid
        mass of the SPH sums, not a share of the body's mass).
    gravity : 3 floats
        Acceleration of gravity; each body's weight is added to the sum of
        its members' forces.
    contact : :class:`sph_dem.body_contact.BodyContact`, optional
        Contact of the bodies with each other and with plane walls.

    A body may be given a prescribed motion with :meth:`prescribe`: it then
    moves as told whatever the forces, which are still summed and recorded
    (a stirrer; a body held still while the fluid settles).
    """

    # What changes during a run (:mod:`sph_dem.checkpoint`).
    checkpoint_state = ('x', 'v', 'R', 'L', 'F', 'T', 'F_members',
                        'T_members', 'F_contact', 'T_contact',
                        'contact_acceleration', 'added_mass', '_t_contact',
                        '_contact_current')

    def __init__(self, members, name='bodies', inertia=None, omega=None,
                 mass_properties=None, gravity=(0.0, 0.0, 0.0),
                 contact=None):
        self.members = members
        self.bid = members.body_id.astype(int)
        n = self.bid.max() + 1
        self.n = n
        xm = np.c_[members.x, members.y, members.z]
        vm = np.c_[members.u, members.v, members.w]
        if mass_properties is None:
            m = members.m
            self.M = np.bincount(self.bid, m, n)
            self.x = self._sum(m[:, None] * xm) / self.M[:, None]
        else:
            if len(mass_properties) != n:
                raise ValueError('mass_properties: %d given for %d bodies; '
                                 'give one MassProperties per body, in the '
                                 'order of body_id.'
                                 % (len(mass_properties), n))
            self.M = np.array([p.mass for p in mass_properties], float)
            self.x = np.array([p.centre for p in mass_properties], float)
            inertia = [p.inertia for p in mass_properties]
        w = members.m
        self.v = self._sum(w[:, None] * vm) / np.bincount(
            self.bid, w, n)[:, None]
        self.r_body = xm - self.x[self.bid]     # initial frame = body frame
        # Normals that turn with the body: the surface contact's and the
        # surface safeguard's (nx, ny, nz), and the safeguard's second and
        # third at edges and corners (nx2, ..., nz3).
        self.n_body = {k: np.c_[members.get('nx' + k), members.get('ny' + k),
                                members.get('nz' + k)]
                       for k in ('', '2', '3') if 'nx' + k in
                       members.properties}
        self.R = np.tile(np.eye(3), (n, 1, 1))
        if inertia is None:
            r = self.r_body
            rr = np.einsum('i,ij,ik->ijk', m, r, r)
            eye = np.einsum('i,jk->ijk', m * np.sum(r * r, axis=1), np.eye(3))
            inertia = np.stack([(eye - rr)[self.bid == b].sum(axis=0)
                                for b in range(n)])
        self.I_body = np.asarray(inertia, float).reshape(n, 3, 3)
        # Pseudo-inverse: a body whose members lie on a line has no inertia
        # about that line, and no spin about it either.
        self.I_body_inv = np.linalg.pinv(self.I_body)
        if omega is None:
            omega = np.zeros((n, 3))
        self.L = np.einsum('nij,nj->ni', self.I_body, np.asarray(omega, float))
        self.gravity = np.asarray(gravity, float)
        self.contact = contact
        self.substeps = 1
        # The contact step the sub-steps keep to (None: single rate).
        self.contact_step = None
        self._t_contact = 0.0
        self._contact_current = False
        self.kinematics = [None] * n
        self._free = np.ones(n, bool)
        # No force before the first evaluation: the dummy particles' first
        # pressure extrapolation then sees a body at rest, not in free fall.
        self.F = np.zeros((n, 3))
        self.T = np.zeros((n, 3))
        self.F_members = np.zeros((n, 3))
        self.T_members = np.zeros((n, 3))
        self.F_contact = np.zeros((n, 3))
        self.T_contact = np.zeros((n, 3))
        # With sub-steps: the mean [a; alpha] the contacts gave over the
        # last step, and the dummy pressure's 6 x 6 added mass.
        self.contact_acceleration = np.zeros((n, 6))
        self.added_mass = np.zeros((n, 6, 6))
        self.array = get_particle_array(
            name=name, x=self.x[:, 0].copy(), y=self.x[:, 1].copy(),
            z=self.x[:, 2].copy(), m=self.M.copy(), h=np.zeros(n))
        self.array.add_property('R', stride=9)
        for prop in ('Lx', 'Ly', 'Lz', 'wx', 'wy', 'wz', 'fx', 'fy', 'fz',
                     'tx', 'ty', 'tz'):
            self.array.add_property(prop)
        self.array.set_output_arrays(list(BODY_OUTPUT))
        self.place_members()
        self.mirror()
        if contact is not None:
            contact.check_start(self)

    def _sum(self, values):
        """Per-body sums of an (N, 3) array of member values."""
        return np.stack([np.bincount(self.bid, values[:, k], self.n)
                         for k in range(3)], -1)

    def omega_of(self, R, L):
        return np.einsum('nij,njk,nlk,nl->ni', R, self.I_body_inv, R, L)

    @property
    def omega(self):
        return self.omega_of(self.R, self.L)

    def place_members(self):
        r"""Member positions and velocities from the body state, and, for
        members that are dummy particles of the fluid (``au`` present), the
        body's acceleration at each of them, :math:`\mathbf{a}_{cm} +
        \boldsymbol{\alpha}\times\mathbf{r} + \boldsymbol{\omega}\times
        (\boldsymbol{\omega}\times\mathbf{r})` from the last force and
        torque. With contact sub-steps the contacts' share is their mean
        over the last step (``contact_acceleration``): the fluid, which
        moves once a step, sees the body's mean acceleration, not the
        stiff contact's value at the last sub-step."""
        r = np.einsum('nij,nj->ni', self.R[self.bid], self.r_body)
        omega = self.omega
        w = omega[self.bid]
        x = self.x[self.bid] + r
        v = self.v[self.bid] + cross_rows(w, r)
        pa = self.members
        pa.x[:], pa.y[:], pa.z[:] = x.T
        pa.u[:], pa.v[:], pa.w[:] = v.T
        for k, n_body in self.n_body.items():
            n = np.einsum('nij,nj->ni', self.R[self.bid], n_body)
            for axis, values in zip('xyz', n.T):
                pa.get('n%s%s' % (axis, k))[:] = values
        if 'au' in pa.properties:
            a_cm = self.F / self.M[:, None] + self.contact_acceleration[:, :3]
            a = a_cm[self.bid] + \
                cross_rows(self.angular_acceleration(omega)[self.bid], r) + \
                cross_rows(w, cross_rows(w, r))
            pa.au[:], pa.av[:], pa.aw[:] = a.T

    def angular_acceleration(self, omega):
        r"""From :math:`\dot{\mathbf{L}} = \mathbf{T}` and
        :math:`\mathbf{L} = \mathbf{I}\boldsymbol{\omega}`:
        :math:`\boldsymbol{\alpha} = \mathbf{I}^{-1}(\mathbf{T} -
        \boldsymbol{\omega}\times\mathbf{L})`, with the inertia in the
        global frame."""
        torque = self.T - cross_rows(omega, self.L)
        return self.omega_of(self.R, torque) + self.contact_acceleration[:, 3:]

    def prescribe(self, body, kinematics):
        """Prescribe the motion of body number ``body``: ``kinematics(t)``
        returns its centre velocity and angular velocity (two 3-vectors) at
        time ``t``, or ``None`` once the body is free. The accelerations
        that the dummy pressure needs are taken by central differences of
        the velocities."""
        self.kinematics[body] = kinematics

    def _prescribed(self, t):
        """{body: (v, omega, a, alpha)} of the bodies prescribed at t."""
        out = {}
        for b, kin in enumerate(self.kinematics):
            if kin is None:
                continue
            now = kin(t)
            if now is None:
                continue
            eps = 1e-6
            later, earlier = kin(t + eps), kin(max(t - eps, 0.0))
            span = t + eps - max(t - eps, 0.0)
            if later is None or earlier is None:
                later = earlier = now
            v, w = (np.asarray(c, float) for c in now)
            a = (np.asarray(later[0]) - np.asarray(earlier[0])) / span
            alpha = (np.asarray(later[1]) - np.asarray(earlier[1])) / span
            out[b] = (v, w, a, alpha)
        return out

    def sum_forces(self, t=0.0):
        """Force and torque on each body: its members' ``fx, fy, fz`` (fluid,
        contact with spheres), its weight, and body-level contact
        (:class:`sph_dem.body_contact.BodyContact`) if any. Immersed bodies
        then solve for their acceleration with the dummy pressure implicit
        (:meth:`solve_implicit_dummy_pressure`).

        With ``substeps`` > 1 the contacts are left out of ``F``, ``T``:
        they are integrated in the sub-steps of :meth:`drift`, with the
        same added mass (:meth:`_contact_kick`), and their forces at the
        current positions are kept in ``F_contact``, ``T_contact``. A
        prescribed body's ``F``, ``T`` are those of its motion, and its
        ``F_members``, ``T_members`` the fluid's force and torque at that
        motion."""
        pa = self.members
        f = np.c_[pa.fx, pa.fy, pa.fz]
        r = np.c_[pa.x, pa.y, pa.z] - self.x[self.bid]
        self.F_members = self._sum(f)
        self.T_members = self._sum(cross_rows(r, f))
        F_other = self.M[:, None] * self.gravity
        T_other = np.zeros((self.n, 3))
        if self.contact is not None:
            if not self._contact_current:
                self.F_contact, self.T_contact = self.contact.forces(
                    self, t - self._t_contact)
                self._t_contact = t
            if self.substeps == 1:
                F_other = F_other + self.F_contact
                T_other = T_other + self.T_contact
        prescribed = self._prescribed(t)
        immersed = 'xbar_x' in pa.properties
        if immersed:
            F0, T0 = self.solve_implicit_dummy_pressure(r, F_other, T_other)
        else:
            self.F = self.F_members + F_other
            self.T = self.T_members + T_other
        for b, (_, w, a, alpha) in prescribed.items():
            # The force and torque that produce the prescribed motion.
            I_world = self.R[b] @ self.I_body[b] @ self.R[b].T
            self.F[b] = self.M[b] * a
            self.T[b] = I_world @ alpha + cross_rows(w, self.L[b])
            if immersed:
                reaction = self.added_mass[b] @ np.r_[a, alpha]
                self.F_members[b] = F0[b] - reaction[:3]
                self.T_members[b] = T0[b] - reaction[3:]

    def solve_implicit_dummy_pressure(self, r, F_other, T_other):
        r"""Body accelerations with the dummy pressure taken at the new
        acceleration (:mod:`sph_dem.coupling`). The fluid force was computed
        with the members' previous accelerations :math:`\mathbf{a}^{old}_d`;
        at accelerations :math:`\mathbf{a}_d = \mathbf{a} +
        \boldsymbol{\alpha}\times\mathbf{r}_d + \mathbf{c}_d` (centripetal
        :math:`\mathbf{c}_d`) it is

        .. math::
            \mathbf{F}_d = \mathbf{F}^{old}_d - \mathbf{G}_d\,
            \bar{\mathbf{x}}_d\cdot(\mathbf{a}_d - \mathbf{a}^{old}_d),

        so :math:`(\mathcal{M} + \mathbf{B})[\mathbf{a};
        \boldsymbol{\alpha}] = \mathbf{b}` with the 6 x 6 mass matrix
        :math:`\mathcal{M}` (mass, global inertia) and the added mass
        :math:`\mathbf{B} = \sum_d [\mathbf{G}_d; \mathbf{r}_d\times
        \mathbf{G}_d] [\bar{\mathbf{x}}_d; \mathbf{r}_d\times\bar{\mathbf
        {x}}_d]^T` (kept in ``added_mass``). ``F`` and ``T`` are then the
        force and torque that give this motion, and ``F_members``,
        ``T_members`` the fluid's force and torque at the body's whole
        acceleration (with contact sub-steps, this one plus the contacts'
        mean, ``contact_acceleration``). Returns the fluid's force
        and torque at zero acceleration (centripetal only), :math:`\mathbf
        {F}_0, \mathbf{T}_0`."""
        pa = self.members
        xbar = np.c_[pa.xbar_x, pa.xbar_y, pa.xbar_z]
        G = np.c_[pa.gp_x, pa.gp_y, pa.gp_z]
        a_old = np.c_[pa.au, pa.av, pa.aw]
        w = self.omega
        c = cross_rows(w[self.bid], cross_rows(w[self.bid], r))
        # Force at a_d = c_d: the part that does not depend on (a, alpha).
        shift = np.sum(xbar * (c - a_old), axis=1)[:, None] * G
        F0 = self.F_members - self._sum(shift)
        T0 = self.T_members - self._sum(cross_rows(r, shift))
        g6 = np.c_[G, cross_rows(r, G)]
        q6 = np.c_[xbar, cross_rows(r, xbar)]
        B = np.zeros((self.n, 6, 6))
        np.add.at(B, self.bid, g6[:, :, None] * q6[:, None, :])
        self.added_mass = B
        I_world = self._world_inertia()
        rhs = np.c_[F0 + F_other, T0 + T_other - cross_rows(w, self.L)]
        acc = np.linalg.solve(self._mass_matrix(I_world),
                              rhs[..., None])[..., 0]
        a, alpha = acc[:, :3], acc[:, 3:]
        self.F = self.M[:, None] * a
        self.T = (np.einsum('nij,nj->ni', I_world, alpha) +
                  cross_rows(w, self.L))
        # With contact sub-steps the body moved with the contacts' mean
        # acceleration too, and the fluid pushed back on that.
        reaction = np.einsum('nij,nj->ni', B, self.contact_acceleration)
        self.F_members = self.F - F_other - reaction[:, :3]
        self.T_members = self.T - T_other - reaction[:, 3:]
        return F0, T0

    def _world_inertia(self):
        return np.einsum('nij,njk,nlk->nil', self.R, self.I_body, self.R)

    def _mass_matrix(self, I_world):
        """6 x 6 mass matrix of each body, with the added mass."""
        A = self.added_mass.copy()
        A[:, :3, :3] += self.M[:, None, None] * np.eye(3)
        A[:, 3:, 3:] += I_world
        return A

    def kick(self, dt, t=0.0):
        """Half kick to time ``t``; notes which bodies are free then (a
        prescription may end), for the contact sub-steps of the drift."""
        self.v += dt * self.F / self.M[:, None]
        self.L += dt * self.T
        prescribed = self._prescribed(t)
        self._free = np.array([b not in prescribed for b in range(self.n)])
        for b, (v, w, _, _) in prescribed.items():
            self.v[b] = v
            self.L[b] = self.R[b] @ self.I_body[b] @ self.R[b].T @ w
        self.place_members()
        self.mirror()

    def drift(self, dt, iterations=3):
        """Advance positions and orientations over ``dt``; with ``substeps``
        > 1, in that many velocity-Verlet sub-steps of the body contacts
        (multiple time stepping, r-RESPA of Tuckerman et al. 1992: the
        slow fluid force and weight kick in :meth:`kick` over the whole
        step, the stiff contacts inside it). The mean acceleration the
        contacts gave over the step is kept for the dummy pressure."""
        if self.substeps == 1:
            self._rotate_and_translate(dt, iterations)
            self.place_members()
            self.mirror()
            return
        h = dt / self.substeps
        free = self._free
        through_members = self.contact.radius is None
        v0, L0 = self.v.copy(), self.L.copy()
        rates = self._contact_rates()
        for _ in range(self.substeps):
            self._contact_kick(0.5 * h, rates, free)
            self._rotate_and_translate(h, iterations)
            # Without a contact radius bodies touch through their members,
            # which must follow them; disks and spheres touch by centre.
            if through_members:
                self.place_members()
            self.F_contact, self.T_contact = self.contact.forces(self, h)
            rates = self._contact_rates()
            self._contact_kick(0.5 * h, rates, free)
        self.contact_acceleration = np.c_[
            (self.v - v0) / dt, self.omega_of(self.R, (self.L - L0) / dt)]
        self._contact_current = True
        self.place_members()
        self.mirror()

    def _contact_rates(self):
        r"""Rates of change of ``v`` and ``L`` from the contact forces
        alone, through the mass matrix with the dummy pressure's added mass
        (:meth:`solve_implicit_dummy_pressure`): a contact that pushes an
        immersed body pushes the fluid the dummy pressure couples to it,
        as in the single-rate solve. ``L`` changes at
        :math:`\mathbf{I}\boldsymbol{\alpha}`."""
        I_world = self._world_inertia()
        rhs = np.c_[self.F_contact, self.T_contact]
        acc = np.linalg.solve(self._mass_matrix(I_world),
                              rhs[..., None])[..., 0]
        return acc[:, :3], np.einsum('nij,nj->ni', I_world, acc[:, 3:])

    def _contact_kick(self, h, rates, free):
        """Kick of the free bodies by the contacts' ``rates``."""
        dv, dL = rates
        self.v[free] += h * dv[free]
        self.L[free] += h * dL[free]

    def _rotate_and_translate(self, dt, iterations):
        self.x += dt * self.v
        w = self.omega
        for _ in range(iterations):
            R_half = np.einsum('nij,njk->nik', rotation(w, 0.5 * dt), self.R)
            w = self.omega_of(R_half, self.L)
        self.R = orthonormalise(np.einsum('nij,njk->nik', rotation(w, dt),
                                          self.R))

    def mirror(self):
        """Copy the body state into the output particle array."""
        pa = self.array
        pa.x[:], pa.y[:], pa.z[:] = self.x.T
        pa.u[:], pa.v[:], pa.w[:] = self.v.T
        pa.R[:] = self.R.reshape(-1)
        pa.Lx[:], pa.Ly[:], pa.Lz[:] = self.L.T
        pa.wx[:], pa.wy[:], pa.wz[:] = self.omega.T
        pa.fx[:], pa.fy[:], pa.fz[:] = self.F.T
        pa.tx[:], pa.ty[:], pa.tz[:] = self.T.T

    def kinetic_energy(self):
        return (0.5 * self.M * np.sum(self.v ** 2, axis=1) +
                0.5 * np.sum(self.L * self.omega, axis=1))

    def time_step(self, max_angle=0.02):
        """Step that turns the fastest body by at most ``max_angle``."""
        w = np.linalg.norm(self.omega, axis=1).max()
        return max_angle / w if w > 0 else np.inf
