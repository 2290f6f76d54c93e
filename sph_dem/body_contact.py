r"""DEM contact of immersed rigid bodies (:class:`sph_dem.rigid_body.
RigidBodies`), evaluated per body in numpy.

Immersed bodies are few (tens) and large next to the fluid spacing, so
their contacts are found and summed on body level instead of through the
fluid's neighbour search (whose cell size would otherwise grow to a body
diameter). The law is the one of :mod:`sph_dem.contact`, through the same
helper functions: Hertz normal force with :math:`\delta^{1/4}` damping whose
coefficient gives the requested restitution,

.. math::
    F_n = \max(0,\; k_n\delta^{3/2} - \alpha\sqrt{m^* k_n}\,\delta^{1/4}
    v_n), \qquad k_n = \tfrac43 E^*\sqrt{R^*}.

Unlike the DEM spheres, which take end-of-step predicted velocities, the
law takes the bodies' velocity after the sub-step's first half kick. The
lag is half a sub-step; in a head-on collision of two disk bodies at 40 to
80 sub-steps a contact the restitution is within 0.3 % of the requested 0.5
and 1.1-1.7 % low at 0.1 (``tests/test_coupling.py``).

Two kinds of shape:

- bodies with a contact ``radius`` (disks and spheres) touch each other and
  the plane walls with their centre and radius, as DEM spheres do;
- other bodies touch the plane walls through their surface dummy particles,
  each a small sphere of radius ``point_radius`` (half the spacing), with
  the body's mass as :math:`m^*`; the torque follows from where they touch.

A ``gap`` (one or two fluid spacings in the examples) is added to every
contact distance: the contact engages while a layer of fluid particles
still fits between the surfaces, so that no fluid particle is squeezed
into a wall or a body (without it a body of ten times the water density
landing on the bottom pushed fluid particles through the wall). Bodies
then rest a gap apart.

With ``friction`` > 0, disk and sphere bodies also carry the tangential
law of :mod:`sph_dem.contact` (Mindlin spring :math:`k_t = 8G^*\sqrt{R^*
\delta}` with a history per touching pair or body-wall pair, rotated onto
the tangent plane, Tsuji damping, Coulomb cap :math:`\mu F_n`; torque
:math:`(-R_i\mathbf{n})\times\mathbf{F}_t`), through the same helper
:func:`sph_dem.contact.mindlin_tangential_force`; the histories live in a
dictionary and are dropped on separation. Bodies without a radius touch
the walls without friction.
"""

import numpy as np
from scipy.spatial import cKDTree

from .contact import (effective_modulus, effective_shear_modulus,
                      hertz_normal_force, mindlin_tangential_force)
from .materials import (hertz_contact_time, hertz_damping_coefficient,
                        pair_contact_times, tangential_damping_coefficient)


def cross(a, b):
    """Cross product a × b of two 3-vectors, with the operations of
    ``np.cross`` (so the same bits) but without its general broadcasting,
    which costs about 30 µs a call. The contact loops below call it for
    every touching pair: in a settled bed of 54 disks ``np.cross`` took 39 %
    of a stirred-tank step (docs/stirred_tank.md)."""
    return np.array((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]))


class Obstacle:
    """The outer surface of other rigid bodies (e.g. a stirrer with
    prescribed motion) for disk and sphere bodies to touch.

    ``normals`` are the members' outward normals in their initial placement
    (:func:`sph_dem.geometry.surface_normals`); the non-zero ones pick the
    outer members, whose cells the spheres touch. ``material`` is the
    obstacle's, ``point_radius`` half the member spacing. The solid is the
    union of the members' lattice cells (squares or cubes of side
    ``2 point_radius``, turning with the body); a sphere touches the nearest
    point of the nearest outer cell, so a flat face is flat and an edge or
    corner is sharp. (Touching the infinite plane of the nearest member
    instead reached past the paddle's corners: a disk below a moving paddle
    was found 60 % of its radius inside the plane of the paddle's side
    face.)
    ``force`` and ``torque`` (about each obstacle body's centre) hold the
    spheres' push on the obstacle from the last evaluation."""

    checkpoint_state = ('force', 'torque')

    def __init__(self, bodies, normals, material, point_radius):
        outer = np.linalg.norm(normals, axis=1) > 0.0
        self.bodies = bodies
        self.index = np.nonzero(outer)[0]
        self.material = material
        self.point_radius = point_radius
        self.force = np.zeros((bodies.n, 3))
        self.torque = np.zeros((bodies.n, 3))

    def nearest_cell(self, x, candidates, half):
        """Distance from ``x`` to the nearest of the outer cells
        ``candidates`` (indices into :meth:`surface`), that cell's index and
        the unit normal from it to ``x``."""
        b, pa = self.bodies, self.bodies.members
        best = (np.inf, -1, None)
        for p in candidates:
            m = self.index[p]
            R = b.R[b.bid[m]]
            rel = R.T @ (x - np.array([pa.x[m], pa.y[m], pa.z[m]]))
            gap = R @ (rel - np.clip(rel, -half, half))
            d = np.linalg.norm(gap)
            if d < best[0]:
                best = (d, p, gap / d if d > 0.0 else None)
        return best

    def surface(self):
        """Positions, velocities and body numbers of the outer members
        now."""
        pa, k = self.bodies.members, self.index
        return (np.c_[pa.x, pa.y, pa.z][k], np.c_[pa.u, pa.v, pa.w][k],
                self.bodies.bid[k])


