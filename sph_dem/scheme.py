"""The sph_dem scheme: builds only the equation groups a scene needs.

The scene is described by the names of its particle arrays and by its
physical parameters. A term whose parameter is zero, or whose arrays are
absent, is left out altogether (no viscosity when ``nu = 0``, no artificial
viscosity when ``alpha = 0``, no wall group without walls, no body force when
the body force is zero), so that a scene compiles and runs nothing it does
not use.

Equations come in two stages for :class:`KickDriftKickIntegrator`:

- stage 0: continuity with the half-step velocities;
- stage 1: equation of state, wall ghost state, momentum.
"""

from pysph.base import kernels
from pysph.sph.equation import Group, MultiStageEquations
from pysph.sph.scheme import Scheme

from .fluid import (VISCOUS_ETA, BodyForce, ContinuityEquation,
                    DensityDiffusion, LaminarViscosity,
                    LaminarViscosityGhost, LinearEOS,
                    MonaghanArtificialViscosity, PressureGradient)
from .integrator import FluidStep, KickDriftKickIntegrator
from .timestep import describe_time_step, fluid_time_step_limits
from .validation import (require_choice, require_non_negative,
                         require_positive)
from .walls import AdamiWallState

KERNELS = ('QuinticSpline', 'WendlandQuintic', 'CubicSpline')

FLUID_PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
               'au', 'av', 'aw', 'arho', 'gid', 'pid', 'tag')
WALL_PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
              'au', 'av', 'aw', 'ug', 'vg', 'wg', 'wij', 'gid', 'pid', 'tag')
FLUID_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
                'gid', 'pid', 'tag')
WALL_OUTPUT = ('x', 'y', 'z', 'u', 'v', 'w', 'm', 'h', 'rho', 'p',
               'gid', 'pid', 'tag')


