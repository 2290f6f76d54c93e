"""The sph_dem scheme: builds only the equation groups a scene needs.

The scene is described by the names of its particle arrays and by its
physical parameters. A term whose parameter is zero, or whose arrays are
absent, is left out altogether: no viscosity when ``nu = 0``, no artificial
viscosity when ``alpha = 0``, no wall group without walls, no body force when
the body force is zero, no fluid equations without fluid, no contact
equations without spheres, no tangential history (equations or arrays)
without friction, no wall contact without plane walls.

With fluid, the equations come in two stages for
:class:`KickDriftKickIntegrator`:

- stage 0: continuity with the half-step velocities;
- stage 1: equation of state, wall ghost state, momentum, DEM contact.

Without fluid there is one stage, the forces.
"""

from dataclasses import dataclass

import numpy as np
from pysph.base import kernels
from pysph.sph.equation import Group, MultiStageEquations
from pysph.sph.scheme import Scheme

from .coupling import FluidForceOnBody, SurfaceRepulsionReaction
from .contact import (DEMBodyForce, HertzMindlinPlaneContact,
                      HertzMindlinSphereContact, HertzPlaneContact,
                      HertzSphereContact, HertzSurfaceContact,
                      HertzSurfaceReaction)
from .fluid import (VISCOUS_ETA, BodyForce, ContinuityEquation,
                    DensityDiffusion, LaminarViscosity,
                    LaminarViscosityGhost, LinearEOS,
                    MonaghanArtificialViscosity, PressureGradient)
from .geometry import AXES, check_faces
from .integrator import (FluidStep, KickDriftKickIntegrator, MemberStep,
                         RigidBodyKDKIntegrator, SphereStep)
from .materials import (Material, effective_modulus, hertz_contact_time,
                        hertz_max_overlap, hertz_damping_coefficient,
                        pair_contact_times, pair_effective,
                        tangential_damping_coefficient)
from .timestep import describe_time_step, fluid_time_step_limits
from .validation import (require_choice, require_non_negative,
                         require_positive)
from .rigid_body import RigidBodies
from .walls import AdamiWallState, BoundaryRepulsion, SurfaceRepulsion

KERNELS = ('QuinticSpline', 'WendlandQuintic', 'CubicSpline')

FLUID_PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
               'au', 'av', 'aw', 'arho', 'gid', 'pid', 'tag')
WALL_PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
              'au', 'av', 'aw', 'ug', 'vg', 'wg', 'wij', 'gid', 'pid', 'tag')
FLUID_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
                'gid', 'pid', 'tag')
WALL_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
               'gid', 'pid', 'tag')
SPHERE_PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'rad',
                'I_inv', 'E', 'poisson', 'wx', 'wy', 'wz', 'fx', 'fy', 'fz',
                'tx', 'ty', 'tz', 'up', 'vp', 'wp', 'wxp', 'wyp', 'wzp',
                'gid', 'pid', 'tag')
MEMBER_PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'fx', 'fy',
                'fz', 'tx', 'ty', 'tz', 'gid', 'pid', 'tag',
                {'name': 'body_id', 'type': 'int'})
# Members that spheres can touch: outward normal, patch area (0 inside the
# body), material.
SURFACE_PROPS = ('nx', 'ny', 'nz', 'area', 'E', 'poisson')
# Members of a body immersed in fluid are its dummy (wall) particles too.
IMMERSED_PROPS = ('p', 'rho', 'au', 'av', 'aw', 'ug', 'vg', 'wg', 'wij',
                  'xbar_x', 'xbar_y', 'xbar_z', 'gp_x', 'gp_y', 'gp_z')
MEMBER_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'body_id', 'gid',
                 'pid', 'tag')
IMMERSED_OUTPUT = ('p', 'rho', 'fx', 'fy', 'fz')
# With the surface safeguard (``body_guard='surface'``): the immersed
# members' surface normals and depth below it (geometry.add_surface_layer),
# a key unique over the scene's bodies, and, on the fluid, the estimate of
# its nearest outer member (walls.SurfaceRepulsion).
GUARDED_PROPS = ('nx', 'ny', 'nz', 'nx2', 'ny2', 'nz2', 'nx3', 'ny3', 'nz3',
                 'depth', 'key')
