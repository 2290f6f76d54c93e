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

Force and torque are summed from the members' ``fx, fy, fz`` (contacts,
fluid, weight) with ``numpy.bincount`` over ``body_id``: the cost grows with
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

import numpy as np
from pysph.base.utils import get_particle_array

BODY_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'R', 'Lx', 'Ly', 'Lz',
               'wx', 'wy', 'wz', 'fx', 'fy', 'fz', 'tx', 'ty', 'tz', 'pid',
               'gid', 'tag')


def _skew(w):
    """[w]x for an (n, 3) array: (n, 3, 3)."""
    z = np.zeros(len(w))
    return np.stack([np.stack([z, -w[:, 2], w[:, 1]], -1),
                     np.stack([w[:, 2], z, -w[:, 0]], -1),
                     np.stack([-w[:, 1], w[:, 0], z], -1)], 1)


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
        and spin are fitted to them).
    name : str
        Name of the PySPH array that mirrors the body records.
    inertia : sequence of (3, 3) arrays, optional
        Body-frame inertia of each body about its centre of mass; computed
        from the members if omitted.
    omega : (n, 3) array, optional
        Initial angular velocities; the members' velocities are then set to
        the rigid motion.
    """

    def __init__(self, members, name='bodies', inertia=None, omega=None):
        self.members = members
        self.bid = members.body_id.astype(int)
        n = self.bid.max() + 1
        self.n = n
        m = members.m
        xm = np.c_[members.x, members.y, members.z]
        vm = np.c_[members.u, members.v, members.w]
        self.M = np.bincount(self.bid, m, n)
        self.x = self._sum(m[:, None] * xm) / self.M[:, None]
        self.v = self._sum(m[:, None] * vm) / self.M[:, None]
        self.r_body = xm - self.x[self.bid]     # initial frame = body frame
        self.n_body = (np.c_[members.nx, members.ny, members.nz]
                       if 'nx' in members.properties else None)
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
        self.F = np.zeros((n, 3))
        self.T = np.zeros((n, 3))
        self.array = get_particle_array(
            name=name, x=self.x[:, 0].copy(), y=self.x[:, 1].copy(),
            z=self.x[:, 2].copy(), m=self.M.copy(), h=np.ones(n))
        self.array.add_property('R', stride=9)
        for prop in ('Lx', 'Ly', 'Lz', 'wx', 'wy', 'wz', 'fx', 'fy', 'fz',
                     'tx', 'ty', 'tz'):
            self.array.add_property(prop)
        self.array.set_output_arrays(list(BODY_OUTPUT))
        self.place_members()
        self.mirror()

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
        """Member positions and velocities from the body state."""
        r = np.einsum('nij,nj->ni', self.R[self.bid], self.r_body)
        x = self.x[self.bid] + r
        v = self.v[self.bid] + np.cross(self.omega[self.bid], r)
        pa = self.members
        pa.x[:], pa.y[:], pa.z[:] = x.T
        pa.u[:], pa.v[:], pa.w[:] = v.T
        if self.n_body is not None:
            n = np.einsum('nij,nj->ni', self.R[self.bid], self.n_body)
            pa.nx[:], pa.ny[:], pa.nz[:] = n.T

    def sum_forces(self):
        """Force and torque on each body from its members' fx, fy, fz."""
        pa = self.members
        f = np.c_[pa.fx, pa.fy, pa.fz]
        r = np.c_[pa.x, pa.y, pa.z] - self.x[self.bid]
        self.F = self._sum(f)
        self.T = self._sum(np.cross(r, f))

    def kick(self, dt):
        self.v += dt * self.F / self.M[:, None]
        self.L += dt * self.T
        self.place_members()
        self.mirror()

    def drift(self, dt, iterations=3):
        self.x += dt * self.v
        w = self.omega
        for _ in range(iterations):
            R_half = np.einsum('nij,njk->nik', rotation(w, 0.5 * dt), self.R)
            w = self.omega_of(R_half, self.L)
        self.R = orthonormalise(np.einsum('nij,njk->nik', rotation(w, dt),
                                          self.R))
        self.place_members()
        self.mirror()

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
