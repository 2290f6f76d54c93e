"""Application base for sph_dem examples.

Adds to PySPH's ``Application`` what every example needs:

- ``run()`` also post-processes (PySPH's does not) and writes
  ``results.json``;
- a :class:`~sph_dem.validation.Watchdog` checked after steps; when it fires,
  the current state is dumped beside the outputs written so far, a
  ``results.json`` with ``status: "unstable"`` is written, and the run stops
  with ``SystemExit`` carrying the message;
- ``OMP_WAIT_POLICY=PASSIVE`` by default, since two OpenMP runs on a small
  machine otherwise slow each other down by an order of magnitude;
- with ``self.recorded_bodies`` set (a :class:`~sph_dem.rigid_body.
  RigidBodies`), a :class:`~sph_dem.analysis.BodyHistory` recorded every
  ``record_every`` steps and saved as ``bodies.npz`` in the output
  directory, also when a run stops early;
- neighbour caching on by default (PySPH's ``--cache-nnps``): the
  kick-drift-kick step evaluates two stages per neighbour update, and the
  cache saves about 20 % of the step (measured on the 20k-particle tank);
- in an example that calls :meth:`~SPHDEMApplication.add_resume_option`, a
  checkpoint (:mod:`sph_dem.checkpoint`) after each output, and
  ``--resume`` to continue a run that was stopped (a session ended, the
  machine went down) from it; such a run holds its output directory while
  it goes (``run.pid``), and results.json names the code of each of its
  parts (``code_versions``: the start, then each resume).
"""

import atexit
import importlib.util
import os
import time
import warnings

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

import numpy as np  # noqa: E402

from pysph.solver.application import Application  # noqa: E402

from .analysis import (BodyHistory, git_version, read_results,  # noqa: E402
                       run_summary, write_results)
from .checkpoint import (check_same_options,  # noqa: E402
                         claim_output_dir, read_checkpoint,
                         remove_outputs_after, restore_checkpoint,
                         write_checkpoint)
from .validation import SimulationUnstable  # noqa: E402

# PySPH 1.0b2 writes a property it does not output as a dataset with
# neither data nor dtype, which h5py 3.16 deprecates: once per output, not a
# fault of the run.
warnings.filterwarnings('ignore', message='Creating a dataset without '
                        'passing data or dtype', module='pysph.solver.output')


EXAMPLES_DIR = os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), 'examples')