GUARD_FLUID_PROPS = ('guard_r', 'guard_s', 'guard_vn', 'guard_a', 'guard_nx',
                     'guard_ny', 'guard_nz', 'guard_key')
BODY_GUARDS = ('surface', 'proximity')
SPHERE_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'wx', 'wy', 'wz', 'fx', 'fy',
                 'fz', 'm', 'rad', 'h', 'gid', 'pid', 'tag')


@dataclass(frozen=True)
class PlaneWall:
    """A fixed plane wall for DEM contact: a point on it and its unit normal
    pointing into the domain."""
    point: tuple
    normal: tuple

    def __post_init__(self):
        n = np.asarray(self.normal, float)
        if n.shape != (3,) or abs(np.linalg.norm(n) - 1.0) > 1e-9:
            raise ValueError('PlaneWall normal must be a unit 3-vector, got '
                             '%r' % (self.normal,))
        if np.asarray(self.point, float).shape != (3,):
            raise ValueError('PlaneWall point must be a 3-vector, got %r'
                             % (self.point,))


def box_planes(lo, hi, faces):
    """The DEM plane walls on the named ``faces`` of the box [lo, hi], each
    normal pointing into the box: the contact surfaces of the tank whose
    fluid walls :func:`sph_dem.geometry.box_walls` builds with the same
    ``faces`` (e.g. :func:`sph_dem.geometry.tank_faces`). The planes come
    in the order of ``faces``, which is the order the contact forces on a
    particle are summed in."""
    if len(hi) != len(lo):
        raise ValueError('box_planes: lo has %d coordinates and hi %d; give '
                         'both in 2D (x, y) or both in 3D (x, y, z).'
                         % (len(lo), len(hi)))
    check_faces('box_planes', faces, len(lo))
    planes = []
    for face in faces:
        k = AXES.index(face[1])
        point, normal = [0.0] * 3, [0.0] * 3
        point[:len(lo)] = lo
        if face[0] == '-':
            normal[k] = 1.0
        else:
            point[k], normal[k] = hi[k], -1.0
        planes.append(PlaneWall(tuple(point), tuple(normal)))
    return planes


def contact_substeps_for(dt, contact_step):
    """Contact sub-steps in a step ``dt``: as many as keep each within the
    contact step."""
    return max(1, int(np.ceil(dt / contact_step - 1e-9)))


def named_groups(groups, stage):
    """Name each group after its stage and place in it.

    PySPH names an unnamed ``Group`` 'Group_<n>' with a counter global to
    the process, and the name is written into the generated code that PySPH
    caches by its text. The same scheme built again in one process (the
    test suite, a benchmark comparing two set-ups) thus got other names and
    compiled again, and which ones hit the cache depended on what ran
    before; with names of their own they are compiled once."""
    for k, group in enumerate(groups):
        group.name = '%s_%d' % (stage, k)
    return groups


@dataclass(frozen=True)
class ContactModel:
    """DEM contact settings of a scene.

    restitution, friction : sphere-sphere restitution (0, 1] and Coulomb
        coefficient (0 removes the tangential history altogether).
    wall_restitution, wall_friction : the same against plane walls.
    planes : plane walls (:class:`PlaneWall`); their material is
        ``wall_material``.
    v_max : largest expected impact speed [m/s], for the time step.
    steps_per_contact : the DEM time step is the shortest Hertz contact
        time of the scene (:meth:`SPHDEMScheme.dem_time_step`) divided by
        this.
    n_slots : tangential-history slots per sphere.
    max_overlap : the largest Hertz overlap, as a fraction of the radius,
        that an impact at ``v_max`` may reach; beyond it the small-strain
        Hertz law no longer describes the contact and the scene is refused
        before it runs (soft spheres at high speed).
    """
    restitution: float = 1.0
    friction: float = 0.0
    wall_restitution: float = 1.0
    wall_friction: float = 0.0
    planes: tuple = ()
    wall_material: Material = None
    v_max: float = 1.0
    steps_per_contact: int = 50
    n_slots: int = 16
    max_overlap: float = 0.1

    def __post_init__(self):
        for name in ('restitution', 'wall_restitution'):
            e = getattr(self, name)
            if not 0.0 < e <= 1.0:
                raise ValueError('%s must be in (0, 1], got %r' % (name, e))
        require_non_negative('friction', self.friction)
        require_non_negative('wall_friction', self.wall_friction)
        require_positive('v_max', self.v_max, 'Give the largest expected '
                         'impact speed in m/s.')
        require_positive('steps_per_contact', self.steps_per_contact)
        require_positive('n_slots', self.n_slots)
        if self.planes and self.wall_material is None:
            raise ValueError('wall_material is needed with plane walls: give '
                             'ContactModel(wall_material=Material(E, nu)).')