class SPHDEMScheme(Scheme):
    """Weakly-compressible SPH with Adami ghost walls.

    Parameters
    ----------
    fluids, walls : list of str
        Names of the fluid and wall particle arrays.
    dim : int
        1, 2 or 3.
    rho0 : float
        Reference density of the fluid [kg/m^3].
    c0 : float
        Artificial sound speed [m/s], usually 10 times the largest expected
        flow speed.
    h0 : float
        Smoothing length [m] (used for the time step).
    nu : float
        Kinematic viscosity [m^2/s]; 0 drops the viscous terms.
    alpha : float
        Monaghan artificial viscosity coefficient; 0 drops the term.
    delta : float
        Density diffusion coefficient (delta-SPH); 0 drops the term.
    gravity : sequence of 3 floats
        Body force per unit mass [m/s^2]; all zero drops the term.
    u_max : float
        Largest expected flow speed [m/s] for the acoustic time-step limit;
        defaults to ``c0 / 10``.
    kernel : str
        One of ``KERNELS``.
    """

    def __init__(self, fluids, walls, dim, rho0, c0, h0, nu=0.0, alpha=0.0,
                 delta=0.1, gravity=(0.0, 0.0, 0.0), u_max=None, kernel='QuinticSpline'):
        self.fluids = list(fluids)
        self.walls = list(walls)
        self.dim = dim
        self.rho0 = rho0
        self.c0 = c0
        self.h0 = h0
        self.nu = nu
        self.alpha = alpha
        self.delta = delta
        self.gravity = tuple(gravity)
        self.u_max = u_max
        self.kernel = kernel
        self.solver = None
        super().__init__(self.fluids, self.walls, dim)

    # ------------------------------------------------------------------
    # Parameters and options
    def attributes_changed(self):
        require_choice('dim', self.dim, (1, 2, 3))
        require_positive('rho0', self.rho0, 'Give the fluid density in kg/m^3.')
        require_positive('c0', self.c0, 'Use about 10 times the largest '
                         'flow speed.')
        require_positive('h0', self.h0, 'The smoothing length is hdx * dx.')
        require_non_negative('nu', self.nu, 'Use 0 for an inviscid fluid.')
        require_non_negative('alpha', self.alpha, 'Use 0 to switch the '
                             'artificial viscosity off.')
        require_non_negative('delta', self.delta, 'Use 0 to switch the '
                             'density diffusion off, 0.1 is usual.')
        require_choice('kernel', self.kernel, KERNELS)
        if len(self.gravity) != 3:
            raise ValueError('gravity must have 3 components, got %r'
                             % (self.gravity,))
        clash = set(self.fluids) & set(self.walls)
        if clash:
            raise ValueError('arrays %s are listed both as fluids and walls'
                             % sorted(clash))

    def add_user_options(self, group):
        group.add_argument(
            '--alpha', action='store', type=float, dest='alpha', default=None,
            help='Artificial viscosity coefficient (0 switches it off).')
        group.add_argument(
            '--delta', action='store', type=float, dest='delta', default=None,
            help='Density diffusion coefficient (0 switches it off).')
        group.add_argument(
            '--kernel', action='store', type=str, dest='kernel', default=None,
            help='SPH kernel, one of %s.' % ', '.join(KERNELS))

    def consume_user_options(self, options):
        given = {k: getattr(options, k) for k in ('alpha', 'delta', 'kernel')
                 if getattr(options, k) is not None}
        self.configure(**given)

    # ------------------------------------------------------------------
    # Time step and solver
    def time_step_limits(self):
        g = sum(c * c for c in self.gravity) ** 0.5
        u_max = 0.1 * self.c0 if self.u_max is None else self.u_max
        return fluid_time_step_limits(self.h0, self.c0, u_max, self.nu, g)

    def time_step(self):
        return min(self.time_step_limits().values())

    def get_kernel(self):
        return getattr(kernels, self.kernel)(dim=self.dim)

    def configure_solver(self, kernel=None, integrator_cls=None,
                         extra_steppers=None, **kw):
        from pysph.solver.solver import Solver
        steppers = {name: FluidStep() for name in self.fluids}
        steppers.update(extra_steppers or {})
        cls = integrator_cls or KickDriftKickIntegrator
        kw.setdefault('dt', self.time_step())
        print('sph_dem: ' + describe_time_step(self.time_step_limits()))
        self.solver = Solver(
            dim=self.dim, integrator=cls(**steppers),
            kernel=kernel or self.get_kernel(), **kw
        )

    # ------------------------------------------------------------------
    # Equations
    def get_equations(self):
        return MultiStageEquations([self._continuity_stage(),
                                    self._force_stage()])

    def _continuity_stage(self):
        sources = self.fluids + self.walls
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
        groups = [Group(equations=[
            LinearEOS(dest=f, sources=None, rho0=self.rho0, c0=self.c0)
            for f in self.fluids
        ], real=False)]
        gx, gy, gz = self.gravity
        if self.walls:
            groups.append(Group(equations=[
                AdamiWallState(dest=w, sources=self.fluids, rho0=self.rho0,
                               c0=self.c0, gx=gx, gy=gy, gz=gz)
                for w in self.walls
            ], real=False))
        groups.append(Group(equations=self._momentum_equations()))
        return groups

    def _momentum_equations(self):
        everything = self.fluids + self.walls
        eqs = []
        for f in self.fluids:
            eqs.append(PressureGradient(dest=f, sources=everything))
            if self.alpha > 0.0:
                eqs.append(MonaghanArtificialViscosity(
                    dest=f, sources=everything, alpha=self.alpha, c0=self.c0))
            if self.nu > 0.0:
                eqs.append(LaminarViscosity(dest=f, sources=self.fluids,
                                            nu=self.nu, eta=VISCOUS_ETA))
                if self.walls:
                    eqs.append(LaminarViscosityGhost(
                        dest=f, sources=self.walls, nu=self.nu))
            if any(self.gravity):
                gx, gy, gz = self.gravity
                eqs.append(BodyForce(dest=f, sources=None, gx=gx, gy=gy,
                                     gz=gz))
        return eqs

    # ------------------------------------------------------------------
    # Particle properties: the one place where they are declared
    def setup_properties(self, particles, clean=True):
        for pa in particles:
            if pa.name in self.fluids:
                props, output = FLUID_PROPS, FLUID_OUTPUT
            elif pa.name in self.walls:
                props, output = WALL_PROPS, WALL_OUTPUT
            else:
                continue
            self._ensure_properties(pa, props, clean)
            pa.set_output_arrays(list(output))