def load_example(name):
    """Import the example script ``examples/<name>.py`` of this checkout as
    a module (not run: an example runs only as ``__main__``), for
    automate.py, the tests and the benchmarks, which reuse an example's
    constants, geometry or Application. The examples are scripts beside the
    package, not part of it: they are found from a clone, with sph_dem
    installed from it (``pip install -e .``)."""
    path = os.path.join(EXAMPLES_DIR, name + '.py')
    if not os.path.isfile(path):
        there = sorted(f[:-3] for f in os.listdir(EXAMPLES_DIR)
                       if f.endswith('.py')) \
            if os.path.isdir(EXAMPLES_DIR) else []
        raise FileNotFoundError(
            'no example %r: %s does not exist. Name a script of %s without '
            '".py" (%s), from a clone with sph_dem installed from it '
            '(pip install -e .).' % (name, path, EXAMPLES_DIR,
                                     ', '.join(there) or 'none there'))
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class SPHDEMApplication(Application):
    """Base class of the examples; subclasses set ``case`` and
    ``self.watchdog`` (in ``create_particles``) and implement
    ``post_process`` by calling :meth:`save_results`."""

    case = 'unnamed'
    watchdog = None
    recorded_bodies = None
    record_every = 10
    # Options that may change when a run is resumed: they change neither the
    # physics nor the outputs.
    RESUME_FREE_OPTIONS = ('resume', 'quiet', 'loglevel', 'logfile',
                           'print_log', 'max_steps', 'openmp', 'with_openmp',
                           'omp_schedule', 'profile', 'suppress_warnings',
                           'post_process', 'output_dir')
    # What a run writes besides PySPH's outputs and its checkpoint; a fresh
    # start removes those of an earlier run in the same directory.
    RUN_RECORDS = ('results.json', 'bodies.npz', 'history.npz')

    def initialize(self):
        self.cache_nnps = True
        self.resumed_at = []
        self.earlier_code_versions = []
        self._checkpoint_count = None
        self._run_time_before = 0.0
        self._start = None

    # ------------------------------------------------------------------
    # Checkpoints
    def add_resume_option(self, group):
        """Offer ``--resume`` and write a checkpoint after each output."""
        group.add_argument(
            '--resume', action='store_true', default=False,
            help='Continue the run in the output directory from its last '
            'checkpoint (written after each output), with the options it '
            'was started with.')

    @property
    def checkpointing(self):
        return hasattr(self.options, 'resume')

    @property
    def checkpoint_state(self):
        """The application's own attributes that change during a run (its
        records), kept in checkpoints."""
        return ('body_history',) if self.recorded_bodies is not None else ()

    @property
    def checkpoint_file(self):
        return os.path.join(self.output_dir, 'checkpoint.pkl')

    def checkpointed(self):
        """``{name: object}`` whose ``checkpoint_state`` a checkpoint keeps:
        this application, the scheme's rigid bodies, their contacts and the
        contacts' obstacles."""
        objects = {'application': self}
        for k, bodies in enumerate(self.scheme.bodies):
            objects['bodies_%d' % k] = bodies
            if bodies.contact is not None:
                objects['contact_%d' % k] = bodies.contact
                for j, obstacle in enumerate(bodies.contact.obstacles):
                    objects['obstacle_%d_%d' % (k, j)] = obstacle
        return objects

    def _setup_logging(self):
        """PySPH's log, once this run holds the output directory: a second
        run refused there neither writes to its log nor removes anything."""
        if self.checkpointing:
            atexit.register(claim_output_dir(self.output_dir, self.fname))
        super()._setup_logging()

    def _create_particles(self, particle_factory, *args, **kw):
        """The scene from ``create_particles``; resumed, the checkpoint
        then copied into it (before the neighbour search is built), and the
        outputs written after it removed. A fresh start removes the outputs,
        records and checkpoint of an earlier run in the same directory."""
        caught = []
        try:
            with warnings.catch_warnings(record=True) as caught:
                super()._create_particles(particle_factory, *args, **kw)
        finally:
            # A rigid bodies' array holds one particle per body, for output
            # and checkpoints, and is in no kernel sum: PySPH's warning that
            # its h is 0 is not a fault of the scene. Others are passed on.
            zero_h = {"'h' for particle array '%s' is 0.0" % b.array.name
                      for b in self.scheme.bodies}
            for w in caught:
                if str(w.message) not in zero_h:
                    warnings.warn_explicit(w.message, w.category, w.filename,
                                           w.lineno)
        if not self.checkpointing:
            return
        if self.options.resume:
            data = read_checkpoint(self.checkpoint_file)
            check_same_options(data['parameters'], self.parameters(),
                               self.RESUME_FREE_OPTIONS,
                               defaults={k: self.arg_parse.get_default(k)
                                         for k in self.parameters()})
            if 'scheme' in data:    # older checkpoints do not hold it
                check_same_options(data['scheme'], self.scheme_settings())
            restore_checkpoint(data, self.solver, self.particles,
                               self.checkpointed())
            self.solver.integrator.resumed = True
            self._checkpoint_count = self.solver.count
            self._run_time_before = data['run_time_s']
            self.resumed_at = data['resumed_at'] + [self.solver.t]
            # Checkpoints written before they named the code: unknown.
            self.earlier_code_versions = data.get(
                'code_versions', ['unknown'] * len(self.resumed_at))
            print('sph_dem: resuming at t = %.6g s, step %d.'
                  % (self.solver.t, self.solver.count))
        else:
            for name in ('checkpoint.pkl',) + self.RUN_RECORDS:
                if os.path.exists(os.path.join(self.output_dir, name)):
                    os.remove(os.path.join(self.output_dir, name))
        stale = remove_outputs_after(self.output_dir, self.fname,
                                     self.solver.count if self.resumed_at
                                     else -1)
        if stale:
            print('sph_dem: removed outputs written after step %d: %s'
                  % (self.solver.count, ', '.join(stale)))

    def _configure_solver(self):
        """PySPH's, then the bodies' contact sub-steps fitted to a
        ``--timestep`` (:meth:`~sph_dem.scheme.SPHDEMScheme.
        fit_contact_substeps`)."""
        super()._configure_solver()
        if self.options.time_step is not None and \
                hasattr(self.scheme, 'fit_contact_substeps'):
            self.scheme.fit_contact_substeps(self.solver.dt)

    def solve(self):
        """PySPH's solve, with the clock of :meth:`run_time` started (also
        for a caller that solves without :meth:`run`, as the benchmarks
        do)."""
        self._start = time.perf_counter()
        super().solve()

    @property
    def code_versions(self):
        """The code of each part of the run: its start, then each resume
        (:func:`~sph_dem.analysis.git_version`; None where a caller solves
        without :meth:`run`)."""
        return self.earlier_code_versions + [getattr(self, 'code_version',
                                                     None)]

    def run_time(self):
        """Wall time of the solve so far, over all resumed parts."""
        return self._run_time_before + time.perf_counter() - self._start

    def _output_written(self, count):
        base = os.path.join(self.output_dir, '%s_%05d' % (self.fname, count))
        return any(os.path.exists(base + ext) for ext in ('.hdf5', '.npz'))

    def pre_step(self, solver):
        """A checkpoint after each output: here the next step has not
        begun, and the arrays hold the accelerations it starts from."""
        if self.checkpointing and solver.count != self._checkpoint_count \
                and self._output_written(solver.count):
            write_checkpoint(self.checkpoint_file, solver, self.particles,
                             self.checkpointed(),
                             parameters=self.parameters(),
                             scheme=self.scheme_settings(),
                             run_time_s=self.run_time(),
                             resumed_at=self.resumed_at,
                             code_versions=self.code_versions)
            self._checkpoint_count = solver.count

    def post_step(self, solver):
        if self.watchdog is not None:
            self.watchdog(solver)
        if self.recorded_bodies is not None and \
                solver.count % self.record_every == 0:
            self.body_history.record(self.state_time(solver),
                                     self.recorded_bodies)

    @property
    def body_history_file(self):
        return os.path.join(self.output_dir, 'bodies.npz')

    def _save_body_history(self):
        if self.recorded_bodies is not None:
            self.body_history.record(self.solver.t, self.recorded_bodies)
            self.body_history.save(self.body_history_file)

    @staticmethod
    def state_time(solver):
        """Time of the particle state seen in ``post_step``: PySPH calls it
        after the step but before it advances ``solver.t``."""
        return solver.t + solver.dt

    def start_records(self):
        """Start the record of ``recorded_bodies`` with the initial state,
        before the first step (a resumed run has its record back from the
        checkpoint). :meth:`run` calls it after ``setup``; so must a script
        that drives the solver itself (the benchmarks)."""
        if self.recorded_bodies is not None and not self.resumed_at:
            self.body_history = BodyHistory()
            self.body_history.record(self.solver.t, self.recorded_bodies)

    def run(self, argv=None):
        self.setup(argv)
        self.start_records()
        # The code that runs, named in results.json (the tree may change
        # during a long run).
        self.code_version = git_version()
        try:
            try:
                self.solve()
            except RuntimeError as exc:
                if 'NNPS' not in str(exc):
                    raise
                raise SimulationUnstable(
                    'the neighbour search failed (%s): particles have flown '
                    'far apart.' % exc) from exc
            if self.watchdog is not None:
                self.watchdog.check(self.particles, self.solver.t)
        except SimulationUnstable as exc:
            self.solver.dump_output()
            self._save_body_history()
            self._write_info(self.info_filename, completed=False,
                             cpu_time=self.run_time(),
                             resumed_at=self.resumed_at,
                             code_versions=self.code_versions)
            write_results(self.output_dir, self.case, self.parameters(),
                          self._summary(), errors={}, curves={},
                          status='unstable', message=str(exc),
                          code_version=self.code_version,
                          scheme=self.scheme_settings())
            raise SystemExit('sph_dem: run stopped: %s Outputs so far are in '
                             '%s' % (exc, self.output_dir))
        self._write_info(self.info_filename, completed=True,
                         cpu_time=self.run_time(), resumed_at=self.resumed_at,
                         code_versions=self.code_versions)
        self._save_body_history()
        self.post_process(self.info_filename)

    def parameters(self):
        """The run's command-line options (the JSON-friendly ones)."""
        return {k: v for k, v in vars(self.options).items()
                if isinstance(v, (int, float, str, bool, type(None)))}

    # What the scheme runs with, whether from an option or the example's
    # default (an option left out reads None in ``parameters``).
    SCHEME_SETTINGS = ('kernel', 'h0', 'c0', 'nu', 'alpha', 'delta',
                       'repulsion', 'body_guard')

    def scheme_settings(self):
        """The scheme's kernel, smoothing length, sound speed, viscosity,
        diffusion and safeguard, as the run uses them."""
        return {k: getattr(self.scheme, k) for k in self.SCHEME_SETTINGS
                if hasattr(self.scheme, k)}

    def _summary(self):
        return run_summary(self.output_dir, self.info_filename, self.fname)

    def step_history(self):
        """The per-step records ``self.history`` (lists of numbers, from
        ``post_step``): saved to ``history.npz`` in the output directory when
        this process ran the steps, and read back from it, so that
        post-processing alone (``--post-process``) sees the same arrays.
        Call it after ``read_info``, which sets the output directory."""
        path = os.path.join(self.output_dir, 'history.npz')
        if getattr(self, 'history', None):
            np.savez(path, **self.history)
        return dict(np.load(path))

    @staticmethod
    def new_figure(*args, **kw):
        """A figure and its axes, ``pyplot.subplots(*args, **kw)``, drawn
        without a display (matplotlib's Agg backend); write it with
        :meth:`save_figure`."""
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        return plt.subplots(*args, **kw)

    def save_figure(self, fig, name):
        """Lay ``fig`` out, write it to ``name`` in the output directory at
        150 dpi and close it."""
        import matplotlib.pyplot as plt
        fig.tight_layout()
        fig.savefig(os.path.join(self.output_dir, name), dpi=150)
        plt.close(fig)

    def save_results(self, errors, curves, **extra):
        """Write results.json. Post-processing alone (``--post-process``)
        keeps the code version of the run from its earlier results.json
        ('unknown' without one) and names its own as
        ``post_processed_with``."""
        version = getattr(self, 'code_version', None)
        if version is None:     # post-processing alone
            extra = dict(extra, post_processed_with=git_version())
            version = 'unknown'
            if os.path.exists(os.path.join(self.output_dir, 'results.json')):
                version = read_results(self.output_dir).get('code_version',
                                                            version)
        return write_results(self.output_dir, self.case, self.parameters(),
                             self._summary(), errors, curves,
                             code_version=version,
                             scheme=self.scheme_settings(), **extra)