class BodyContact:
    """Contact of rigid bodies with each other and with plane walls.

    Parameters
    ----------
    material : :class:`sph_dem.materials.Material`
        Material of the bodies.
    radius : sequence of float or None
        Contact radius of each body (disks, spheres); ``None`` for bodies
        that touch the walls through their surface particles.
    planes : sequence of :class:`sph_dem.scheme.PlaneWall`
    wall_material : Material
        Needed with planes.
    restitution, wall_restitution : float
        Body-body and body-wall restitution, in (0, 1].
    friction, wall_friction : float
        Coulomb coefficients of body-body and body-wall contact (disk and
        sphere bodies); 0 keeps no tangential history. ``wall_friction``
        also applies against obstacles.
    obstacles : sequence of :class:`Obstacle`
        Surfaces of other bodies (stirrers) that disk and sphere bodies
        touch, with the wall restitution.
    point_radius : float
        Radius of a surface particle in wall contact (half the spacing).
    gap : float
        Separation of the surfaces at which contact begins [m], usually the
        fluid spacing.
    v_max, steps_per_contact : float, int
        The time step is the Hertz contact time at impact speed ``v_max``
        of the stiffest pair over ``steps_per_contact``.
    """

    # The tangential springs and the overlap records (:mod:`sph_dem.
    # checkpoint`).
    checkpoint_state = ('history', 'max_overlap', 'max_depth',
                        'largest_overlap')

    def __init__(self, material, radius=None, planes=(), wall_material=None,
                 restitution=1.0, wall_restitution=1.0, point_radius=None,
                 gap=0.0, v_max=1.0, steps_per_contact=50, friction=0.0,
                 wall_friction=0.0, obstacles=()):
        if planes and wall_material is None:
            raise ValueError('BodyContact: plane walls need wall_material, '
                             'the walls\' Material (E, nu, rho), e.g. '
                             'Material(69e9, 0.3, 2700.0) for aluminium.')
        if radius is None and planes and point_radius is None:
            raise ValueError('BodyContact: give radius (one contact radius '
                             'per body, for disks and spheres), or '
                             'point_radius (half the particle spacing) for '
                             'contact through the bodies\' surface '
                             'particles.')
        self.material = material
        self.radius = None if radius is None else np.asarray(radius, float)
        self.planes = list(planes)
        self.wall_material = wall_material
        self.alpha = hertz_damping_coefficient(restitution)
        self.alpha_wall = hertz_damping_coefficient(wall_restitution)
        self.beta_t = tangential_damping_coefficient(restitution)
        self.beta_t_wall = tangential_damping_coefficient(wall_restitution)
        self.friction = friction
        self.wall_friction = wall_friction
        self.history = {}
        self.obstacles = list(obstacles)
        if self.obstacles and self.radius is None:
            raise ValueError('BodyContact: obstacles are touched by bodies '
                             'with a contact radius: give radius (one per '
                             'body, for disks and spheres), or no '
                             'obstacles.')
        self.point_radius = point_radius
        self.gap = gap
        self.v_max = v_max
        self.steps_per_contact = steps_per_contact
        self.max_overlap = 0.0
        self.max_depth = 0.0
        self.largest_overlap = 0.0

    def time_step(self, bodies):
        """Shortest Hertz contact time, at ``v_max``, over
        ``steps_per_contact``: of any two of the bodies' (radius, mass) kinds
        (sphere bodies), or of a kind against a wall or an obstacle. Bodies
        touching through their members have the members' ``point_radius``
        and the body's mass."""
        mat = self.material
        radius = self.radius if self.radius is not None else np.full(
            bodies.n, self.point_radius)
        r, m = np.unique(np.column_stack([radius, bodies.M]), axis=0).T
        times = []
        if self.radius is not None and bodies.n > 1:
            times.append(np.min(pair_contact_times(
                effective_modulus(mat.E, mat.nu, mat.E, mat.nu), r, m,
                self.v_max)))
        others = [self.wall_material] if self.planes else []
        others += [o.material for o in self.obstacles]
        for other in others:
            times.append(np.min(hertz_contact_time(
                effective_modulus(mat.E, mat.nu, other.E, other.nu), r, m,
                self.v_max)))
        return min(times) / self.steps_per_contact if times else np.inf

    def forces(self, bodies, dt=0.0):
        """Contact force and torque on each body, ``(n, 3)`` arrays each.
        ``dt`` is the time since the last call (it advances the tangential
        histories). Also records the largest overlap beyond the contact gap,
        relative to the contact radius, now (``max_overlap``) and over the
        run (``largest_overlap``)."""
        F = np.zeros((bodies.n, 3))
        T = np.zeros((bodies.n, 3))
        self.max_overlap = 0.0
        self.max_depth = 0.0
        if self.radius is not None:
            touching = set()
            self._sphere_pairs(bodies, F, T, dt, touching)
            self._sphere_planes(bodies, F, T, dt, touching)
            for k, obstacle in enumerate(self.obstacles):
                self._sphere_obstacle(k, obstacle, bodies, F, T, dt,
                                      touching)
            self.history = {k: v for k, v in self.history.items()
                            if k in touching}
        elif self.planes:
            self._points_on_planes(bodies, F, T)
        self.largest_overlap = max(self.largest_overlap, self.max_overlap)
        return F, T

    def _record(self, overlap, radius):
        """Track the deepest contact, beyond the gap (``max_overlap``) and
        from where contact begins (``max_depth``), relative to ``radius``."""
        self.max_overlap = max(self.max_overlap, (overlap - self.gap) / radius)
        self.max_depth = max(self.max_depth, overlap / radius)

    def check_start(self, bodies, bound=0.01):
        """Refuse a start in which bodies already press on each other, a
        wall or an obstacle: surfaces closer than the contact ``gap`` by more
        than ``bound`` times the radius would be thrown apart by the Hertz
        force of that whole depth in the first step."""
        self.forces(bodies, 0.0)
        self.history = {}
        if self.max_depth > bound:
            raise ValueError(
                'BodyContact: at the start two surfaces are %.3g radii inside '
                'the contact gap (gap = %g m, bound %g radii), and the contact '
                'force would throw them apart. Place the bodies (and walls, '
                'obstacles) at least the gap apart.'
                % (self.max_depth, self.gap, bound))
        self.largest_overlap = 0.0

    def _hertz(self, overlap, vn, e_star, r_star, m_star, alpha):
        kn = 4.0 / 3.0 * e_star * np.sqrt(r_star)
        return hertz_normal_force(overlap, vn, kn,
                                  alpha * np.sqrt(m_star * kn))

    def _tangential(self, key, normal, vc, fn, g_star, r_star, m_star,
                    beta_t, mu, overlap, dt, touching):
        """Mindlin force of the contact ``key`` (its history kept in
        ``self.history``), for the contact-point velocity ``vc``."""
        touching.add(key)
        h = self.history.setdefault(key, [[0.0], [0.0], [0.0]])
        vt = vc - (vc @ normal) * normal
        kt = 8.0 * g_star * np.sqrt(r_star * overlap)
        ft = [0.0, 0.0, 0.0]
        mindlin_tangential_force(h[0], h[1], h[2], 0, *normal, *vt, kt,
                                 beta_t * np.sqrt(m_star * kt), mu * fn, dt,
                                 ft)
        return np.array(ft)

    def _sphere_pairs(self, bodies, F, T, dt, touching):
        n = bodies.n
        if n < 2:
            return
        mat = self.material
        e_star = effective_modulus(mat.E, mat.nu, mat.E, mat.nu)
        g_star = effective_shear_modulus(mat.E, mat.nu, mat.E, mat.nu)
        w = bodies.omega
        d = bodies.x[:, None, :] - bodies.x[None, :, :]
        dist = np.linalg.norm(d, axis=2)
        reach = self.radius[:, None] + self.radius[None, :] + self.gap
        i_s, j_s = np.nonzero(np.triu(dist < reach, 1))
        for i, j in zip(i_s, j_s):
            normal = d[i, j] / dist[i, j]      # from j to i
            overlap = reach[i, j] - dist[i, j]
            vn = np.dot(bodies.v[i] - bodies.v[j], normal)
            ri, rj = self.radius[i], self.radius[j]
            mi, mj = bodies.M[i], bodies.M[j]
            r_star, m_star = ri * rj / (ri + rj), mi * mj / (mi + mj)
            fn = self._hertz(overlap, vn, e_star, r_star, m_star, self.alpha)
            F[i] += fn * normal
            F[j] -= fn * normal
            if self.friction > 0.0:
                vc = (bodies.v[i] - bodies.v[j] +
                      cross(w[i], -ri * normal) -
                      cross(w[j], rj * normal))
                ft = self._tangential((i, j), normal, vc, fn, g_star, r_star,
                                      m_star, self.beta_t, self.friction,
                                      overlap, dt, touching)
                F[i] += ft
                F[j] -= ft
                T[i] += cross(-ri * normal, ft)
                T[j] += cross(-rj * normal, ft)
            self._record(overlap, min(ri, rj))

    def _sphere_planes(self, bodies, F, T, dt, touching):
        if not self.planes:
            return
        mat, wall = self.material, self.wall_material
        e_star = effective_modulus(mat.E, mat.nu, wall.E, wall.nu)
        g_star = effective_shear_modulus(mat.E, mat.nu, wall.E, wall.nu)
        w = bodies.omega
        for k, plane in enumerate(self.planes):
            p, nrm = np.asarray(plane.point), np.asarray(plane.normal)
            overlap = self.radius + self.gap - (bodies.x - p) @ nrm
            for i in np.nonzero(overlap > 0.0)[0]:
                ri, mi = self.radius[i], bodies.M[i]
                fn = self._hertz(overlap[i], bodies.v[i] @ nrm, e_star, ri,
                                 mi, self.alpha_wall)
                F[i] += fn * nrm
                if self.wall_friction > 0.0:
                    vc = bodies.v[i] + cross(w[i], -ri * nrm)
                    ft = self._tangential(
                        (i, 'plane', k), nrm, vc, fn, g_star, ri, mi,
                        self.beta_t_wall, self.wall_friction, overlap[i], dt,
                        touching)
                    F[i] += ft
                    T[i] += cross(-ri * nrm, ft)
                self._record(overlap[i], ri)

    def _sphere_obstacle(self, k, obstacle, bodies, F, T, dt, touching):
        mat, other = self.material, obstacle.material
        e_star = effective_modulus(mat.E, mat.nu, other.E, other.nu)
        g_star = effective_shear_modulus(mat.E, mat.nu, other.E, other.nu)
        xs, vs, owner = obstacle.surface()
        obstacle.force[:] = 0.0
        obstacle.torque[:] = 0.0
        half = obstacle.point_radius
        reach = self.radius + self.gap + 2.0 * half
        dim = 3 if np.any(xs[:, 2] != xs[0, 2]) else 2
        dist, near = cKDTree(xs).query(
            bodies.x, k=min(2 ** dim + 1, len(xs)),
            distance_upper_bound=float(reach.max()))
        dist, near = dist.reshape(len(bodies.x), -1), near.reshape(
            len(bodies.x), -1)
        w = bodies.omega
        for i in np.nonzero(np.isfinite(dist[:, 0]))[0]:
            found = near[i][np.isfinite(dist[i])]
            height, p, nrm = obstacle.nearest_cell(bodies.x[i], found, half)
            overlap = self.radius[i] + self.gap - height
            if overlap <= 0.0 or height <= 0.0:
                continue
            ri, mi = self.radius[i], bodies.M[i]
            vc = bodies.v[i] + cross(w[i], -ri * nrm) - vs[p]
            fn = self._hertz(overlap, vc @ nrm, e_star, ri, mi,
                             self.alpha_wall)
            f = fn * nrm
            if self.wall_friction > 0.0:
                ft = self._tangential((i, 'obstacle', k), nrm, vc, fn, g_star,
                                      ri, mi, self.beta_t_wall,
                                      self.wall_friction, overlap, dt,
                                      touching)
                T[i] += cross(-ri * nrm, ft)
                f = f + ft
            F[i] += f
            b = owner[p]
            obstacle.force[b] -= f
            obstacle.torque[b] -= cross(bodies.x[i] - ri * nrm -
                                        obstacle.bodies.x[b], f)
            self._record(overlap, ri)

    def _points_on_planes(self, bodies, F, T):
        pa = bodies.members
        mat, wall = self.material, self.wall_material
        e_star = effective_modulus(mat.E, mat.nu, wall.E, wall.nu)
        xm = np.c_[pa.x, pa.y, pa.z]
        vm = np.c_[pa.u, pa.v, pa.w]
        rp = self.point_radius
        for plane in self.planes:
            p, nrm = np.asarray(plane.point), np.asarray(plane.normal)
            overlap = rp + self.gap - (xm - p) @ nrm
            for k in np.nonzero(overlap > 0.0)[0]:
                b = bodies.bid[k]
                fn = self._hertz(overlap[k], vm[k] @ nrm, e_star, rp,
                                 bodies.M[b], self.alpha_wall)
                F[b] += fn * nrm
                T[b] += cross(xm[k] - bodies.x[b], fn * nrm)
                self._record(overlap[k], rp)