class SPHDEMScheme(Scheme):
    """Weakly-compressible SPH with Adami ghost walls, and DEM spheres.

    Parameters
    ----------
    fluids, walls, spheres : list of str
        Names of the fluid, wall (ghost) and DEM sphere particle arrays.
        Sphere populations of different sizes and materials share one array
        (per-particle ``rad``, ``E``, ``poisson``, ``rho``).
    dim : int
        1, 2 or 3.
    rho0 : float
        Reference density of the fluid [kg/m^3] (needed with fluid).
    c0 : float
        Artificial sound speed [m/s], usually 10 times the largest expected
        flow speed (needed with fluid).
    h0 : float
        Smoothing length [m] (needed with fluid; the time step uses it).
    nu : float
        Kinematic viscosity [m^2/s]; 0 drops the viscous terms.
    alpha : float
        Monaghan artificial viscosity coefficient; 0 drops the term.
    delta : float
        Density diffusion coefficient (delta-SPH); 0 drops the term.
    repulsion : float
        Range of the no-penetration safeguard against wall and body
        particles over h (:class:`sph_dem.walls.BoundaryRepulsion`); 0
        drops it. The default, 0.75 spacings at h = 1.2 dx, reaches a fluid
        particle at the wall face between two wall particles.
    body_guard : str
        How the safeguard acts on immersed bodies: ``'surface'`` pushes only
        fluid inside a body's surface (:class:`sph_dem.walls.
        SurfaceRepulsion`; the members need their surface normals,
        :func:`sph_dem.geometry.add_surface_layer`), ``'proximity'``
        pushes fluid within the range of any member, as at walls
        (:class:`sph_dem.walls.BoundaryRepulsion`). Walls always use the
        latter.
    gravity : sequence of 3 floats
        Body force per unit mass [m/s^2]; all zero drops the term.
    u_max : float
        Largest expected flow speed [m/s] for the acoustic time-step limit;
        defaults to ``c0 / 10``.
    kernel : str
        One of ``KERNELS``.
    contact : ContactModel
        DEM contact settings (needed with spheres).
    rigid_bodies : list of str
        Names of arrays of rigid-body member particles (``body_id`` per
        particle); their bodies are made by :meth:`make_rigid_bodies`.
    """

    def __init__(self, dim, fluids=(), walls=(), spheres=(), rigid_bodies=(),
                 rho0=None,
                 c0=None, h0=None, nu=0.0, alpha=0.0, delta=0.1,
                 gravity=(0.0, 0.0, 0.0), u_max=None, kernel='QuinticSpline',
                 contact=None, repulsion=0.625, body_guard='surface'):
        self.fluids = list(fluids)
        self.walls = list(walls)
        self.spheres = list(spheres)
        self.rho0 = rho0
        self.c0 = c0
        self.h0 = h0
        self.nu = nu
        self.alpha = alpha
        self.delta = delta
        self.gravity = tuple(gravity)
        self.u_max = u_max
        self.kernel = kernel
        self.contact = contact
        self.repulsion = repulsion
        self.body_guard = body_guard
        self.rigid_bodies = list(rigid_bodies)
        self.bodies = []
        self.solver = None
        super().__init__(self.fluids, self.walls + self.spheres +
                         self.rigid_bodies, dim)

    # ------------------------------------------------------------------
    # Parameters and options
    def attributes_changed(self):
        require_choice('dim', self.dim, (1, 2, 3))
        if self.fluids:
            require_positive('rho0', self.rho0,
                             'Give the fluid density in kg/m^3.')
            require_positive('c0', self.c0, 'Use about 10 times the largest '
                             'flow speed.')
            require_positive('h0', self.h0,
                             'The smoothing length is hdx * dx.')
        elif self.walls:
            raise ValueError('walls (ghost particles) need a fluid; for DEM '
                             'walls use ContactModel(planes=...).')
        require_non_negative('nu', self.nu, 'Use 0 for an inviscid fluid.')
        require_non_negative('alpha', self.alpha, 'Use 0 to switch the '
                             'artificial viscosity off.')
        require_non_negative('delta', self.delta, 'Use 0 to switch the '
                             'density diffusion off, 0.1 is usual.')
        require_non_negative('repulsion', self.repulsion, 'Use 0 to switch '
                             'the no-penetration safeguard off; 0.625 (a '
                             'range of 0.75 dx at h = 1.2 dx) is usual.')
        require_choice('kernel', self.kernel, KERNELS)
        require_choice('body_guard', self.body_guard, BODY_GUARDS)
        if len(self.gravity) != 3:
            raise ValueError('gravity must have 3 components, got %r'
                             % (self.gravity,))
        names = self.fluids + self.walls + self.spheres + self.rigid_bodies
        if len(set(names)) != len(names):
            raise ValueError('an array is listed twice among fluids, walls, '
                             'spheres and rigid_bodies: %s' % names)
        if self.spheres and not isinstance(self.contact, ContactModel):
            raise ValueError('contact: a scene with spheres needs a '
                             'ContactModel, got %r' % (self.contact,))
        if len(self.spheres) > 1:
            raise ValueError('spheres: put every sphere population in one '
                             'array (per-particle rad, E, poisson, rho).')

    def add_user_options(self, group):
        if self.fluids:
            group.add_argument(
                '--alpha', action='store', type=float, dest='alpha',
                default=None,
                help='Artificial viscosity coefficient (0 switches it off).')
            group.add_argument(
                '--delta', action='store', type=float, dest='delta',
                default=None,
                help='Density diffusion coefficient (0 switches it off).')
            group.add_argument(
                '--repulsion', action='store', type=float, dest='repulsion',
                default=None,
                help='Range of the no-penetration safeguard over h (0 '
                'switches it off).')
            group.add_argument(
                '--body-guard', action='store', type=str, dest='body_guard',
                default=None, choices=BODY_GUARDS,
                help='How the safeguard acts on immersed bodies: on fluid '
                'inside the surface only (surface) or on fluid within its '
                'range of any body particle (proximity).')
        group.add_argument(
            '--kernel', action='store', type=str, dest='kernel', default=None,
            help='SPH kernel, one of %s.' % ', '.join(KERNELS))

    def consume_user_options(self, options):
        given = {k: getattr(options, k, None)
                 for k in ('alpha', 'delta', 'kernel', 'repulsion',
                           'body_guard')}
        self.configure(**{k: v for k, v in given.items() if v is not None})

    # ------------------------------------------------------------------
    # Time step and solver
    def time_step_limits(self):
        """Fluid limits (eq. 45); the DEM limit is added by
        :meth:`setup_properties` once the spheres are known."""
        if not self.fluids:
            return {}
        g = sum(c * c for c in self.gravity) ** 0.5
        u_max = 0.1 * self.c0 if self.u_max is None else self.u_max
        return fluid_time_step_limits(self.h0, self.c0, u_max, self.nu, g)

    def time_step(self, spheres=None):
        limits = self.time_step_limits()
        if spheres is not None:
            limits['dem_contact'] = self.dem_time_step(spheres)
        return min(limits.values())

    def dem_time_step(self, pa):
        """Hertz contact time of the shortest contact over
        ``steps_per_contact``: any pair of the spheres' (radius, mass) kinds,
        or a kind against a plane wall, of the stiffest material, at
        ``v_max``. The time goes as (m*^2 / R*)^(1/5), so a pair's is not
        that of the smallest radius with the smallest mass where the
        lightest spheres are not the smallest."""
        c = self.contact
        stiff = Material(pa.E.max(), pa.poisson[np.argmax(pa.E)])
        rad, m = np.unique(np.column_stack([pa.rad, pa.m]), axis=0).T
        times = [np.min(pair_contact_times(effective_modulus(stiff, stiff),
                                           rad, m, c.v_max))]
        if c.planes:
            times.append(np.min(hertz_contact_time(
                effective_modulus(stiff, c.wall_material), rad, m, c.v_max)))
        return min(times) / c.steps_per_contact

    def check_overlap_range(self, pa):
        """Refuse spheres so soft, dense or fast that the elastic Hertz
        overlap at ``v_max`` exceeds ``max_overlap`` of the smaller radius,
        for any pair of the spheres' (radius, mass) kinds and for each kind
        against a plane wall, all of the softest material.

        Every pair is checked because the ratio depends on size: a
        unit-depth disk's mass grows as R^2, so in 2D the overlap ratio goes
        as R^-0.4 and small disks overlap most; in 3D it does not depend on
        size, but a small sphere struck by one ten times larger overlaps
        17 % more than two small ones."""
        c = self.contact
        soft = Material(pa.E.min(), pa.poisson[np.argmin(pa.E)])
        rad, m = np.unique(np.column_stack([pa.rad, pa.m]), axis=0).T
        r_star, m_star = pair_effective(rad, m)
        worst = np.max(hertz_max_overlap(
            effective_modulus(soft, soft), r_star, m_star, c.v_max) /
            np.minimum(rad[:, None], rad[None, :]))
        if c.planes:
            worst = max(worst, np.max(hertz_max_overlap(
                effective_modulus(soft, c.wall_material), rad, m,
                c.v_max) / rad))
        if worst > c.max_overlap:
            raise ValueError(
                'contact: at v_max = %g m/s spheres of E = %g Pa would '
                'overlap by %.0f %% of the smaller radius, beyond the '
                'small-overlap range of the Hertz law (max_overlap = %g). '
                'Use stiffer spheres or a smaller v_max.'
                % (c.v_max, soft.E, 100 * worst, c.max_overlap))

    def get_kernel(self):
        return getattr(kernels, self.kernel)(dim=self.dim)

    def configure_solver(self, kernel=None, integrator_cls=None,
                         extra_steppers=None, **kw):
        from pysph.solver.solver import Solver
        steppers = {name: FluidStep() for name in self.fluids}
        steppers.update({name: SphereStep() for name in self.spheres})
        steppers.update({name: MemberStep() for name in self.rigid_bodies})
        steppers.update(extra_steppers or {})
        if self.rigid_bodies:
            integrator = (integrator_cls or RigidBodyKDKIntegrator)(
                bodies=self.bodies, **steppers)
        else:
            integrator = (integrator_cls or KickDriftKickIntegrator)(
                **steppers)
        limits = self.time_step_limits()
        if limits:
            kw.setdefault('dt', min(limits.values()))
            print('sph_dem: ' + describe_time_step(limits))
        self.solver = Solver(
            dim=self.dim, integrator=integrator,
            kernel=kernel or self.get_kernel(), **kw
        )

    # ------------------------------------------------------------------
    # Equations
    def get_equations(self):
        forces = named_groups(self._force_stage(), 'forces')
        if not self.fluids:
            return forces
        return MultiStageEquations([
            named_groups(self._continuity_stage(), 'continuity'), forces])

    def _continuity_stage(self):
        sources = self.fluids + self.walls + self.rigid_bodies
        eqs = []
        for f in self.fluids:
            eqs.append(ContinuityEquation(dest=f, sources=sources))
            if self.delta > 0.0:
                gx, gy, gz = self.gravity
                eqs.append(DensityDiffusion(
                    dest=f, sources=self.fluids, delta=self.delta,
                    c0=self.c0, rho0=self.rho0, gx=gx, gy=gy, gz=gz))
        return [Group(equations=eqs)]

    def _force_stage(self):
        groups = []
        if self.fluids:
            groups.append(Group(equations=[
                LinearEOS(dest=f, sources=None, rho0=self.rho0, c0=self.c0)
                for f in self.fluids
            ], real=False))
        gx, gy, gz = self.gravity
        if self.fluids and (self.walls or self.rigid_bodies):
            groups.append(Group(equations=[
                AdamiWallState(dest=w, sources=self.fluids, rho0=self.rho0,
                               c0=self.c0, gx=gx, gy=gy, gz=gz)
                for w in self.walls + self.rigid_bodies
            ], real=False))
        if self.fluids:
            groups.append(Group(equations=self._momentum_equations()))
        if self.spheres:
            groups.append(Group(equations=self._contact_equations()))
        if self.rigid_bodies:
            eqs = []
            for b in self.rigid_bodies:
                # Zero the member sums; the bodies add their own weight.
                eqs.append(DEMBodyForce(dest=b, sources=None))
                if self.fluids:
                    eqs.append(FluidForceOnBody(
                        dest=b, sources=self.fluids, nu=self.nu,
                        alpha=self.alpha, c0=self.c0,
                        r0=0.0 if self.surface_guard
                        else self.repulsion * self.h0))
                if self.surface_guard:
                    eqs.append(SurfaceRepulsionReaction(
                        dest=b, sources=self.fluids))
                if self.spheres:
                    eqs.append(HertzSurfaceReaction(
                        dest=b, sources=self.spheres, dim=self.dim,
                        alpha=hertz_damping_coefficient(
                            self.contact.wall_restitution)))
            groups.append(Group(equations=eqs))
        return groups

    @property
    def surface_guard(self):
        """Whether the safeguard acts on fluid inside the bodies' surfaces
        (:class:`sph_dem.walls.SurfaceRepulsion`)."""
        return bool(self.fluids and self.rigid_bodies and
                    self.repulsion > 0.0 and self.body_guard == 'surface')

    def _momentum_equations(self):
        boundaries = self.walls + self.rigid_bodies
        guarded = self.walls if self.surface_guard else boundaries
        everything = self.fluids + boundaries
        eqs = []
        for f in self.fluids:
            eqs.append(PressureGradient(dest=f, sources=everything))
            if self.alpha > 0.0:
                eqs.append(MonaghanArtificialViscosity(
                    dest=f, sources=everything, alpha=self.alpha, c0=self.c0))
            if self.nu > 0.0:
                eqs.append(LaminarViscosity(dest=f, sources=self.fluids,
                                            nu=self.nu, eta=VISCOUS_ETA))
                if boundaries:
                    eqs.append(LaminarViscosityGhost(
                        dest=f, sources=boundaries, nu=self.nu))
            if guarded and self.repulsion > 0.0:
                eqs.append(BoundaryRepulsion(
                    dest=f, sources=guarded, c0=self.c0,
                    r0=self.repulsion * self.h0))
            if self.surface_guard:
                eqs.append(SurfaceRepulsion(
                    dest=f, sources=self.rigid_bodies, c0=self.c0,
                    r0=self.repulsion * self.h0))
            if any(self.gravity):
                gx, gy, gz = self.gravity
                eqs.append(BodyForce(dest=f, sources=None, gx=gx, gy=gy,
                                     gz=gz))
        return eqs

    def _contact_equations(self):
        c = self.contact
        gx, gy, gz = self.gravity
        eqs = []
        for s in self.spheres:
            eqs.append(DEMBodyForce(dest=s, sources=None, gx=gx, gy=gy,
                                    gz=gz))
            alpha = hertz_damping_coefficient(c.restitution)
            if c.friction > 0.0:
                eqs.append(HertzMindlinSphereContact(
                    dest=s, sources=self.spheres, alpha=alpha,
                    beta_t=tangential_damping_coefficient(c.restitution),
                    mu=c.friction, n_slots=c.n_slots))
            else:
                eqs.append(HertzSphereContact(dest=s, sources=self.spheres,
                                              alpha=alpha))
            alpha_w = hertz_damping_coefficient(c.wall_restitution)
            if self.rigid_bodies:
                eqs.append(HertzSurfaceContact(
                    dest=s, sources=self.rigid_bodies, alpha=alpha_w,
                    dim=self.dim))
            wall = dict(E_wall=c.wall_material.E if c.planes else 0.0,
                        poisson_wall=c.wall_material.nu if c.planes else 0.0)
            for k, plane in enumerate(c.planes):
                if c.wall_friction > 0.0:
                    eqs.append(HertzMindlinPlaneContact(
                        dest=s, sources=None, k=k, n_planes=len(c.planes),
                        point=plane.point, normal=plane.normal, alpha=alpha_w,
                        beta_t=tangential_damping_coefficient(
                            c.wall_restitution),
                        mu=c.wall_friction, **wall))
                else:
                    eqs.append(HertzPlaneContact(
                        dest=s, sources=None, point=plane.point,
                        normal=plane.normal, alpha=alpha_w, **wall))
        return eqs

    # ------------------------------------------------------------------
    # Particle properties: the one place where they are declared
    def setup_properties(self, particles, clean=True):
        """Give each array the properties its equations use. For spheres
        this also sets ``I_inv`` and ``h`` from ``rad`` and ``m`` (disk in
        2D, sphere in 3D), adds the tangential-history arrays only with
        friction, and sets the solver's time step to the DEM limit where
        that is shorter, or where the scene has no fluid."""
        for pa in particles:
            if pa.name in self.fluids:
                self._ensure_properties(pa, FLUID_PROPS + (
                    GUARD_FLUID_PROPS if self.surface_guard else ()), clean)
                pa.set_output_arrays(list(FLUID_OUTPUT))
            elif pa.name in self.walls:
                self._ensure_properties(pa, WALL_PROPS, clean)
                pa.set_output_arrays(list(WALL_OUTPUT))
            elif pa.name in self.spheres:
                self._setup_spheres(pa, clean)
            elif pa.name in self.rigid_bodies:
                props = MEMBER_PROPS + (SURFACE_PROPS if self.spheres else ())
                output = MEMBER_OUTPUT
                if self.fluids:
                    props += IMMERSED_PROPS
                    output += IMMERSED_OUTPUT
                if self.surface_guard:
                    props += GUARDED_PROPS
                self._ensure_properties(pa, props, clean)
                pa.set_output_arrays(list(output))

    def fit_contact_substeps(self, dt):
        """The bodies' contact sub-steps for the step ``dt`` the run takes
        where it is not the one :meth:`make_rigid_bodies` saw (PySPH sets
        ``--timestep`` after the particles are made): as many as keep each
        sub-step within the contact step."""
        for bodies in self.bodies:
            if bodies.contact_step is None:
                continue
            n = contact_substeps_for(dt, bodies.contact_step)
            if n != bodies.substeps:
                bodies.substeps = n
                print('sph_dem: --timestep %.4e s: %d body contact '
                      'sub-step(s) of %r a step' % (dt, n,
                                                    bodies.array.name))

    def make_rigid_bodies(self, members, name='bodies', inertia=None,
                          omega=None, max_angle=0.02, mass_properties=None,
                          contact=None, gravity=None, contact_substeps=True):
        """The :class:`RigidBodies` of a member array (after
        :meth:`setup_properties`), stepped by the integrator; add its
        ``array`` to the particles for output. Sets the time step so that no
        body turns by more than ``max_angle`` radians a step, where that is
        shorter than the solver's or the scene has neither fluid nor
        spheres.

        Immersed bodies (a scheme with fluid) need ``mass_properties``
        (:func:`sph_dem.geometry.solid_body`): their members are dummy
        particles whose ``m`` is the fluid's. ``gravity`` overrides the
        scheme's for the bodies (e.g. reduced by buoyancy in a fluid
        without gravity).

        Where the contact needs a shorter step than the fluid, the bodies
        integrate their contacts in sub-steps of each fluid step
        (:meth:`RigidBodies.drift`); ``contact_substeps=False`` lowers the
        step of the whole scene instead (single rate)."""
        if members.name not in self.rigid_bodies:
            raise ValueError('make_rigid_bodies: %r is not among the '
                             'scheme\'s rigid_bodies %s'
                             % (members.name, self.rigid_bodies))
        if self.fluids and mass_properties is None:
            raise ValueError('make_rigid_bodies: bodies immersed in fluid '
                             'need mass_properties (see sph_dem.geometry.'
                             'solid_body); their members carry fluid mass.')
        if self.spheres and np.any(members.E[members.area > 0.0] <= 0.0):
            raise ValueError(
                'make_rigid_bodies: %r has surface patches (area > 0) for the '
                'spheres to touch but no Young\'s modulus there (E = 0 turns '
                'the contact off): set the members\' E and poisson to the '
                'material of its surface.' % members.name)
        if self.surface_guard and not np.any(members.depth > 0.0):
            raise ValueError(
                'make_rigid_bodies: %r has no surface normals, which the '
                'surface safeguard needs (body_guard=\'surface\'): call '
                'sph_dem.geometry.add_surface_layer on the members, or use '
                'body_guard=\'proximity\'.' % members.name)
        if self.surface_guard:
            first = sum(b.members.get_number_of_particles()
                        for b in self.bodies)
            members.key[:] = first + np.arange(
                members.get_number_of_particles())
        bodies = RigidBodies(members, name=name, inertia=inertia,
                             omega=omega, mass_properties=mass_properties,
                             gravity=self.gravity if gravity is None
                             else gravity, contact=contact)
        self.bodies.append(bodies)
        if self.solver is not None:
            dt = bodies.time_step(max_angle)     # inf when nothing spins
            if dt < self.solver.dt or (
                    np.isfinite(dt) and not (self.fluids or self.spheres)):
                self.solver.dt = dt
            if contact is not None:
                dt_contact = contact.time_step(bodies)
                if contact_substeps and self.fluids:
                    bodies.contact_step = dt_contact
                    bodies.substeps = contact_substeps_for(self.solver.dt,
                                                           dt_contact)
                elif dt_contact < self.solver.dt:
                    self.solver.dt = dt_contact
                print('sph_dem: body contact step %.4e s, %d sub-step(s) '
                      'per step of %.4e s' % (dt_contact, bodies.substeps,
                                              self.solver.dt))
        return bodies

    def _setup_spheres(self, pa, clean):
        c = self.contact
        props = list(SPHERE_PROPS)
        if c.friction > 0.0:
            props += [{'name': 'dem_id', 'type': 'int'},
                      {'name': 'tng_id', 'type': 'int', 'stride': c.n_slots,
                       'default': -1},
                      {'name': 'tng_seen', 'type': 'int',
                       'stride': c.n_slots},
                      {'name': 'tng_n', 'type': 'int'},
                      {'name': 'contact_overflow', 'type': 'int'}]
            props += [{'name': n, 'stride': c.n_slots}
                      for n in ('tng_x', 'tng_y', 'tng_z')]
        if c.planes and c.wall_friction > 0.0:
            props += [{'name': n, 'stride': len(c.planes)}
                      for n in ('tw_x', 'tw_y', 'tw_z')]
        self._ensure_properties(pa, props, clean)
        if not pa.get_number_of_particles():
            return
        require_positive('rad', pa.rad.min(), 'Every sphere needs a radius.')
        self.check_overlap_range(pa)
        shape = 0.5 if self.dim == 2 else 0.4
        pa.I_inv[:] = 1.0 / (shape * pa.m * pa.rad ** 2)
        for v in ('u', 'v', 'w', 'wx', 'wy', 'wz'):
            pa.get(v + 'p')[:] = pa.get(v)
        if c.friction > 0.0:
            pa.dem_id[:] = np.arange(pa.get_number_of_particles())
        # The neighbour search finds pairs closer than the support of the
        # larger sphere; make that support its diameter: any touching pair.
        pa.h[:] = 2.0 * pa.rad / self.get_kernel().radius_scale
        pa.set_output_arrays(list(SPHERE_OUTPUT))
        if self.solver is not None:
            dt = self.time_step(spheres=pa)
            if dt < self.solver.dt or not self.fluids:
                self.solver.dt = dt
            print('sph_dem: DEM time step %.4e s (Hertz contact time at '
                  'v_max = %g m/s over %d)' % (self.dem_time_step(pa),
                                               c.v_max, c.steps_per_contact))