def draw_disks(ax, x, y, diameter, colours):
    """Disks (or spheres seen in projection) of ``diameter`` at ``(x, y)``,
    to the scale of the axes' data units, filled with ``colours``."""
    from matplotlib.collections import EllipseCollection
    ax.add_collection(EllipseCollection(
        diameter, diameter, 0.0, units='xy', offsets=np.c_[x, y],
        offset_transform=ax.transData, facecolors=colours))


class StirredTankApplication(SPHDEMApplication):
    """What the stirred-tank examples (2D and 3D) share: particles (rigid
    bodies with body-level contact) stirred by a prescribed stirrer.

    ``create_particles`` of a subclass makes the stirrer with
    :meth:`make_stirrer` and then the particles' bodies with
    :meth:`make_particle_bodies`; ``FINAL_TIME`` is the run's default end.
    Then, during the run:

    - every step, the largest contact overlap beyond the gap must stay
      below ``--max-overlap`` times the radius;
    - every ``FluidWatch.every`` steps, the fluid volume (from density)
      within ``VOLUME_BOUND`` of the start and no fluid inside the stirrer
      (:class:`sph_dem.validation.FluidWatch`);
    - every ``record_every`` steps, the stirrer's position, velocity, the
      fluid's force and torque on it and the particles' push on it, saved
      as ``stirrer.npz``; :meth:`stirrer_series` reads them back with the
      power.

    A violation stops the run with a message, keeping the outputs.
    """

    RESUME_FREE_OPTIONS = SPHDEMApplication.RESUME_FREE_OPTIONS + (
        'snapshots',)
    RUN_RECORDS = SPHDEMApplication.RUN_RECORDS + ('stirrer.npz',)
    VOLUME_BOUND = 0.01
    MAX_OVERLAP = 0.01
    # The study's materials: particles E = 1e9 Pa, nu = 0.23, mu = 0.5;
    # walls and stirrer E = 69e9 Pa, nu = 0.3.
    PARTICLE = dict(E=1e9, nu=0.23)
    WALL = dict(E=69e9, nu=0.3, rho=2700.0)
    MU = 0.5

    def add_stirred_tank_options(self, group, speed=1.0, hdx=1.2):
        group.add_argument('--speed', type=float, default=speed,
                           help='Paddle speed or blade tip speed [m/s].')
        group.add_argument('--density', type=float, default=1050.0,
                           help='Particle density [kg/m^3].')
        group.add_argument('--densities', default=None,
                           help='Mixed population: densities of populations '
                           '0 and 1, e.g. 1050,2500.')
        group.add_argument('--hdx', type=float, default=hdx,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--max-overlap', type=float,
                           default=self.MAX_OVERLAP, dest='max_overlap',
                           help='Stop when a contact overlaps by more than '
                           'this fraction of the radius beyond the gap.')
        group.add_argument('--single-rate', action='store_true',
                           dest='single_rate', default=False,
                           help='Step the whole scene at the contact time '
                           'step instead of sub-stepping the contacts.')
        group.add_argument('--n-frames', type=int, default=40,
                           dest='n_frames', help='Outputs (and GIF frames).')
        group.add_argument('--snapshots', default=None,
                           help='Times of the snapshot figures [s], e.g. '
                           '0,2,5,11 (default: start, middle and end).')
        group.add_argument('--disk-jitter', type=float, default=0.0,
                           dest='disk_jitter',
                           help='Move each disk\'s (3D: sphere\'s) start by a '
                           'random displacement of up to this length [m] '
                           '(drawn with --seed), for repeats of a case: the '
                           'particles\' flow amplifies it, and each repeat is '
                           'another sample of the case. At most 0.05 D.')
        group.add_argument('--seed', type=int, default=0,
                           help='Seed of --disk-jitter\'s displacements.')
        self.add_resume_option(group)

    def consume_stirred_tank_options(self, diameter):
        """Check the shared options, for particles of ``diameter`` D that
        start 0.1 D beyond their contact gap apart; ``self.rho``: the two
        populations' densities."""
        from .validation import require_positive
        o = self.options
        # Each particle moved by up to half the spare gap: neighbours start
        # at least the contact gap apart.
        if not 0.0 <= o.disk_jitter <= 0.05 * diameter:
            raise ValueError('--disk-jitter must be from 0 to 0.05 D = %g m '
                             '(half the spare gap between neighbouring '
                             'particles), got %g; repeats use about D / '
                             '1000.' % (0.05 * diameter, o.disk_jitter))
        if o.seed < 0:
            raise ValueError('--seed must be a whole number from 0, got %d.'
                             % o.seed)
        require_positive('--speed', o.speed)
        require_positive('--density', o.density)
        require_positive('--hdx', o.hdx)
        require_positive('--max-overlap', o.max_overlap)
        if o.n_frames < 1:
            raise ValueError('--n-frames must be at least 1 (outputs, and '
                             'checkpoints, during the run), got %d.'
                             % o.n_frames)
        self.snapshot_times = None
        if o.snapshots is not None:
            try:
                times = np.array(o.snapshots.split(','), float)
            except ValueError:
                times = np.array([np.nan])
            if not np.all(np.isfinite(times) & (times >= 0)):
                raise ValueError('--snapshots must be times >= 0 in seconds, '
                                 'e.g. 0,2,5,11, got %r.' % o.snapshots)
            self.snapshot_times = list(times)
        if o.densities is None:
            self.rho = (o.density, o.density)
            return
        try:
            self.rho = tuple(float(r) for r in o.densities.split(','))
        except ValueError:
            self.rho = ()
        if len(self.rho) != 2 or not all(np.isfinite(r) and r > 0
                                         for r in self.rho):
            raise ValueError('--densities must be two positive numbers, e.g. '
                             '1050,2500, got %r.' % o.densities)

    def configure_scheme(self):
        tf = self.options.final_time or self.FINAL_TIME
        self.scheme.configure_solver(
            tf=tf, pfreq=10**9, output_at_times=np.linspace(
                0, tf, self.options.n_frames + 1)[1:])

    def make_stirrer(self, fluid, members, name, mass, motion, inside,
                     coords):
        """The stirrer (after the scheme's ``setup_properties``): one rigid
        body of the array ``members`` (its dummy particles at ``coords``,
        from ``inside(x, y[, z])``, its shape at the start), with
        :class:`~sph_dem.rigid_body.MassProperties` ``mass``, moving as
        ``motion`` prescribes; a contact obstacle for the particles; and
        the checks and records of the run."""
        from .body_contact import Obstacle
        from .geometry import shrunk, surface_normals
        from .validation import FluidWatch
        stirrer = self.scheme.make_rigid_bodies(
            members, name=name + '_body', mass_properties=[mass])
        stirrer.prescribe(0, motion)
        self.stirrer = stirrer
        self.obstacle = Obstacle(stirrer, surface_normals(
            inside, coords, self.dx), self.wall_material(), 0.5 * self.dx)
        self.fluid_watch = FluidWatch(fluid, [(
            stirrer, 0, shrunk(inside, 0.5 * self.dx, len(coords)),
            stirrer.x[0].copy())], volume_bound=self.VOLUME_BOUND)
        self.stirrer_log = {k: [] for k in ('t', 'x', 'v', 'omega', 'F_fluid',
                                            'T_fluid', 'F_particles',
                                            'T_particles')}

    @property
    def checkpoint_state(self):
        return super().checkpoint_state + ('stirrer_log',)

    def checkpointed(self):
        return {**super().checkpointed(), 'fluid_watch': self.fluid_watch}

    def wall_material(self):
        from .materials import Material
        return Material(**self.WALL)

    def make_particle_bodies(self, members, name, masses, radius, planes,
                             v_max):
        """``self.bodies``: the particles' rigid bodies, touching each other,
        the ``planes`` and the stirrer (after :meth:`make_stirrer`) with
        restitution 0.5 and a contact gap of one spacing; contacts in
        sub-steps unless ``--single-rate``."""
        from .body_contact import BodyContact
        from .materials import Material
        contact = BodyContact(
            Material(self.PARTICLE['E'], self.PARTICLE['nu'], max(self.rho)),
            radius=radius, planes=planes, wall_material=self.wall_material(),
            restitution=0.5, wall_restitution=0.5, friction=self.MU,
            wall_friction=self.MU, gap=self.dx, obstacles=[self.obstacle],
            v_max=v_max)
        self.bodies = self.scheme.make_rigid_bodies(
            members, name=name, mass_properties=masses, contact=contact,
            contact_substeps=not self.options.single_rate)
        self.recorded_bodies = self.bodies
        return self.bodies

    def post_step(self, solver):
        super().post_step(solver)
        t = self.state_time(solver)
        self.fluid_watch(solver, t)
        overlap = self.bodies.contact.max_overlap
        if overlap > self.options.max_overlap:
            raise SimulationUnstable(
                'a particle overlaps another particle, a wall or the stirrer '
                'by %.1f %% of its radius beyond the contact gap at t = %.4g '
                's (bound %g %%, --max-overlap).'
                % (100 * overlap, t, 100 * self.options.max_overlap))
        if solver.count % self.record_every == 0:
            s, log = self.stirrer, self.stirrer_log
            for key, value in (('t', t), ('x', s.x[0]), ('v', s.v[0]),
                               ('omega', s.omega[0]),
                               ('F_fluid', s.F_members[0]),
                               ('T_fluid', s.T_members[0]),
                               ('F_particles', self.obstacle.force[0]),
                               ('T_particles', self.obstacle.torque[0])):
                log[key].append(np.copy(value))

    def _save_body_history(self):
        super()._save_body_history()
        if getattr(self, 'stirrer_log', None):
            np.savez(os.path.join(self.output_dir, 'stirrer.npz'),
                     largest_overlap=self.bodies.contact.largest_overlap,
                     centre0=self.fluid_watch.inside[0][3],
                     name=self.stirrer.array.name,
                     **{k: np.asarray(v) for k, v in self.stirrer_log.items()})

    def stirrer_series(self):
        """The stirrer's records and the power it puts into fluid and
        particles [W] (per unit depth in 2D)."""
        from .stirrers import stirrer_power
        st = dict(np.load(os.path.join(self.output_dir, 'stirrer.npz')))
        st['power'] = stirrer_power(st['F_fluid'] + st['F_particles'],
                                    st['T_fluid'] + st['T_particles'],
                                    st['v'], st['omega'])
        return st

    def stability(self, inside, dim):
        """Stability and conservation over the outputs: largest overlap
        beyond the gap / R, largest change of fluid volume (from density)
        and mass, most fluid particles inside the stirrer (``inside`` its
        shape at the start)."""
        from .analysis import fluid_inside_body, load_output, output_files
        from .geometry import shrunk
        volume, mass = [], []
        for fname in output_files(self.output_dir, self.fname):
            f = load_output(fname)[0]['fluid']
            volume.append(np.sum(f.m / f.rho))
            mass.append(np.sum(f.m))
        volume, mass = np.array(volume), np.array(mass)
        st = np.load(os.path.join(self.output_dir, 'stirrer.npz'))
        return {
            'largest_overlap_over_R': float(st['largest_overlap']),
            'fluid_volume_change_rel': float(np.max(np.abs(
                volume / volume[0] - 1.0))),
            'fluid_mass_change_rel': float(np.max(np.abs(
                mass / mass[0] - 1.0))),
            'fluid_inside_stirrer': fluid_inside_body(
                self.output_dir, self.fname,
                shrunk(inside, 0.5 * self.dx, dim), st['centre0'],
                bodies=str(st['name'])),
        }

    def save_stirred_tank_results(self, t, metrics, inside, dim,
                                  curves=None, **extra):
        """``results.json`` of a stirred-tank case: the metric time series
        (:func:`sph_dem.mixing.mixing_series`), the stirrer's records and
        power, any further ``curves`` ({name: {series: values}}, under
        names other than 'mixing' and 'stirrer'), the final
        mixing state and :meth:`stability` as named numbers; and the figure
        ``mixing.png``. Returns the errors."""
        st = self.stirrer_series()
        last = np.asarray(t) >= 0.75 * t[-1]
        errors = {'final_lacey_index': float(metrics['lacey'][-1]),
                  **{'mean_%s_last_quarter' % k: float(np.mean(
                      np.asarray(metrics[k])[last]))
                     for k in ('lacey', 'segregation', 'layering',
                               'resting')},
                  'final_suspended_fraction': float(metrics['suspended'][-1]),
                  'final_resting_fraction': float(metrics['resting'][-1]),
                  'mean_power_W': float(np.mean(st['power'])),
                  **self.stability(inside, dim)}
        if 'lacey_relabelled_sd' in metrics:
            errors['mean_lacey_relabelled_sd_last_quarter'] = float(np.mean(
                np.asarray(metrics['lacey_relabelled_sd'])[last]))
        curves = {**(curves or {}), 'mixing': {'t': t, **metrics},
                  'stirrer': {'t': st['t'], 'x': st['x'], 'v': st['v'],
                              'omega': st['omega'], 'power': st['power'],
                              'F_fluid': st['F_fluid'],
                              'F_particles': st['F_particles'],
                              'T_fluid': st['T_fluid'],
                              'T_particles': st['T_particles']}}
        self.save_results(errors, curves, densities=list(self.rho),
                          dx=self.dx, **extra)
        fig, (ax, ax_p) = self.new_figure(2, 1, figsize=(5, 5), sharex=True)
        for key, label in (('lacey', 'Lacey index'),
                           ('suspended', 'suspended fraction'),
                           ('resting', 'resting fraction'),
                           ('segregation', 'segregation'),
                           ('layering', 'layering (upper block above)')):
            ax.plot(t, metrics[key], label=label)
        ax.legend(fontsize=8)
        ax_p.plot(st['t'], st['power'])
        ax_p.set_ylabel('stirrer power [W%s]' % ('/m' if dim == 2 else ''))
        ax_p.set_xlabel('t [s]')
        self.save_figure(fig, 'mixing.png')
        print('Stirred tank (%s m/s, rho %s):' % (self.options.speed,
                                                  self.rho),
              {k: v if v is None else '%.3g' % v for k, v in errors.items()})
        return errors

    def write_movie(self, draw, figsize, n_axes=1):
        """``mixing.gif`` over the outputs, and ``snapshot_<t>s.png`` at the
        outputs nearest to the ``--snapshots`` times (default: the start,
        the middle and the end): ``draw(axes, arrays)`` draws one output."""
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        from matplotlib.animation import PillowWriter
        from .analysis import load_output, output_files, output_time
        files = output_files(self.output_dir, self.fname)
        times = np.array([output_time(f) for f in files])
        wanted = self.snapshot_times or [times[0], times[len(times) // 2],
                                         times[-1]]
        snapshots = {int(np.argmin(np.abs(times - t))) for t in wanted}
        fig, axes = plt.subplots(1, n_axes, figsize=figsize, squeeze=False)
        axes = axes[0]
        writer = PillowWriter(fps=8)
        with writer.saving(fig, os.path.join(self.output_dir, 'mixing.gif'),
                           dpi=80):
            for k, fname in enumerate(files):
                arrays = load_output(fname)[0]
                for ax in axes:
                    ax.clear()
                draw(axes, arrays)
                fig.suptitle('t = %.2f s' % times[k])
                writer.grab_frame()
                if k in snapshots:
                    fig.savefig(os.path.join(
                        self.output_dir, 'snapshot_%.2fs.png' % times[k]),
                        dpi=120)
        plt.close(fig)
