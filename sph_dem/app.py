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
  cache saves about 20 % of the step (measured on the 20k-particle tank).
"""

import os

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from pysph.solver.application import Application  # noqa: E402

from .analysis import BodyHistory, run_summary, write_results  # noqa: E402
from .validation import SimulationUnstable  # noqa: E402


class SPHDEMApplication(Application):
    """Base class of the examples; subclasses set ``case`` and
    ``self.watchdog`` (in ``create_particles``) and implement
    ``post_process`` by calling :meth:`save_results`."""

    case = 'unnamed'
    watchdog = None
    recorded_bodies = None
    record_every = 10

    def initialize(self):
        self.cache_nnps = True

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

    def run(self, argv=None):
        self.setup(argv)
        if self.recorded_bodies is not None:
            # The initial state, before the first step.
            self.body_history = BodyHistory()
            self.body_history.record(self.solver.t, self.recorded_bodies)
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
                             cpu_time=0.0)
            write_results(self.output_dir, self.case, self.parameters(),
                          self._summary(), errors={}, curves={},
                          status='unstable', message=str(exc))
            raise SystemExit('sph_dem: run stopped: %s Outputs so far are in '
                             '%s' % (exc, self.output_dir))
        self._save_body_history()
        self.post_process(self.info_filename)

    def parameters(self):
        """The run's command-line options (the JSON-friendly ones)."""
        return {k: v for k, v in vars(self.options).items()
                if isinstance(v, (int, float, str, bool, type(None)))}

    def _summary(self):
        return run_summary(self.output_dir, self.info_filename, self.fname)

    def save_results(self, errors, curves, **extra):
        return write_results(self.output_dir, self.case, self.parameters(),
                             self._summary(), errors, curves, **extra)
