"""Reproduce every figure of the study: ``python automate.py``.

Simulations go to ``outputs/<problem>/<case>/``, figures and tables to
``manuscript/figures/<problem>/``. automan's own options select a subset,
e.g. ``python automate.py PoiseuilleProfile`` or ``python automate.py -h``.

Every run but the 3D tank's and the stirred-tank study's 5 m/s cases is
single-threaded and scheduled with one core of this 2-core machine
(``n_core=1``), so at most two run at once, one per core; wall times in the
error-against-run-time figures are those of such runs. The 3D tank
(``StirredTank3D``) and the 5 m/s cases (``StirredTankStudy.threads``) run
on two threads and both cores.
"""

import functools
import glob
import json
import os
import subprocess

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

import matplotlib  # noqa: E402
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from automan.api import Automator, PySPHProblem, Simulation  # noqa: E402
from automan.automation import PySPHTask  # noqa: E402

from sph_dem.analysis import convergence_order, git_version  # noqa: E402
from sph_dem.app import SPHDEMApplication, load_example  # noqa: E402
from sph_dem.checkpoint import live_run, read_checkpoint  # noqa: E402
from sph_dem.mixing import layering_chance_sd  # noqa: E402

JOB = dict(n_core=1, n_thread=1)
PY = 'python examples/'


def results(case):
    with open(case.input_path('results.json')) as f:
        return json.load(f)


RECORD_DIR = os.path.join('docs', 'records')


def same_options(res, opts):
    """Whether results were made with the case's options ``opts`` (automan
    keyword arguments, by their names in ``parameters``, OPTION_NAMES:
    None for a flag, given as True). A scheme option left out of the run's
    command line counts as the value the scheme ran with, which results
    name under ``scheme`` (``SPHDEMApplication.SCHEME_SETTINGS``): a run
    without ``--body-guard`` ran the example's default form then, and
    counts for a case that names it."""
    given = dict(res.get('parameters') or {})
    for k, v in dict(UNNAMED_SETTINGS, **(res.get('scheme') or {})).items():
        if given.get(k) is None:
            given[k] = v
    return all(given.get(OPTION_NAMES.get(k, k)) == (True if v is None else v)
               for k, v in opts.items())


# Options whose name in results' ``parameters`` is PySPH's, not automan's.
OPTION_NAMES = {'tf': 'final_time'}
# What results that name no such setting ran with (only the stirred tanks
# name a safeguard form): the bodies' proximity safeguard, the only form
# before --body-guard (ba3626d) and the tanks' default from then (the 2D
# tank's until 5cd97c1), before results named the scheme's settings.
UNNAMED_SETTINGS = {'body_guard': 'proximity'}


HERE = os.path.dirname(os.path.abspath(__file__))


@functools.lru_cache(maxsize=None)
def require_commit(commit):
    """Stop where this checkout lacks ``commit`` (a shallow clone, or no
    git history): it cannot judge results against it, and would run every
    case again for hours. Checked once per commit."""
    if subprocess.run(['git', 'cat-file', '-e', commit + '^{commit}'],
                      cwd=HERE, capture_output=True).returncode != 0:
        raise RuntimeError(
            'automate: commit %s, against which runs and records are '
            'checked, is not in the history of %s (a shallow clone, or no '
            '.git): run `git fetch --unshallow` there, or clone without '
            '--depth.' % (commit, HERE))


def made_since(code_version, commit):
    """Whether the code that made a result (its ``code_version``, a commit
    with or without ``+changes``) contains ``commit``: False when the
    result's code is unknown to this checkout's history; an error where
    the checkout lacks ``commit`` itself (:func:`require_commit`)."""
    require_commit(commit)
    if not code_version or code_version == 'unknown':
        return False
    made = code_version.split('+')[0]
    return subprocess.run(['git', 'merge-base', '--is-ancestor', commit,
                           made], cwd=HERE,
                          capture_output=True).returncode == 0


def made_with_model(res, since):
    """Whether every part of results ``res`` (a resumed run's
    ``code_versions``) was made by code that contains ``since``."""
    return all(made_since(v, since) for v in res.get('code_versions') or
               [res.get('code_version')])


# Records keep every tenth sample of the thinned series.
RECORD_EVERY = 10


def record_or_results(problem, name, case, thin=('stirrer', 'mixing'),
                      every=RECORD_EVERY, opts=None, since=None):
    """A case's results: from its run here, or else from its record.

    The ``results.json`` of a run that completed or stopped on a check
    (``status: unstable``; the same code and options stop the same way)
    is kept, with the curves named in ``thin`` thinned to every
    ``every``-th point, as the committed record
    ``docs/records/<problem>/<name>.json`` (its summary numbers are from
    the full series). Study cases take hours each, more than one session
    of this machine, and the outputs of a session do not outlive it; the
    records let the study's table and summary figures gather cases run in
    different sessions. Each record names the code that made it
    (``code_version``). Returns ``(results, source)`` with source
    'run' or 'record', or ``(None, None)`` when the case has neither. A
    run or record made with options other than the case's ``opts`` (the
    study's design changed since), or by code older than the commit
    ``since`` (a change of the model, :func:`made_since`; every part of a
    resumed run, its ``code_versions``), is neither kept nor used:
    ``(results, 'outdated run')`` or ``(results, 'outdated record')``.
    """
    record = os.path.join(RECORD_DIR, problem, name + '.json')
    if os.path.exists(case.input_path('results.json')):
        res, source = results(case), 'run'
    elif os.path.exists(record):
        with open(record) as f:
            res, source = json.load(f), 'record'
    else:
        return None, None
    if (opts is not None and not same_options(res, opts)) or (
            since is not None and not made_with_model(res, since)):
        return res, 'outdated ' + source
    if source == 'run' and res['status'] in ('completed', 'unstable'):
        kept = dict(res, curves={
            k: ({a: v[::every] for a, v in c.items()} if k in thin else c)
            for k, c in res['curves'].items()})
        os.makedirs(os.path.dirname(record), exist_ok=True)
        with open(record, 'w') as f:
            json.dump(kept, f, indent=1)
    return res, source


def short_version(code_version):
    """A results' ``code_version`` as a table shows it: the commit's first
    seven digits, and ``+changes`` when the checkout differed from it."""
    if not code_version:
        return '?'
    commit, _, changes = code_version.partition('+')
    return commit[:7] + ('+' + changes if changes else '')


def resume_if_stopped(path):
    """``{'resume': None}`` (the option ``--resume``) for a case that was
    stopped with a checkpoint in ``path`` (a session ended, the machine went
    down) and has not completed since: automan runs it again, and it goes on
    from its last output instead of from the start (:mod:`sph_dem.
    checkpoint`). A case that stopped on a check has ``results.json`` and is
    not resumed (a fresh start removes the results of an earlier run in the
    same directory, so they are always this run's)."""
    stopped = os.path.exists(os.path.join(path, 'checkpoint.pkl')) and \
        not os.path.exists(os.path.join(path, 'results.json'))
    return {'resume': None} if stopped else {}


def not_run(path):
    """What a table says of a case in ``path`` that has no results yet:
    'running' or 'stopped' (the next ``python automate.py`` resumes it),
    with the time of its last checkpoint, or 'not run'."""
    running = live_run(path) is not None
    checkpoint = os.path.join(path, 'checkpoint.pkl')
    if not os.path.exists(checkpoint):
        return 'running' if running else 'not run'
    t = read_checkpoint(checkpoint)['solver']['t']
    return '%s at t = %.4g s' % ('running' if running else 'stopped', t)


def not_completed(res, source, path):
    """What a table says of a run in ``path`` that it cannot use, with its
    results ``res`` from ``source`` (:func:`record_or_results`): 'not run',
    'running' or 'stopped' (:func:`not_run`) where it has none, or its
    source and status where they are outdated or did not complete; None for
    a completed run."""
    if res is None:
        return not_run(path)
    if res['status'] != 'completed' or source.startswith('outdated'):
        return '%s, %s' % (source, res['status'])
    return None


class CaseTask(PySPHTask):
    """automan's task of one long case, which also counts as done:

    - a case that is running in another process (its ``run.pid``,
      :func:`sph_dem.checkpoint.claim_output_dir`): started again, it would
      remove that run's newer outputs;
    - a case that stopped on a check (``results.json`` says ``unstable``)
      with the case's ``options`` (set by its problem) and with the code
      that runs now, or with code that contains ``since`` (the last change
      of the case's model, set by its problem): run again, it would stop
      again, hours later. Once the options or the code have changed (or,
      with ``since``, the model), it is run again from the start; removing
      its ``results.json`` forces that;
    - a case whose run completed (its ``.info`` says so) and wrote
      ``results.json``, though its post-processing failed after that
      (automan then sees an error): run again, it would start from zero.
      ``python examples/<script>.py --post-process <dir>`` redoes the rest;
    - a case with no results here whose committed ``record`` (set by its
      problem, :func:`record_or_results`) completed, or stopped on a check,
      with the case's options and with code that contains ``since``: the
      record is what its problem's tables and figures use. Removing the
      record runs the case again.
    """

    since = None
    options = {}
    record = None

    def _is_done(self):
        pid = live_run(self.output_dir)
        if pid is not None:
            print('automate: %s is running (process %d); not started again.'
                  % (self.output_dir, pid))
            return True
        path = os.path.join(self.output_dir, 'results.json')
        if os.path.exists(path):
            with open(path) as f:
                res = json.load(f)
            made = res.get('code_version')
            if res.get('status') == 'unstable' and \
                    same_options(res, self.options) and (
                        made == git_version() or self.since is not None and
                        made_since(made, self.since)):
                print('automate: %s stopped on a check with this code and '
                      'options (%s); not run again until they change.'
                      % (self.output_dir, res.get('message', '')))
                return True
            info = self._get_info_filename()
            if res.get('status') == 'completed' and info:
                with open(info) as f:
                    if json.load(f).get('completed'):
                        return True
        elif self.record is not None and os.path.exists(self.record):
            with open(self.record) as f:
                res = json.load(f)
            made = res.get('code_version')
            # A stop counts, as a stopped run's results do, only with the
            # code of now or code since the case's last model change.
            model = made_with_model(res, self.since) \
                if self.since is not None else (
                    res.get('status') == 'completed' or made == git_version())
            if res.get('status') in ('completed', 'unstable') and \
                    same_options(res, self.options) and model:
                print('automate: %s has a record (%s%s); not run again '
                      'unless the record is removed.'
                      % (self.output_dir, self.record,
                         ', stopped on a check: ' + res.get('message', '')
                         if res['status'] == 'unstable' else ''))
                return True
        return super()._is_done()


class ResumableProblem(PySPHProblem):
    """A problem whose cases run for hours, checkpoint and resume
    (:func:`resume_if_stopped`, :class:`CaseTask`)."""
    task_cls = CaseTask

    def case_since(self, name):
        """The last change of case ``name``'s model (a commit), or None:
        a case that stopped on a check with code since then is not run
        again (:class:`CaseTask`)."""
        return None

    def get_requires(self):
        requires = super().get_requires()
        options = {case.name: case.params for case in self.cases}
        for task_name, task in requires:
            name = task_name.split('.', 1)[1]
            task.since = self.case_since(name)
            # How a case runs (--resume, --openmp), not what it computes,
            # is left out of the options its results must match.
            task.options = {
                k: v for k, v in options[name].items()
                if k not in SPHDEMApplication.RESUME_FREE_OPTIONS}
            task.record = os.path.join(RECORD_DIR, self.get_name(),
                                       name + '.json')
        return requires


def write_table(path, header, rows):
    lines = ['| ' + ' | '.join(header) + ' |',
             '|' + '---|' * len(header)]
    lines += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


class SweepProblem(PySPHProblem):
    """A resolution sweep shared by the problems of one example.

    The runs live in ``outputs/<sweep>/<case>`` whichever problem asks for
    them (``input_path`` is that of the sweep, not of the problem), so that
    automan runs each only once.
    """
    sweep = None
    script = None
    resolutions = {}

    def input_path(self, *args):
        return os.path.join(self.sim_dir, self.sweep, *args)

    def sweep_case(self, name):
        return Simulation(self.input_path(name), PY + self.script,
                          job_info=JOB, **self.resolutions[name])


class PoiseuilleSweep(SweepProblem):
    sweep = 'poiseuille_sweep'
    script = 'poiseuille.py'
    resolutions = {'dx_%d' % n: dict(dx=1.0 / n) for n in (20, 40, 60, 80)}


class PoiseuilleProfile(PoiseuilleSweep):
    """Paper Fig. 7: velocity profiles at t = 10, 25, 50 s, dx = 1/60."""

    def get_name(self):
        return 'poiseuille_profile'

    def setup(self):
        self.cases = [self.sweep_case('dx_60')]

    def run(self):
        self.make_output_dir()
        res = results(self.cases[0])
        u_max = res['parameters']['u_max']
        fig, ax = plt.subplots(figsize=(5, 4))
        for i, (name, c) in enumerate(sorted(res['curves'].items())):
            t = name.split('_t')[-1]
            ax.plot(np.array(c['u_series_ref']) / u_max, c['y_ref'], 'k-',
                    lw=1, label='series, Morris et al. 1997' if i == 0
                    else None)
            ax.plot(np.array(c['u_sph']) / u_max, c['y'], 'o', ms=2.5,
                    label='SPH t = %s s (L$_\\infty$ %.2f %%)' % (
                        t, 100 * res['errors']['linf_rel_t' + t]))
        ax.set_xlabel('$u / u_{max}$')
        ax.set_ylabel('$y$ [m]')
        ax.set_title('Poiseuille flow, dx = 1/60')
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(self.output_path('poiseuille_profile.png'), dpi=200)
        plt.close(fig)


class PoiseuilleErrorVsRunTime(PoiseuilleSweep):
    """L_inf error at t = 50 s against wall-clock time, dx = 1/20 .. 1/80."""

    def get_name(self):
        return 'poiseuille_error_vs_runtime'

    def setup(self):
        self.cases = [self.sweep_case(n) for n in self.resolutions]

    def run(self):
        self.make_output_dir()
        rows, dxs, errs, times = [], [], [], []
        for case in self.cases:
            res = results(case)
            dx = res['parameters']['dx']
            dxs.append(dx)
            errs.append(res['errors']['linf_rel_t50'])
            times.append(res['run_time_s'])
            rows.append(['1/%d' % round(1 / dx), res['n_particles'],
                         res['n_steps'], '%.1f' % res['run_time_s'],
                         '%.3f' % (100 * errs[-1])])
        plot_error_vs_time(self.output_path('poiseuille_error_vs_runtime.png'),
                           times, {'$L_\\infty / u_{max}$ at t = 50 s': errs},
                           ['1/%d' % round(1 / d) for d in dxs])
        order = convergence_order(dxs, errs)
        rows.append(['order', '', '', '', '%.2f' % order])
        write_table(self.output_path('table.md'),
                    ['dx', 'particles', 'steps', 'run time [s]',
                     'L_inf / u_max [%]'], rows)


class HydrostaticSweep(SweepProblem):
    sweep = 'hydrostatic_sweep'
    script = 'hydrostatic_tank.py'
    resolutions = {'H_by_dx_%d' % n: dict(dx=1.0 / n) for n in (20, 40, 80)}


class HydrostaticPressure(HydrostaticSweep):
    """Pressure against depth in the tank at rest, H/dx = 40."""

    def get_name(self):
        return 'hydrostatic_pressure'

    def setup(self):
        self.cases = [self.sweep_case('H_by_dx_40')]

    def run(self):
        self.make_output_dir()
        res = results(self.cases[0])
        c, h = res['curves']['pressure_vs_y'], res['curves']['history']
        scale = 1000.0 * 9.81 * res['parameters']['height']
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.8))
        ax1.plot(np.array(c['p_sph']) / scale, c['y'], '.', ms=2,
                 label='SPH')
        ax1.plot(np.array(c['p_exact']) / scale, c['y'], 'k-', lw=1,
                 label=r'$\rho_0 g (H - y)$')
        ax1.set_xlabel(r'$p / \rho_0 g H$')
        ax1.set_ylabel('$y$ [m]')
        ax1.legend(fontsize=8)
        ax2.plot(h['t'], 100 * np.array(h['bottom_pressure_err_rel']), 'b-')
        ax2.set_ylim(-2, 2)
        ax2.set_xlabel('$t$ [s]')
        ax2.set_ylabel(r'bottom-wall pressure error [% of $\rho_0 g H$]')
        fig.tight_layout()
        fig.savefig(self.output_path('hydrostatic_pressure.png'), dpi=200)
        plt.close(fig)


class HydrostaticErrorVsRunTime(HydrostaticSweep):
    """Hydrostatic errors against wall-clock time, H/dx = 20, 40, 80."""

    def get_name(self):
        return 'hydrostatic_error_vs_runtime'

    def setup(self):
        self.cases = [self.sweep_case(n) for n in self.resolutions]

    def run(self):
        self.make_output_dir()
        names = ('bottom_pressure_rel', 'bottom_pressure_rel_wc',
                 'pressure_linf_rel', 'spurious_speed_rel')
        errs = {n: [] for n in names}
        rows, dxs, times = [], [], []
        for case in self.cases:
            res = results(case)
            dxs.append(res['parameters']['dx'])
            times.append(res['run_time_s'])
            for n in names:
                errs[n].append(res['errors'][n])
            rows.append(['%d' % round(1 / dxs[-1]), res['n_particles'],
                         res['n_steps'], '%.1f' % res['run_time_s']] +
                        ['%.3f' % (100 * res['errors'][n]) for n in names])
        plot_error_vs_time(
            self.output_path('hydrostatic_error_vs_runtime.png'), times,
            errs, ['H/dx=%d' % round(1 / d) for d in dxs])
        rows.append(['order', '', '', ''] +
                    ['%.2f' % convergence_order(dxs, errs[n]) for n in names])
        write_table(self.output_path('table.md'),
                    ['H/dx', 'particles', 'steps', 'run time [s]',
                     'bottom p [%]', 'bottom p vs WC equilibrium [%]',
                     'p L_inf [%]', 'max|u|/sqrt(gH) [%]'],
                    rows)


def plot_error_vs_time(path, times, errors, labels):
    fig, ax = plt.subplots(figsize=(5, 4))
    for name, err in errors.items():
        ax.loglog(times, err, 'o-', label=name)
        for t, e, lab in zip(times, err, labels):
            ax.annotate(lab, (t, e), fontsize=7, xytext=(3, 3),
                        textcoords='offset points')
    ax.set_xlabel('wall-clock run time [s] (1 thread)')
    ax.set_ylabel('relative error')
    ax.legend(fontsize=7)
    ax.grid(True, which='both', lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=200)
    plt.close(fig)


class ChungOoiImpact(PySPHProblem):
    """Paper Fig. 9: force against overlap and time (3D), and the errors
    of delta_max, F_max and contact time against the time step (3D and
    2D)."""
    steps = (10, 20, 50, 100, 200)

    def get_name(self):
        return 'chung_ooi_impact'

    def setup(self):
        self.cases = [
            Simulation(self.input_path('dim%d_n%d' % (d, n)),
                       PY + 'dem_normal_impact.py', job_info=JOB, dim=d,
                       steps_per_contact=n)
            for d in (3, 2) for n in self.steps]

    def run(self):
        self.make_output_dir()
        example = load_example('dem_normal_impact')
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
        for case in self.cases:
            if case.params['steps_per_contact'] != 50:
                continue
            res, dim = results(case), case.params['dim']
            if dim != 3:
                continue
            hz = res['curves']['hertz_closed_form']
            for ax, name, x in zip(axes, ('force_vs_overlap', 'force_vs_time'),
                                   ('overlap_um', 'time_us')):
                ref = example.reference_curve(name)
                ax.plot(hz[x], hz['force_kN'], 'k-', lw=1, label='Hertz')
                ax.plot(ref[:, 0], ref[:, 1], 'g--', label='Chung & Ooi 2011')
                c = res['curves'][name]
                ax.plot(c[x], c['force_kN'], 'r.', ms=3, label='sph_dem 3D')
                ax.set_xlabel({'overlap_um': r'overlap [$\mu$m]',
                               'time_us': r'time [$\mu$s]'}[x])
                ax.set_ylabel('normal force [kN]')
                ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(self.output_path('chung_ooi_force.png'), dpi=200)
        plt.close(fig)
        rows = []
        fig, (ax_n, ax_t) = plt.subplots(1, 2, figsize=(9, 3.8))
        for dim, mark in ((3, 'o'), (2, 's')):
            cases = [c for c in self.cases if c.params['dim'] == dim]
            steps = [c.params['steps_per_contact'] for c in cases]
            times = [results(c)['run_time_s'] for c in cases]
            order = np.argsort(times)
            for err, colour in (('overlap_max_rel', 'r'),
                                ('force_max_rel', 'b'),
                                ('contact_time_rel', 'g')):
                vals = np.array([max(results(c)['errors'][err], 1e-7)
                                 for c in cases])
                label = '%s, %dD' % (err, dim)
                ax_n.loglog(steps, vals, colour + mark + '-', ms=4,
                            label=label)
                ax_t.loglog(np.array(times)[order], vals[order],
                            colour + mark, ms=4, label=label)
            for c, t in zip(cases, times):
                e = results(c)['errors']
                rows.append([dim, c.params['steps_per_contact'],
                             results(c)['n_steps'], '%.3f' % t] +
                            ['%.4f' % (100 * e[k]) for k in (
                                'overlap_max_rel', 'force_max_rel',
                                'contact_time_rel')])
        ax_n.set_xlabel('time steps per Hertz contact time')
        ax_t.set_xlabel('wall-clock run time [s] (two spheres: mostly '
                        'fixed cost)')
        for ax in (ax_n, ax_t):
            ax.set_ylabel('relative error')
            ax.grid(True, which='both', lw=0.3)
        ax_n.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(self.output_path('chung_ooi_error_vs_runtime.png'),
                    dpi=200)
        plt.close(fig)
        write_table(self.output_path('table.md'),
                    ['dim', 'steps/contact', 'steps', 'run time [s]',
                     'delta_max [%]', 'F_max [%]', 'contact time [%]'], rows)


class KharazObliqueImpact(PySPHProblem):
    """Paper Fig. 11: rebound angular velocity against incidence angle."""

    def get_name(self):
        return 'kharaz_oblique_impact'

    def setup(self):
        self.cases = [Simulation(self.input_path('dim%d' % d),
                                 PY + 'dem_oblique_impact.py', job_info=JOB,
                                 dim=d) for d in (3, 2)]

    def run(self):
        self.make_output_dir()
        refs = load_example('dem_oblique_impact').reference_curves()
        exp, lethe = refs['experiment'], refs['lethe']
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.plot(exp[:, 0], exp[:, 1], 'ks', label='Kharaz et al. 2001')
        ax.plot(lethe[:, 0], lethe[:, 1], 'g--', label='Lethe-DEM')
        rows = []
        for case, style in zip(self.cases, ('r.-', 'b.:')):
            res = results(case)
            c = res['curves']['omega_vs_angle']
            ax.plot(c['angle_deg'], c['omega_rad_s'], style,
                    label='sph_dem %dD' % case.params['dim'])
            rows.append([case.params['dim']] + [
                '%.2f' % (100 * res['errors'][k]) if k in res['errors']
                else '-' for k in ('omega_rms_rel_peak_lethe',
                                   'omega_rms_rel_peak_experiment')])
        ax.set_xlabel('incidence angle [deg]')
        ax.set_ylabel('rebound angular velocity [rad/s]')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(self.output_path('kharaz_omega.png'), dpi=200)
        plt.close(fig)
        write_table(self.output_path('table.md'),
                    ['dim', 'RMS vs Lethe [% of peak]',
                     'RMS vs experiment [% of peak]'], rows)


class DEMStability(PySPHProblem):
    """Stiff and extreme cases: binary impacts over E, speed and radius
    ratio, and the poured beds in 2D and 3D."""
    moduli = (1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 4e11)
    speeds = (0.01, 0.1, 1.0, 10.0, 50.0)
    targets = (('sphere', 1.0), ('sphere', 10.0), ('wall', 1.0))

    def get_name(self):
        return 'dem_stability'

    def _matrix(self):
        for E in self.moduli:
            for v in self.speeds:
                for target, ratio in self.targets:
                    yield E, v, target, ratio

    def setup(self):
        ex = load_example('dem_stability')
        self.refused = {}
        self.cases = []
        for E, v, target, ratio in self._matrix():
            name = 'E%g_v%g_%s%g' % (E, v, target, ratio)
            why = ex.refused_at_input(E, v, ratio, target)
            if why:
                self.refused[name] = why
                continue
            self.cases.append(Simulation(
                self.input_path(name), PY + 'dem_stability.py', job_info=JOB,
                E=E, speed=v, target=target, radius_ratio=ratio))
        self.cases += [Simulation(self.input_path('bed_%dd' % d),
                                  PY + 'dem_bed.py', job_info=JOB, dim=d)
                       for d in (2, 3)]

    def run(self):
        self.make_output_dir()
        rows, summary = [], []
        for E, v, target, ratio in self._matrix():
            name = 'E%g_v%g_%s%g' % (E, v, target, ratio)
            label = [('%.0e' % E), v, target + ('' if target == 'wall'
                                                else ' 1:%g' % ratio)]
            if name in self.refused:
                rows.append(label + ['refused at input'] + [''] * 5)
                summary.append(dict(case=name, refused=self.refused[name]))
                continue
            res = results(Simulation(self.input_path(name), ''))
            s = res['stability']
            ok = s['finite'] and s['ke_gain'] <= 1e-9 and \
                s['overlap_within_hertz'] and \
                res['errors']['restitution_rel'] < 0.02
            rows.append(label + ['stable' if ok else 'FAILED', res['n_steps'],
                                 '%.2g' % s['ke_gain'],
                                 '%.3f' % s['restitution'],
                                 '%.3f' % (100 * s['overlap_max_over_R']),
                                 '%.3f' % (100 * s['hertz_elastic_overlap_'
                                                   'over_R'])])
            summary.append(dict(case=name, ok=ok, **s))
        write_table(self.output_path('impacts.md'),
                    ['E [Pa]', 'speed [m/s]', 'target', 'outcome', 'steps',
                     'KE gain', 'restitution (0.5)', 'max overlap [% R]',
                     'elastic Hertz overlap [% R]'], rows)
        beds = []
        for d in (2, 3):
            res = results(Simulation(self.input_path('bed_%dd' % d), ''))
            s = res['stability']
            beds.append([d, s['n_spheres'], res['n_steps'],
                         '%.1f' % res['run_time_s'],
                         '%.3f' % (100 * s['overlap_pair_max_over_R']),
                         '%.3f' % (100 * s['overlap_wall_max_over_R']),
                         '%.2g' % s['final_max_speed_over_sqrt_gR'],
                         'yes' if s['at_rest'] else 'no'])
            summary.append(dict(case='bed_%dd' % d, **s))
        write_table(self.output_path('beds.md'),
                    ['dim', 'spheres', 'steps', 'run time [s]',
                     'max sphere overlap [% R]', 'max wall overlap [% R]',
                     'final max speed / sqrt(gR)', 'at rest'], beds)
        with open(self.output_path('results.json'), 'w') as f:
            json.dump(summary, f, indent=1)


class CylinderWaterEntry(ResumableProblem):
    """Paper Fig. 13: Greenhow & Lin cylinder entry, densities 500 and
    1000, D/dx = 20, 50, 80: penetration curves with the references, and the
    RMS error (experiment, BEM) against run time."""
    resolutions = (20, 50, 80)
    densities = (500, 1000)

    def get_name(self):
        return 'cylinder_water_entry'

    def setup(self):
        paths = {(rho, n): self.input_path('rho_%d_d_dx_%d' % (rho, n))
                 for rho in self.densities for n in self.resolutions}
        self.cases = [Simulation(path, PY + 'cylinder_water_entry.py',
                                 job_info=JOB, density=rho, d_dx=n,
                                 **resume_if_stopped(path))
                      for (rho, n), path in paths.items()]

    def run(self):
        self.make_output_dir()
        entry = load_example('cylinder_water_entry')
        rows = []
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for ax, rho in zip(axes, self.densities):
            x, y = entry.reference('experimental', rho)
            ax.plot(x, y, 'ko', label='Greenhow & Lin (1983)')
            ax.plot(*entry.reference('BEM', rho), 'b--', label='BEM')
            ax.plot(*entry.reference('SPH', rho), 'g:',
                    label=r'$\delta^+$-SPH, D/dx = 200')
            times, errs_exp, errs_bem, labels = [], [], [], []
            for n in self.resolutions:
                res = results(self._case(rho, n))
                c = res['curves']['penetration']
                ax.plot(c['t_sqrt_g_over_D'], c['depth_over_D'], '-',
                        label='sph_dem, D/dx = %d' % n)
                e = res['errors']
                times.append(res['run_time_s'])
                errs_exp.append(e['rms_experiment_over_D'])
                errs_bem.append(e['rms_bem_over_D'])
                labels.append('%d: %d' % (rho, n))
                rows.append([rho, n, res['n_particles'], res['n_steps'],
                             '%.0f' % res['run_time_s'],
                             '%.4f' % errs_exp[-1], '%.4f' % errs_bem[-1]])
            ax.set_xlabel(r'$t\sqrt{g/D}$')
            ax.set_ylabel('penetration / D')
            ax.set_title(r'$\rho_b$ = %d kg/m$^3$' % rho)
            ax.legend(fontsize=7)
            plot_error_vs_time(
                self.output_path('error_vs_runtime_%d.png' % rho), times,
                {'RMS vs experiment / D': errs_exp,
                 'RMS vs BEM / D': errs_bem}, labels)
        fig.tight_layout()
        fig.savefig(self.output_path('penetration.png'), dpi=200)
        plt.close(fig)
        write_table(self.output_path('table.md'),
                    ['density', 'D/dx', 'particles', 'steps', 'run time [s]',
                     'RMS vs experiment / D', 'RMS vs BEM / D'], rows)

    def _case(self, rho, n):
        return self.cases[self.densities.index(rho) * len(self.resolutions) +
                          self.resolutions.index(n)]


class ExampleRuns(ResumableProblem):
    """Runs of one example with the given options; copies each run's
    figures into the problem's output directory and tabulates the named
    errors of every run. With ``keep_records`` a run's results are kept
    as its record (:func:`record_or_results`), which the table reads once
    the run's outputs are gone (runs longer than a session)."""
    name = None
    script = None
    runs = {}
    figures = ()
    job = JOB
    keep_records = False

    def get_name(self):
        return self.name

    def setup(self):
        self.cases = [Simulation(self.input_path(case), PY + self.script,
                                 job_info=self.job, **opts,
                                 **resume_if_stopped(self.input_path(case)))
                      for case, opts in self.runs.items()]

    def run(self):
        import shutil
        self.make_output_dir()
        rows, keys = [], []
        for case in self.cases:
            name = os.path.basename(case.root)
            if self.keep_records:
                res, _ = record_or_results(self.get_name(), name, case)
                if res is None:
                    res = dict(status=not_run(case.input_path()), errors={},
                               n_particles='', n_steps='', run_time_s=None)
            else:
                res = results(case)
            keys += [k for k in res['errors'] if k not in keys]
            rows.append((name, res))
            for fig in self.figures:
                src = case.input_path(fig)
                if os.path.exists(src):
                    shutil.copy(src, self.output_path(
                        '%s_%s' % (name, fig)))
        table = [[name, res['status'], short_version(res.get('code_version')),
                  res['n_particles'], res['n_steps'],
                  '' if res['run_time_s'] is None else
                  '%.0f' % res['run_time_s']] +
                 ['%.4g' % res['errors'][k] if res['errors'].get(k) is not
                  None else '' for k in keys] for name, res in rows]
        write_table(self.output_path('table.md'),
                    ['case', 'status', 'code', 'particles', 'steps',
                     'run time [s]'] + keys, table)


class SettlingCylinder(ExampleRuns):
    """One cylinder settling in a closed channel, against Glowinski's FEM."""
    name = 'settling_cylinder'
    script = 'settling_cylinder.py'
    runs = {'d_dx_10': dict(d_dx=10), 'd_dx_16': dict(d_dx=16)}
    figures = ('velocity.png',)


class TwoParticlesSettling(ExampleRuns):
    """Drafting, kissing and tumbling of two disks (Hashemi et al. 2012), at
    the refdata README's density 1010 and at 1100, which a drag balance says
    the reference curves need (docs/validation.md)."""
    name = 'two_particles_settling'
    script = 'two_particles_settling.py'
    runs = {'d_dx_10': dict(d_dx=10),
            'd_dx_10_density_1100': dict(d_dx=10, density=1100)}
    figures = ('velocities.png',)


class WedgeEntry(ExampleRuns):
    """Wedge water entry: free fall against experiment, BEM and SPH; forced
    at constant speed against Wagner and von Karman."""
    name = 'wedge_entry'
    script = 'wedge_entry.py'
    runs = {'free_dx_10mm': dict(mode='free', dx=0.01),
            'forced_dx_10mm': dict(mode='forced', dx=0.01),
            'free_dx_5mm': dict(mode='free', dx=0.005)}
    figures = ('wedge_free.png', 'wedge_forced.png')


class FloatingBody(ExampleRuns):
    """A light box floating to its Archimedes draft."""
    name = 'floating_body'
    script = 'floating_body.py'
    runs = {'b_dx_10': dict(b_dx=10), 'b_dx_20': dict(b_dx=20)}
    figures = ('draft.png',)


class CubeWaterEntry3D(ExampleRuns):
    """Wu et al. (2014): a cube falling into a water tank, 3D."""
    name = 'cube_water_entry_3d'
    script = 'cube_water_entry_3d.py'
    runs = {'side_dx_4': dict(side_dx=4), 'side_dx_6': dict(side_dx=6),
            'side_dx_4_gap_1': dict(side_dx=4, gap=1)}
    figures = ('height.png',)


class CoupledExtremeCases(ExampleRuns):
    """Bodies of density ratio 0.1 to 10 in still water, a body resting on
    the bottom, and a glass-stiff disk landing on it (its contact in
    sub-steps): stable, no fluid inside a body, nothing leaving the tank
    (docs/stability.md)."""
    name = 'coupled_extreme_cases'
    script = 'body_in_still_water.py'
    runs = {'%s_ratio_%g%s' % (shape, r, '_on_bottom' if bottom else ''):
            dict(ratio=r, shape=shape, settle=0.0, tf=1.0,
                 **({'on_bottom': None} if bottom else {}))
            for shape in ('square', 'disk')
            for r, bottom in ((0.1, False), (10.0, False), (2.0, True))}
    runs['disk_ratio_10_glass'] = dict(ratio=10.0, shape='disk', E=6e10,
                                       settle=0.0, tf=1.0)


class FastWaterEntry(ExampleRuns):
    """Cylinder entry at 2 and 3 times the benchmark speed, D/dx = 20
    (docs/stability.md): stable, no fluid inside the cylinder."""
    name = 'fast_water_entry'
    script = 'cylinder_water_entry.py'
    runs = {'rho_%d_speed_%dx' % (rho, k): dict(density=rho, speed=k * 2.955,
                                                floor_contact=None)
            for rho in (500, 1000) for k in (2, 3)}
    figures = ('penetration.png',)


class StirredTank3D(ExampleRuns):
    """108 spheres stirred by a bottom impeller in a box tank, 3D, to 3 s
    on 2 threads (hours each), with each form of the bodies' no-penetration
    safeguard: the proximity form, with which the first run was made, and
    the surface form, the 2D study's (docs/stirred_tank.md, "3D")."""
    name = 'stirred_tank_3d'
    script = 'stirred_tank_3d.py'
    runs = {'impeller_d_dx_4': dict(openmp=None, body_guard='proximity'),
            'impeller_d_dx_4_surface': dict(openmp=None,
                                            body_guard='surface')}
    job = dict(n_core=2, n_thread=2)
    keep_records = True
    figures = ('mixing.png', 'mixing.gif', 'snapshot_3.00s.png')


class WallSafeguardRange(ResumableProblem):
    """Four validation cases whose fluid meets walls or bodies, each run
    with the default range of the no-penetration safeguard (0.625 h) and with
    4/3 of it (``--repulsion 0.833``: 1.0 dx at h = 1.2 dx, the range the
    3.3 D paddle-turn trial needed, docs/stirred_tank.md): ``table.md``
    lists each run's named errors side by side, with the change."""
    cases_run = {'poiseuille_dx_60': ('poiseuille.py', dict(dx=1.0 / 60)),
                 'hydrostatic_H_by_dx_40': ('hydrostatic_tank.py',
                                            dict(dx=1.0 / 40)),
                 'cylinder_rho_500_d_dx_20': ('cylinder_water_entry.py',
                                              dict(density=500, d_dx=20)),
                 'wedge_free_dx_10mm': ('wedge_entry.py',
                                        dict(mode='free', dx=0.01))}
    ranges = {'default': {}, 'range_4_3': dict(repulsion=0.833)}

    def get_name(self):
        return 'wall_safeguard_range'

    def setup(self):
        # Each case's (default, 4/3) runs, in that order.
        self.pairs = {name: [Simulation(self.input_path('%s_%s' % (name, r)),
                                        PY + script, job_info=JOB, **opts,
                                        **extra)
                             for r, extra in self.ranges.items()]
                      for name, (script, opts) in self.cases_run.items()}
        self.cases = [case for pair in self.pairs.values() for case in pair]

    def run(self):
        self.make_output_dir()
        rows = []
        for name, pair in self.pairs.items():
            base, wide = (results(case) for case in pair)
            for key, value in base['errors'].items():
                other = wide['errors'].get(key)
                if not isinstance(value, (int, float)) or other is None:
                    continue
                rows.append([name, key, '%.4g' % value, '%.4g' % other,
                             '%+.3g' % (other - value)])
            rows.append([name, 'run time [s]', '%.0f' % base['run_time_s'],
                         '%.0f' % wide['run_time_s'], ''])
        write_table(self.output_path('table.md'),
                    ['case', 'named error', 'default range (0.625 h)',
                     'range x 4/3 (0.833 h)', 'change'], rows)


def add_final_point(final, name, speed, res):
    """Adds a completed study case's last-quarter means and their s.d. over
    the last quarter of the Lacey, segregation and layering indices and the
    fraction at rest to ``final[population]`` at ``speed``."""
    e, m = res['errors'], res['curves']['mixing']
    last = np.asarray(m['t']) >= 0.75 * m['t'][-1]
    final.setdefault(name.rsplit('_v', 1)[0], []).append((speed, *(
        (e['mean_%s_last_quarter' % k], np.std(np.asarray(m[k])[last]))
        for k in ('lacey', 'segregation', 'layering', 'resting'))))


def plot_final_points(final, population_sizes, path):
    """The study's summary figure: the points of :func:`add_final_point`
    against stirrer speed, each population a line, bars of +-1 s.d., with
    what chance alone gives (:func:`sph_dem.mixing.relabelling_spread`):
    the Lacey index's mean and the layering index's standard deviation over
    random relabellings, both exact, for ``population_sizes``."""
    fig, axes = plt.subplots(4, 1, figsize=(5, 10), sharex=True)
    labels = ('Lacey index', 'segregation index', 'layering index',
              'fraction at rest')
    for k, (key, points) in enumerate(final.items()):
        v, *indices = zip(*sorted(points))
        # Each population a little aside, so that the bars stay apart.
        v = np.asarray(v) + 0.03 * (k - 0.5 * (len(final) - 1))
        for a, values in zip(axes, indices):
            mean, sd = zip(*values)
            a.errorbar(v, mean, yerr=sd, fmt='o-', capsize=3, label=key)
    n = sum(population_sizes)
    axes[0].axhline(n / (n - 1), color='0.5', ls='--', lw=0.8,
                    label='random relabelling (mean)')
    sd = layering_chance_sd(*population_sizes)
    band = axes[2].axhspan(-sd, sd, color='0.85')
    axes[2].legend([band], ['random relabelling (±1 s.d.)'], fontsize=7)
    for a, label in zip(axes, labels):
        a.set_ylabel(label)
    axes[-1].set_xlabel('stirrer speed [m/s]')
    axes[0].set_title('means over the last quarter of each run, bars ±1 '
                      's.d. over it', fontsize=9)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=200)
    plt.close(fig)


# The panels of a figure that sets whole runs of the study's case beside
# each other (PaddleTurn, StirredTankSafeguard.whole_run).
WHOLE_RUN_PANELS = (('lacey', 'Lacey index'), ('layering', 'layering'),
                    ('mean_up', "disks' mean height [m]"),
                    ('suspended', 'off the floor'))
# What the tables that set whole runs beside each other give of each run:
# the last-quarter mean, with its spread and standard error.
WHOLE_RUN_MEASURES = ('lacey', 'layering', 'mean_up', 'resting')
WHOLE_RUN_HEADER = [
    'case', 'from (code)', 'run time [s]',
    'Lacey, last quarter (mean ± s.d. (s.e. of the mean))',
    'Lacey s.d. of random relabellings, last quarter',
    'layering, last quarter', 'mean height, last quarter [m]',
    'off the floor at the end', 'at rest, last quarter',
    'mean stirrer power from t = 0 [W/m]', 'max overlap / R',
    'fluid volume change']


def last_quarter(res, source):
    """A completed study run's mixing series and, for each of
    ``WHOLE_RUN_MEASURES``, its mean over the last quarter of the run (from
    the full series where the results have it: a record's series are
    thinned), its standard deviation there and the standard error of the
    mean (:func:`sph_dem.analysis.time_mean_error`); the two spreads from
    the series thinned to every tenth sample, a record's (``source``
    'record') or a run's alike, so that they do not change when the outputs
    are gone. Returns ``(series, {measure: (mean, s.d., s.e.)})``."""
    from sph_dem.analysis import time_mean_error
    m, e = res['curves']['mixing'], res['errors']
    if source == 'run':
        m = {k: v[::RECORD_EVERY] for k, v in m.items()}
    t = np.asarray(m['t'])
    last = t >= 0.75 * t[-1]
    quarter = {}
    for key in WHOLE_RUN_MEASURES:
        values = np.asarray(m[key])[last]
        quarter[key] = (e.get('mean_%s_last_quarter' % key, values.mean()),
                        values.std(), time_mean_error(values))
    return m, quarter


def whole_run_row(label, source, res, quarter):
    """A table row (``WHOLE_RUN_HEADER``) of completed run ``res``, its
    last-quarter measures ``quarter`` (:func:`last_quarter`)."""
    e = res['errors']
    chance = e.get('mean_lacey_relabelled_sd_last_quarter')
    shown = {k: '%.2f ± %.2f (%.2f)' % v for k, v in quarter.items()}
    return [label, '%s (%s)' % (source, short_version(res['code_version'])),
            '%.0f' % res['run_time_s'], shown['lacey'],
            '–' if chance is None else '%.3f' % chance, shown['layering'],
            shown['mean_up'], '%.2f' % e['final_suspended_fraction'],
            shown['resting'], '%.0f' % e['mean_power_W'],
            '%.2g' % e['largest_overlap_over_R'],
            '%.2g' % e['fluid_volume_change_rel']]


def difference_row(label, first, second, chance_sd):
    """A table row (``WHOLE_RUN_HEADER``) of the differences, ``second``
    less ``first``, of two runs' last-quarter means (:func:`last_quarter`),
    each in the two standard errors combined and, for a measure that
    ``chance_sd`` gives, in what chance alone spreads it by. A settled bed
    barely moves over the last quarter, so its standard errors count only
    its shaking, not how another run's bed could lie."""
    def difference(key):
        d = second[key][0] - first[key][0]
        se = np.hypot(first[key][2], second[key][2])
        # A series that does not move has no standard error: only the
        # rounding of its mean (1e-16) is left.
        spreads = ['%+.1f s.e.' % (d / se)] if se > 1e-12 else []
        if chance_sd.get(key):
            spreads.append('%+.1f chance s.d.' % (d / chance_sd[key]))
        return '%+.2f (%s)' % (d, ', '.join(spreads)) if spreads \
            else '%+.2f' % d
    return [label, '', '', difference('lacey'), '', difference('layering'),
            difference('mean_up'), '', difference('resting'), '', '', '']


def plot_mixing_series(series, panels, path, height):
    """Mixing series against time, one panel per (key, label) of
    ``panels``, a line per (name, series) of ``series``."""
    series = list(series)
    fig, axes = plt.subplots(len(panels), 1, figsize=(6, height),
                             sharex=True)
    for ax, (key, label) in zip(axes, panels):
        for name, m in series:
            ax.plot(m['t'], m[key], label=name)
        ax.set_ylabel(label)
    if series:
        axes[0].legend(fontsize=7)
    axes[-1].set_xlabel('t [s]')
    fig.tight_layout()
    fig.savefig(path, dpi=200)
    plt.close(fig)


class StirredTankStudy(ResumableProblem):
    """Paper sections 6.6-6.7: the stirred-tank mixing study. Particle
    density (1050, 1500, 2500 and a mixed 1050/2500 population), size
    (radius ratio 1.2 between the blocks) and stirrer speed (1, 3, 5 m/s),
    with the paddle and the impeller, to 11 s, every case with the surface
    form of the bodies' safeguard. Summary figure: the Lacey,
    segregation and layering indices and the fraction at rest (means over
    the last quarter of the run, bars their standard deviation over it, from
    the thinned series where a record is read) against stirrer speed for
    each population, with what chance alone gives (the Lacey index's mean
    and the layering index's spread over random relabellings)."""
    speeds = (1, 3, 5)
    populations = {'rho_1050': dict(density=1050),
                   'rho_1500': dict(density=1500),
                   'rho_2500': dict(density=2500),
                   'mixed_1050_2500': dict(densities='1050,2500'),
                   'size_ratio_1.2': dict(density=1050, size_ratio=1.2)}
    # Runs and records made before the disks got the mass of their lattice
    # fill (geometry.round_body) are not used: density-1050 disks floated.
    # The contact sub-step change of a59ceb6 moves results by less: they are
    # kept (docs/stirred_tank.md, contact sub-steps).
    since = 'f8429346084a45748f51dec51b93b0e1998a0e69'
    # The impeller's shaft was raised from 5 D to 6 D: at 5 D its blade tips
    # squeezed disks lying on the floor (docs/stirred_tank.md).
    impeller_since = 'ab0f11971bd78c5f021726d8c641394f6bccc475'
    # Disks in the lower and upper blocks of every case (the example's three
    # columns of two 3 x 3 blocks; a test checks them against it): the
    # random-relabelling references of the summary figure.
    population_sizes = (27, 27)

    def get_name(self):
        return 'stirred_tank_study'

    def since_for(self, opts):
        """The oldest code whose results a case with ``opts`` may use."""
        return self.impeller_since if opts['stirrer'] == 'impeller' \
            else self.since

    def case_since(self, name):
        return self.since_for(dict(self._runs())[name])

    def _runs(self):
        for stirrer in ('paddle', 'impeller'):
            for pop, opts in self.populations.items():
                if stirrer == 'impeller' and pop != 'rho_1050':
                    continue
                for v in self.speeds:
                    # The paddle's strokes drive jets up the end walls that
                    # overtop them at 5 m/s, and at 3 m/s too (the mixed
                    # population at 7.2 s): its tank is closed at the wall
                    # top. The impeller's surface stayed below 2.1 m of the
                    # 4.95 m walls (3 m/s: 2.02 m with its shaft at 5 D,
                    # 2.03 m at 6 D). At 5 m/s the jets reach 15 m/s,
                    # so the sound speed is raised to 100 m/s, and alpha
                    # lowered in proportion: the artificial viscosity,
                    # alpha h c0 / 8, stays that of the 1 and 3 m/s cases
                    # (alpha = 0.1, c0 = 41.6 m/s), so that every speed
                    # stirs the same model fluid (docs/stirred_tank.md).
                    # Every case runs the surface form of the bodies'
                    # no-penetration safeguard: with the proximity form a
                    # fluid particle got into the paddle at 5 m/s
                    # (paddle_rho_1050_v5 at 6.0 s), and at 3 m/s the two
                    # forms' runs differ in the last-quarter Lacey index
                    # as much as the speeds do (StirredTankSafeguard, which
                    # keeps the cases run with the proximity form;
                    # docs/stirred_tank.md).
                    lid = dict(lid=None) if stirrer == 'paddle' else {}
                    fast = dict(c0=100, alpha=0.0416) if v >= 5 else {}
                    yield '%s_%s_v%d' % (stirrer, pop, v), dict(
                        stirrer=stirrer, speed=v, **opts, **lid, **fast,
                        body_guard='surface')

    def chance_sd(self, *runs):
        """What chance alone spreads a difference of two of the study's
        runs by (:func:`difference_row`): for the Lacey index the mean of
        the runs' relabelling s.d. (the runs that give one), for the
        layering index its exact s.d. over random relabellings."""
        lacey = [res['errors']['mean_lacey_relabelled_sd_last_quarter']
                 for res in runs if 'mean_lacey_relabelled_sd_last_quarter'
                 in res['errors']]
        return dict(lacey=np.mean(lacey) if lacey else None,
                    layering=layering_chance_sd(*self.population_sizes))

    def setup(self):
        self.cases = [Simulation(self.input_path(name),
                                 PY + 'stirred_tank_mixing.py',
                                 **self.threads(opts), **opts,
                                 **resume_if_stopped(self.input_path(name)))
                      for name, opts in self._runs()]

    @staticmethod
    def threads(opts):
        """How a case with ``opts`` runs: a case at the sound speed of
        100 m/s, as every 5 m/s case (175,032 steps against the 76,200 of
        the slower speeds' 41.6 m/s), on both cores with PySPH's OpenMP
        loops, the others on one core each, two at a time. Two threads made
        the 2D step 1.57 times faster than one (``benchmarks/
        openmp_threads.py``, docs/stirred_tank.md), which shortens such a
        case towards the length of a session here; two cases on one thread
        each get more done in all, and suit the slower speeds. PySPH's
        OpenMP loops change the rounding, not the model: the 1 m/s impeller
        run with them parts from the same run without them within 0.2 s
        (docs/stirred_tank.md, "The 1 m/s impeller's power and a disk caught
        between its blades"). So the threads are not among the options a
        record must match."""
        if opts.get('c0', 0) >= 100:
            return dict(job_info=dict(n_core=2, n_thread=2), openmp=None)
        return dict(job_info=JOB)

    def run(self):
        """Summary of the cases that have run (``-m`` runs a subset, e.g.
        ``python automate.py StirredTankStudy -m '*paddle_rho_1050_*'``, and
        :func:`summarise` makes this summary from them); the table lists the
        others as not run."""
        import shutil
        self.make_output_dir()
        final, rows, series = {}, [], {}
        for (name, opts), case in zip(self._runs(), self.cases):
            res, source = record_or_results(self.get_name(), name, case,
                                            opts=opts,
                                            since=self.since_for(opts))
            if res is None or source.startswith('outdated'):
                rows.append([name, not_run(case.input_path()) if res is None
                             else 'not run', source or ''] + [''] * 12)
                continue
            if res['status'] != 'completed':
                rows.append([name, res['status'], source,
                             '%.0f' % res['run_time_s']] + [''] * 10 +
                            [res.get('message', '')])
                continue
            e = res['errors']
            series[name] = res['curves']['mixing']
            add_final_point(final, name, opts['speed'], res)
            chance = e.get('mean_lacey_relabelled_sd_last_quarter')
            rows.append([name, res['status'], '%s (%s)' % (
                             source, short_version(res.get('code_version'))),
                         '%.0f' % res['run_time_s'],
                         '%.0f' % (res['run_time_s'] / res['t_final']),
                         '%.3f' % e['final_lacey_index'],
                         '%.3f' % e['mean_lacey_last_quarter'],
                         '–' if chance is None else '%.3f' % chance,
                         '%.3f' % e['mean_segregation_last_quarter'],
                         '%.2f' % e['mean_layering_last_quarter'],
                         '%.2f' % e['final_suspended_fraction'],
                         '%.2f' % e['mean_resting_last_quarter'],
                         '%.0f' % e['mean_power_W'],
                         '%.2g' % e['largest_overlap_over_R'],
                         '%.2g' % e['fluid_volume_change_rel']])
            for fig in ['mixing.gif', 'mixing.png'] + sorted(
                    os.path.basename(f) for f in
                    glob.glob(case.input_path('snapshot_*s.png'))):
                if os.path.exists(case.input_path(fig)):
                    shutil.copy(case.input_path(fig),
                                self.output_path('%s_%s' % (name, fig)))
        plot_final_points(final, self.population_sizes,
                          self.output_path('lacey_vs_speed.png'))
        plot_mixing_series(
            series.items(), (('lacey', 'Lacey index'),
                             ('segregation', 'segregation'),
                             ('layering', 'layering'),
                             ('suspended', 'off the floor'),
                             ('resting', 'at rest')),
            self.output_path('mixing_vs_time.png'), height=10)
        write_table(self.output_path('table.md'),
                    ['case', 'status', 'from (code)', 'run time [s]',
                     'wall time per simulated s', 'final Lacey',
                     'Lacey, last quarter',
                     'Lacey s.d. of random relabellings, last quarter',
                     'segregation, last quarter',
                     'layering, last quarter',
                     'off the floor at the end', 'at rest, last quarter',
                     'mean stirrer power from t = 0 [W/m]',
                     'max overlap / R', 'fluid volume change'],
                    rows)


class StudyVariants(ResumableProblem):
    """Cases of :class:`StirredTankStudy` run again with some of their
    options changed, each set beside the study's run of its case. A
    subclass names its runs in :meth:`variants`; each runs as the study's
    cases do (:meth:`StirredTankStudy.threads`) and resumes from its
    checkpoint."""
    since = StirredTankStudy.since

    def case_since(self, name):
        return self.since

    def variants(self, study_runs):
        """Each run's (name, options, the study's case it changes), from
        the study's cases and options ``study_runs``."""
        raise NotImplementedError

    def setup(self):
        self.study = StirredTankStudy(self.sim_dir, self.out_dir)
        self.study_runs = dict(self.study._runs())
        self.runs = list(self.variants(self.study_runs))
        self.cases = [Simulation(self.input_path(name),
                                 PY + 'stirred_tank_mixing.py',
                                 **StirredTankStudy.threads(opts), **opts,
                                 **resume_if_stopped(self.input_path(name)))
                      for name, opts, _ in self.runs]

    def study_run(self, name):
        """The study's run of its case ``name``, where the study runs it."""
        return Simulation(self.study.input_path(name), '')


class PaddleTurn(StudyVariants):
    """The size ratio's paddle cases at 3 and 5 m/s, which the paper's
    stroke stops on the overlap check (its turns press a row of two large
    disks against the end wall), run with the paddle's centre turning 3.3 D
    from each wall (``--paddle-turn 3.3``), which leaves room for any row
    that can form there (docs/stirred_tank.md, "Paddle, size ratio 1.2,
    5 m/s"). At 3 m/s the turn alone let a fluid particle through a wall
    after a slam, so the 3 m/s case is run with either of the two raised
    barriers of the no-penetration safeguard: its range at 1.0 dx
    (``--repulsion 0.833``) or the 5 m/s cases' sound speed and viscosity
    coefficient (c0 = 100 m/s, alpha = 0.0416). The 5 m/s case has that
    sound speed already and runs with the study's settings but the turn;
    so does the 1 m/s case, which completed with the paper's stroke, for
    whether the slower speeds need the raised barrier at the 3.3 D turn.

    ``table.md`` sets each beside the study's run of its case (the paper's
    stroke): its status or stop, the study's last-quarter measures, the
    stirrer's power and the checks; ``mixing_vs_time.png`` the mixing series
    of the runs that completed. Each run is kept as a record
    (``docs/records/paddle_turn/``). The study itself keeps the paper's
    stroke: changing it would run every paddle case again."""
    trials = {
        'size_ratio_1.2_v3_turn_3.3_repulsion_0.833': (
            'paddle_size_ratio_1.2_v3', dict(paddle_turn=3.3,
                                             repulsion=0.833)),
        'size_ratio_1.2_v3_turn_3.3_c0_100': (
            'paddle_size_ratio_1.2_v3', dict(paddle_turn=3.3, c0=100,
                                             alpha=0.0416)),
        'size_ratio_1.2_v5_turn_3.3': (
            'paddle_size_ratio_1.2_v5', dict(paddle_turn=3.3)),
        'size_ratio_1.2_v1_turn_3.3': (
            'paddle_size_ratio_1.2_v1', dict(paddle_turn=3.3))}

    def get_name(self):
        return 'paddle_turn'

    def variants(self, study_runs):
        return [(name, dict(study_runs[case], **changes), case)
                for name, (case, changes) in self.trials.items()]

    def add_row(self, rows, label, problem, name, case, opts):
        """Appends to ``rows`` the row of run ``name`` of ``problem`` (from
        its run or its record, :func:`record_or_results`) and returns its
        results, or None where it has neither with ``opts``."""
        res, source = record_or_results(problem, name, case, opts=opts,
                                        since=self.since)
        if res is None or source.startswith('outdated'):
            rows.append([label, source or not_run(case.input_path())] +
                        [''] * 12)
            return None
        head = [label, '%s (%s)' % (source, short_version(
            res.get('code_version'))), res['status'],
            '%.0f' % res['run_time_s'], '%.4g' % res['t_final']]
        if res['status'] != 'completed':
            rows.append(head + [''] * 8 + [res.get('message', '')])
            return res
        e = res['errors']
        rows.append(head + [
            '%.2f' % e['mean_lacey_last_quarter'],
            '%.3f' % e['mean_lacey_relabelled_sd_last_quarter'],
            '%.2f' % e['mean_layering_last_quarter'],
            '%.2f' % e['final_suspended_fraction'],
            '%.3f' % e['mean_resting_last_quarter'],
            '%.0f' % e['mean_power_W'],
            '%.2g' % e['largest_overlap_over_R'],
            '%.2g' % e['fluid_volume_change_rel'], ''])
        return res

    def run(self):
        self.make_output_dir()
        rows, series, shown = [], [], set()
        for (name, opts, case_name), case in zip(self.runs, self.cases):
            # The study's run of the case, once, above its first trial.
            if case_name not in shown:
                shown.add(case_name)
                self.add_row(rows, "%s, the study's (3 D turn)" % case_name,
                             self.study.get_name(), case_name,
                             self.study_run(case_name),
                             self.study_runs[case_name])
            res = self.add_row(rows, name, self.get_name(), name, case, opts)
            if res is not None and res['status'] == 'completed':
                series.append((name, res['curves']['mixing']))
        plot_mixing_series(series, WHOLE_RUN_PANELS,
                           self.output_path('mixing_vs_time.png'), height=9)
        write_table(self.output_path('table.md'),
                    ['case', 'from (code)', 'status', 'run time [s]',
                     'reached t [s]', 'Lacey, last quarter',
                     'Lacey s.d. of random relabellings, last quarter',
                     'layering, last quarter', 'off the floor at the end',
                     'at rest, last quarter',
                     'mean stirrer power from t = 0 [W/m]',
                     'max overlap / R', 'fluid volume change', 'stop'], rows)


class StirredTankResolution(ResumableProblem):
    """Resolution study of the stirred tank: the study's paddle case at 3 m/s,
    density 1050, closed tank (``paddle_rho_1050_v3``) at D/dx = 4 to 8 and
    10, to 2 s: the columns' entry (0.4-1 s) and the paddle's first stroke
    (from 1 s). The disks' mean height, the paddle's power and the Lacey index
    against time; a table of them at chosen times, with the observed order
    and extrapolated value where the three finest resolutions give one
    (:func:`sph_dem.analysis.observed_order`). Each run is kept whole as a
    record (``docs/records/stirred_tank_resolution/``): 2 s of series are
    small."""
    resolutions = (4, 5, 6, 7, 8, 10)
    # The study's form of the safeguard when these ran; the example's
    # default is now the surface form (StirredTankSafeguard runs it).
    case = dict(stirrer='paddle', speed=3, density=1050, lid=None,
                body_guard='proximity')
    final_time = 2.0
    heights_at = (0.55, 0.825, 1.1, 1.65, 2.0)
    stroke = (1.0, 2.0)

    def get_name(self):
        return 'stirred_tank_resolution'

    def case_since(self, name):
        return StirredTankStudy.since

    def setup(self):
        self.cases = [Simulation(self.input_path('d_dx_%d' % n),
                                 PY + 'stirred_tank_mixing.py', job_info=JOB,
                                 d_dx=n, tf=self.final_time, **self.case,
                                 **resume_if_stopped(
                                     self.input_path('d_dx_%d' % n)))
                      for n in self.resolutions]

    def completed(self, problem, name, case, opts):
        """A run's or record's results if it completed with ``opts`` and
        current code, else the table's row entry that says why not."""
        res, source = record_or_results(problem, name, case, thin=(),
                                        opts=dict(opts,
                                                  final_time=self.final_time),
                                        since=StirredTankStudy.since)
        note = not_completed(res, source, case.input_path())
        if note:
            return None, note
        return res, '%s (%s)' % (source, short_version(res['code_version']))

    def measure(self, res):
        """The mean heights at ``heights_at``, the mean power and its fluid
        part over ``stroke``, and the Lacey and layering indices at the end;
        with the curves the figure plots."""
        from sph_dem.stirrers import stirrer_power
        m, st = res['curves']['mixing'], res['curves']['stirrer']
        ts, power = np.array(st['t']), np.array(st['power'])
        fluid = stirrer_power(np.array(st['F_fluid']),
                              np.array(st['T_fluid']), np.array(st['v']),
                              np.array(st['omega']))
        on = (ts >= self.stroke[0]) & (ts <= self.stroke[1])
        width, early = 0.05, ts < self.final_time
        which = np.floor(ts[early] / width).astype(int)
        filled = np.unique(which)
        return dict(
            heights=list(np.interp(self.heights_at, m['t'], m['mean_up'])),
            power=np.mean(power[on]), fluid_power=np.mean(fluid[on]),
            lacey=m['lacey'][-1], layering=m['layering'][-1],
            curves=dict(t=m['t'], mean_up=m['mean_up'], lacey=m['lacey'],
                        power_t=(filled + 0.5) * width,
                        power=[power[early][which == k].mean()
                               for k in filled]))

    def tabulate(self, rows, runs, label, problem, name, case, opts,
                 legend=None):
        """Adds a run's table row to ``rows`` and, where it completed, its
        curves to ``runs`` (named ``legend``, by default ``label``);
        returns its measurements, or None."""
        res, source = self.completed(problem, name, case, opts)
        if res is None:
            rows.append([label, source] +
                        [''] * (len(self.header(label)) - 2))
            return None
        measured = self.measure(res)
        rows.append([label, source] + self.row(res, measured))
        runs.append((legend or label, measured))
        return measured

    def row(self, res, measured):
        """A completed run's table entries after its name and source."""
        e = res['errors']
        return ([res['n_particles'], res['n_steps'],
                 '%.0f' % res['run_time_s']] +
                ['%.4f' % h for h in measured['heights']] +
                ['%.0f' % measured['power'], '%.0f' % measured['fluid_power'],
                 '%.2f' % measured['lacey'], '%.2f' % measured['layering'],
                 '%.2g' % e['largest_overlap_over_R'],
                 '%.2g' % e['fluid_volume_change_rel']])

    def header(self, first):
        """The table's header, its first column named ``first``."""
        return ([first, 'from (code)', 'particles', 'steps', 'run time [s]'] +
                ['mean height at %g s [m]' % t for t in self.heights_at] +
                ['mean power, %g-%g s [W/m]' % self.stroke,
                 'its fluid part [W/m]', 'Lacey at %g s' % self.final_time,
                 'layering at %g s' % self.final_time, 'max overlap / R',
                 'fluid volume change'])

    def plot(self, runs, fname):
        """Mean height, 0.05 s means of the power and Lacey index against
        time of ``runs``, (label, measured) pairs."""
        fig, (ax_h, ax_p, ax_l) = plt.subplots(3, 1, figsize=(6, 9),
                                               sharex=True)
        for label, measured in runs:
            c = measured['curves']
            ax_h.plot(c['t'], c['mean_up'], label=label)
            ax_p.plot(c['power_t'], c['power'], label=label)
            ax_l.plot(c['t'], c['lacey'], label=label)
        ax_h.set_ylabel("disks' mean height [m]")
        ax_p.set_ylabel('paddle power, 0.05 s means [W/m]')
        ax_l.set_ylabel('Lacey index')
        ax_l.set_xlabel('t [s]')
        if runs:
            ax_h.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(self.output_path(fname), dpi=200)
        plt.close(fig)

    def run(self):
        from sph_dem.analysis import observed_order
        self.make_output_dir()
        rows, runs, measured = [], [], []
        for n, case in zip(self.resolutions, self.cases):
            m = self.tabulate(rows, runs, '%d' % n, self.get_name(),
                              'd_dx_%d' % n, case, dict(self.case, d_dx=n),
                              legend='D/dx = %d' % n)
            if m is not None:
                measured.append((1.0 / n, m['heights'] +
                                 [m['power'], m['fluid_power']]))
        if len(measured) >= 3:
            # From the three finest. Heights and powers; the Lacey and
            # layering indices of 54 disks swing by up to 0.3 between
            # outputs by chance, so they have no order.
            spacings, values = zip(*measured[-3:])
            fits = [observed_order(spacings, v) for v in zip(*values)]

            def shown(value, fmt):
                return 'none' if np.isnan(value) else fmt % value
            rows.append(['order p'] + [''] * 4 +
                        [shown(p, '%.2g') for p, _ in fits] + [''] * 4)
            rows.append(['extrapolated'] + [''] * 4 +
                        [shown(f, '%.4f') for _, f in fits[:-2]] +
                        [shown(f, '%.0f') for _, f in fits[-2:]] + [''] * 4)
        self.plot(runs, 'resolution.png')
        write_table(self.output_path('table.md'), self.header('D/dx'), rows)


class StirredTankSafeguard(StirredTankResolution):
    """The no-penetration safeguard at the disks and the paddle, the
    proximity form (the study's first runs') against the surface form
    (``--body-guard surface``, the study's):

    - the first stroke: the resolution study's case at D/dx = 5 (the
      study's resolution) and 6, from :class:`StirredTankResolution`, and
      this problem's surface runs of it, to 2 s (the columns' entry and the
      paddle's first stroke); the resolution study's table and figure, one
      row for each form and resolution (``table.md``, ``safeguard.png``);
    - the whole run: the study's cases (which run the surface form) run
      to their end with the proximity form, each beside the study's run:
      every case at 1 and 3 m/s, run with it before the study changed form,
      and ``fast_whole_runs`` at 5 m/s; the study's last-quarter measures
      with their spread over the last quarter and over random relabellings
      (``whole_run.md``), the mixing series of the pairs that both
      completed (``whole_run.png``), and the study's summary figure of the
      proximity runs (``proximity_vs_speed.png``);
    - the control: ``control``'s case run again with the study's form and
      other output times, so that its steps differ from the study's run
      near each output (PySPH shortens a step to land on an output): how
      far two runs of one form part by themselves over 11 s, beside how far
      the two forms' runs do (``whole_run.md``, ``whole_run.png``)."""
    resolutions = (5, 6)
    fast_whole_runs = ('paddle_rho_2500_v5',)
    # 44 outputs (every 0.25 s) instead of the study's 40 (every 0.275 s).
    control = ('paddle_rho_1050_v3', dict(n_frames=44))

    def get_name(self):
        return 'stirred_tank_safeguard'

    def case_since(self, name):
        whole = {own: opts for _, opts, own, _, _ in self.whole}
        return self.study.since_for(whole[name]) if name in whole else \
            StirredTankStudy.since

    def setup(self):
        paths = [self.input_path('d_dx_%d_surface' % n)
                 for n in self.resolutions]
        self.cases = [Simulation(path, PY + 'stirred_tank_mixing.py',
                                 job_info=JOB, d_dx=n, tf=self.final_time,
                                 **dict(self.case, body_guard='surface'),
                                 **resume_if_stopped(path))
                      for n, path in zip(self.resolutions, paths)]
        self.study = StirredTankStudy(self.sim_dir, self.out_dir)
        # Each whole run: the case's name and the study's options, and this
        # problem's run of it (with the proximity form, or the control), its
        # options and what the tables call it.
        study_runs = dict(self.study._runs())
        self.whole = [(name, opts, name + '_proximity',
                       dict(opts, body_guard='proximity'), 'proximity')
                      for name, opts in study_runs.items()
                      if opts['speed'] < 5 or name in self.fast_whole_runs]
        name, changes = self.control
        opts = study_runs[name]
        self.whole.append((name, opts, name + '_control',
                           dict(opts, **changes), 'control (%s, %d outputs)'
                           % (opts['body_guard'], changes['n_frames'])))
        for _, _, run_name, opts, _ in self.whole:
            path = self.input_path(run_name)
            self.cases.append(Simulation(path, PY + 'stirred_tank_mixing.py',
                                         job_info=JOB, **opts,
                                         **resume_if_stopped(path)))

    def run(self):
        self.make_output_dir()
        self.first_stroke()
        self.whole_run()

    def first_stroke(self):
        """``table.md`` and ``safeguard.png``: the two forms to 2 s."""
        study = super().get_name()
        rows, runs = [], []
        for n, surface in zip(self.resolutions, self.cases):
            name, opts = 'd_dx_%d' % n, dict(self.case, d_dx=n)
            proximity = Simulation(os.path.join(self.sim_dir, study, name),
                                   '')
            for label, problem, run_name, case, case_opts in [
                    ('proximity, D/dx = %d' % n, study, name,
                     proximity, opts),
                    ('surface, D/dx = %d' % n, self.get_name(),
                     name + '_surface', surface,
                     dict(opts, body_guard='surface'))]:
                self.tabulate(rows, runs, label, problem, run_name, case,
                              case_opts)
        self.plot(runs, 'safeguard.png')
        write_table(self.output_path('table.md'), self.header('safeguard'),
                    rows)

    def whole_run(self):
        """``whole_run.md`` and ``whole_run.png``: each whole run
        with the proximity and the surface form, its last-quarter measures
        (:func:`last_quarter`, :func:`whole_run_row`) and a pair's
        difference (:func:`difference_row`)."""
        study = self.study.get_name()
        rows, series, proximity = [], [], {}
        cases = self.cases[len(self.resolutions):]
        for (name, opts, own_name, own_opts, own_label), own in zip(
                self.whole, cases):
            theirs = Simulation(self.study.input_path(name), '')
            means = []
            for problem, run_name, case, case_opts, label in [
                    (self.get_name(), own_name, own, own_opts,
                     '%s, %s' % (name, own_label)),
                    (study, name, theirs, opts,
                     "%s, surface (the study's)" % name)]:
                res, source = record_or_results(
                    problem, run_name, case, opts=case_opts,
                    since=self.study.since_for(opts))
                note = not_completed(res, source, case.input_path())
                if note:
                    rows.append([label, note] + [''] * 10)
                    continue
                m, quarter = last_quarter(res, source)
                means.append((label, m, quarter, res))
                if case_opts.get('body_guard') == 'proximity':
                    add_final_point(proximity, name, opts['speed'], res)
                rows.append(whole_run_row(label, source, res, quarter))
            if len(means) == 2:
                # The figure: the pairs that both completed (the study's run
                # of the control's case once).
                series += [(label, m) for label, m, _, _ in means
                           if label not in dict(series)]
                (_, _, first, res_a), (_, _, second, res_b) = means
                rows.append(difference_row(
                    '%s, surface − %s' % (name, own_label), first, second,
                    self.study.chance_sd(res_a, res_b)))
        write_table(self.output_path('whole_run.md'),
                    ['case, safeguard'] + WHOLE_RUN_HEADER[1:], rows)
        plot_mixing_series(series, WHOLE_RUN_PANELS,
                           self.output_path('whole_run.png'), height=9)
        self.proximity_points = proximity
        plot_final_points(proximity, self.study.population_sizes,
                          self.output_path('proximity_vs_speed.png'))


class StudyResolution(StudyVariants):
    """Whether the study's comparison of densities holds at other
    resolutions: the paddle with disks of density 1050, which the stirred
    water keeps off the floor, and 2500, which settle into a bed, run to
    11 s at other D/dx with the study's options otherwise, beside the
    study's runs (D/dx = 5): at 1 and 3 m/s at D/dx = 4 and 6, at 5 m/s at
    D/dx = 4; the mixed population, whose two densities separate within
    one run (its layering), at 1 m/s at D/dx = 4 and 6 and at 3 and 5 m/s
    at D/dx = 4; the size ratio, whose two sizes end mixed in height in the
    study's run, at 1 m/s at D/dx = 4 and 6; density 1500, whose bed the
    strokes keep stirring in the study's runs, at 1, 3 and 5 m/s at D/dx = 4;
    and the impeller at 1 and 3 m/s at D/dx = 4 and 6 (``compared``: each
    group of cases, a pair of densities or one case, and its resolutions).
    ``table.md`` gives each run's last-quarter
    measures (:func:`last_quarter`), each run's change from the study's run
    of its case, and for a pair the density's effect (2500 less 1050) at
    each speed and resolution, each in standard errors and chance spreads
    (:func:`difference_row`); ``mixing_vs_time_v1.png``, ``_v3.png`` and
    ``_v5.png`` the mixing series of each speed's pair,
    ``mixing_vs_time_<case>.png`` those of a one-case group (``<case>``
    without ``paddle_``).
    :class:`StirredTankResolution` runs a 3 m/s case to 2 s at D/dx = 4 to
    10; this problem runs whole cases, at the cost of resolutions near the
    study's (particles times steps: 1.65 times the study's at D/dx = 6, 2.6
    times at D/dx = 7). Each run is kept as a record
    (``docs/records/study_resolution/``)."""
    compared = {('paddle_rho_1050_v1', 'paddle_rho_2500_v1'): (4, 6),
                ('paddle_rho_1050_v3', 'paddle_rho_2500_v3'): (4, 6),
                ('paddle_rho_1050_v5', 'paddle_rho_2500_v5'): (4,),
                ('paddle_mixed_1050_2500_v1',): (4, 6),
                ('paddle_mixed_1050_2500_v3',): (4,),
                ('paddle_mixed_1050_2500_v5',): (4,),
                ('paddle_size_ratio_1.2_v1',): (4, 6),
                ('paddle_rho_1500_v1',): (4,),
                ('paddle_rho_1500_v3',): (4,),
                ('paddle_rho_1500_v5',): (4,),
                ('impeller_rho_1050_v1',): (4, 6),
                ('impeller_rho_1050_v3',): (4, 6)}
    panels = (('lacey', 'Lacey index'), ('layering', 'layering'),
              ('mean_up', "disks' mean height [m]"),
              ('suspended', 'off the floor'), ('resting', 'at rest'))

    def get_name(self):
        return 'study_resolution'

    def variants(self, study_runs):
        return [('%s_d_dx_%d' % (name, n), dict(study_runs[name], d_dx=n),
                 name) for pair, resolutions in self.compared.items()
                for name in pair for n in resolutions]

    def run(self):
        self.make_output_dir()
        rows = []
        for group, resolutions in self.compared.items():
            done, series = {}, []
            for name in group:
                study_d_dx, runs_done = self.case_rows(name, rows, series)
                done.update(runs_done)
                # Each resolution against the study's.
                for n in resolutions:
                    if study_d_dx and (name, n) in done:
                        rows.append(self.difference(
                            '%s: D/dx = %g − %g' % (name, n, study_d_dx),
                            done[name, study_d_dx], done[name, n]))
            if len(group) == 2:
                self.density_effect(group, done, rows)
                figure = group[0].rsplit('_', 1)[1]    # the speed
            else:
                figure = group[0].replace('paddle_', '')
            plot_mixing_series(series, self.panels, self.output_path(
                'mixing_vs_time_%s.png' % figure), height=11)
        write_table(self.output_path('table.md'),
                    WHOLE_RUN_HEADER[:2] + ['D/dx', 'particles', 'steps'] +
                    WHOLE_RUN_HEADER[2:], rows)

    def case_rows(self, name, rows, series):
        """Appends the rows of the study's run of case ``name`` and of its
        runs here to ``rows`` and their mixing series to ``series``; returns
        the study run's D/dx (None unless it completed) and the completed
        runs' (last-quarter measures, results) by (case, D/dx)."""
        study = self.study.get_name()
        runs = [(study, name, self.study_run(name), self.study_runs[name],
                 None, "%s, the study's" % name)] + [
            (self.get_name(), own, case, opts, opts['d_dx'], own)
            for (own, opts, case_name), case in zip(self.runs, self.cases)
            if case_name == name]
        done, study_d_dx = {}, None
        for problem, run_name, case, opts, d_dx, label in runs:
            res, source = record_or_results(problem, run_name, case,
                                            opts=opts, since=self.since)
            note = not_completed(res, source, case.input_path())
            if note:
                rows.append([label, note, d_dx or ''] + [''] * 12)
                continue
            m, quarter = last_quarter(res, source)
            d_dx = res['parameters']['d_dx']
            done[name, d_dx] = quarter, res
            if problem == study:
                study_d_dx = d_dx
            series.append(('%s, D/dx = %g' % (name, d_dx), m))
            row = whole_run_row(label, source, res, quarter)
            rows.append(row[:2] + ['%g' % d_dx, res['n_particles'],
                                   res['n_steps']] + row[2:])
        return study_d_dx, done

    def density_effect(self, pair, done, rows):
        """Appends to ``rows`` the study's comparison of the ``pair``
        (light, heavy) at each resolution ``done`` has both runs of."""
        light, heavy = pair
        for d_dx in sorted({d for _, d in done}):
            if (light, d_dx) in done and (heavy, d_dx) in done:
                rows.append(self.difference(
                    'D/dx = %g: %s − %s' % (d_dx, heavy, light),
                    done[light, d_dx], done[heavy, d_dx]))

    def difference(self, label, first, second):
        """The table row of ``second``'s measures less ``first``'s, each a
        (last-quarter measures, results) pair."""
        row = difference_row(label, first[0], second[0],
                             self.study.chance_sd(first[1], second[1]))
        return row[:2] + [''] * 3 + row[2:]


def curve_arrays(res, name):
    """The series of results ``res``' curves ``name``, as arrays."""
    return {k: np.asarray(v) for k, v in res['curves'][name].items()}


def stirrer_series(res, source):
    """A stirred-tank run's stirrer series as arrays at every tenth sample,
    a record's (``source`` 'record') or a run's alike, so that a run's
    numbers do not change when its outputs are gone."""
    st = curve_arrays(res, 'stirrer')
    if source == 'run':
        st = {k: v[::RECORD_EVERY] for k, v in st.items()}
    return st


def fluid_power(res, source):
    """A stirred-tank run's power into the fluid [W/m], from the fluid's
    force and torque on the stirrer (:func:`sph_dem.stirrers.
    stirrer_power`), as ``(t, power)`` at every tenth sample
    (:func:`stirrer_series`)."""
    from sph_dem.stirrers import stirrer_power
    st = stirrer_series(res, source)
    return st['t'], stirrer_power(st['F_fluid'], st['T_fluid'], st['v'],
                                  st['omega'])


def window_mean(t, values, start, end):
    """Mean of ``values`` sampled at ``t`` over ``start`` <= t <= ``end``."""
    return float(np.mean(values[(t >= start) & (t <= end)]))


def spread(values, fmt):
    """``values``' mean +- standard deviation (range), each as ``fmt``."""
    return ('%s +- %s (%s-%s)' % (fmt, fmt, fmt, fmt)) % (
        np.mean(values), np.std(values, ddof=1), np.min(values),
        np.max(values))


def power_stairs(ax, t, power, t_final, bin_s, label):
    """Draws on ``ax`` the power sampled at ``t`` as its means over bins of
    ``bin_s`` from 0 to ``t_final`` (:func:`window_mean`); returns the
    stairs."""
    edges = np.arange(0.0, t_final + 1e-9, bin_s)
    return ax.stairs([window_mean(t, power, a, b) for a, b in
                      zip(edges[:-1], edges[1:])], edges, label=label)


class ImpellerDissipation(StudyVariants):
    """The impeller's power, which falls by about 30 % from D/dx = 5 (the
    study) to 6 (:class:`StudyResolution`) at 1 and 3 m/s, against the model
    fluid's two dissipation terms that scale with the spacing: the
    artificial viscosity, alpha h c0 / 8, and the delta-SPH diffusion,
    delta h c0. At D/dx = 6 with the study's alpha = delta = 0.1 both are
    5/6 of the study's; these runs hold them at the study's, alpha = delta
    = 0.1 x 6 / 5 = 0.12 (the 3 m/s spin-up, to 2 s, then agrees with the
    study's within 2 %: docs/stirred_tank.md, "The impeller at D/dx = 6").

    ``table.md`` sets each beside the study's run of its case and the
    D/dx = 6 run with alpha = delta = 0.1: the last-quarter measures, the
    stirrer's power from all samples and its power into the fluid over the
    spin-up (0-2 s) and after it (2-11 s), from every tenth sample
    (:func:`fluid_power`; the power into the disks comes in strikes, which
    every tenth sample misses or counts ten times: its mean from them is
    not shown);
    ``power_vs_time.png`` the power into the fluid in 0.5 s bins. Each run
    is kept as a record (``docs/records/impeller_dissipation/``)."""
    d_dx, alpha_delta = 6, 0.12
    speeds = (1, 3)
    bin_s = 0.5

    def get_name(self):
        return 'impeller_dissipation'

    def variants(self, study_runs):
        return [('impeller_rho_1050_v%d_d_dx_%d_alpha_delta_%g' % (
            v, self.d_dx, self.alpha_delta), dict(
                study_runs['impeller_rho_1050_v%d' % v], d_dx=self.d_dx,
                alpha=self.alpha_delta, delta=self.alpha_delta),
            'impeller_rho_1050_v%d' % v) for v in self.speeds]

    def setup(self):
        super().setup()
        self.resolution = StudyResolution(self.sim_dir, self.out_dir)

    def compared_runs(self, name, opts, case, case_name):
        """Run ``name``'s three runs: the study's, StudyResolution's at the
        same D/dx and its own, each as (label, problem, name, case,
        options)."""
        at_d_dx = '%s_d_dx_%d' % (case_name, self.d_dx)
        study_opts = self.study_runs[case_name]
        return [
            ("%s, the study's (D/dx = 5)" % case_name,
             self.study.get_name(), case_name, self.study_run(case_name),
             study_opts),
            ('%s, alpha = delta = 0.1' % at_d_dx,
             self.resolution.get_name(), at_d_dx,
             Simulation(self.resolution.input_path(at_d_dx), ''),
             dict(study_opts, d_dx=self.d_dx)),
            (name, self.get_name(), name, case, opts)]

    def run(self):
        self.make_output_dir()
        rows, curves = [], []
        for (name, opts, case_name), case in zip(self.runs, self.cases):
            for label, problem, run_name, run_case, run_opts in \
                    self.compared_runs(name, opts, case, case_name):
                res, source = record_or_results(problem, run_name, run_case,
                                                opts=run_opts,
                                                since=self.since)
                note = not_completed(res, source, run_case.input_path())
                if note:
                    rows.append([label, note] + [''] * 16)
                    continue
                _, quarter = last_quarter(res, source)
                row = whole_run_row(label, source, res, quarter)
                scheme = res['scheme']
                t, power = fluid_power(res, source)
                rows.append(row[:2] + [
                    '%g' % res['parameters']['d_dx'],
                    '%g' % scheme['alpha'], '%g' % scheme['delta']] +
                    row[2:10] + ['%.0f' % window_mean(t, power, a, b)
                                 for a, b in ((0, 2), (2, res['t_final']),
                                              (0, res['t_final']))] +
                    row[10:])
                curves.append((label, res['parameters']['speed'],
                               res['t_final'], t, power))
        write_table(self.output_path('table.md'), WHOLE_RUN_HEADER[:2] + [
            'D/dx', 'alpha', 'delta'] + WHOLE_RUN_HEADER[2:10] + [
            'power into the fluid, 0-2 s [W/m]',
            'power into the fluid, 2 s to the end [W/m]',
            'power into the fluid, from t = 0 [W/m]'] +
            WHOLE_RUN_HEADER[10:], rows)
        self.plot_power(curves)

    def plot_power(self, curves):
        """The power into the fluid in ``bin_s`` bins, a panel a speed."""
        fig, axes = plt.subplots(len(self.speeds), 1, figsize=(6, 6),
                                 sharex=True)
        for ax, v in zip(axes, self.speeds):
            for label, speed, t_final, t, power in curves:
                if speed != v:
                    continue
                power_stairs(ax, t, power, t_final, self.bin_s, label)
            ax.set_ylabel('power into the fluid [W/m]\n%g m/s' % v)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=6)
        axes[-1].set_xlabel('t [s]')
        fig.tight_layout()
        fig.savefig(self.output_path('power_vs_time.png'), dpi=200)
        plt.close(fig)


class ImpellerCaughtDisk(StudyVariants):
    """The 1 m/s impeller at D/dx = 6 (:class:`ImpellerDissipation`) puts
    about half the study's power into the fluid over 3-7 s, with the
    h-scaled dissipation held at the study's. The study's runs kept no
    series of the flow at the blades; these runs keep them (the impeller
    series of ``results.json``, :func:`sph_dem.analysis.impeller_flow`, at
    every output): the study's case again to 7 s (D/dx = 5), and the case
    at D/dx = 7 with alpha = delta = 0.14 (alpha h c0 / 8 and delta h c0 at
    the study's) to 6 s. The D/dx = 6 run comes from ImpellerDissipation
    (its outputs post-processed again for the series); StudyResolution's
    D/dx = 6 run, with alpha = delta = 0.1, whose outputs are gone, is run
    again to 4 s.

    ``table.md`` gives each run's means over windows of time: the power into
    the fluid (every tenth sample, :func:`fluid_power`), the fluid's
    rotation rate inside the blades' circle over the impeller's, its
    torque on each stretch of the blades and the distance of the disk
    nearest the shaft (over the outputs in the window);
    ``caught_disk.png`` the power in 0.5 s bins, the torque on the stretch
    0.3-0.4 m and that distance against time. Each run is kept as a record
    (``docs/records/impeller_caught_disk/``)."""
    trials = {'impeller_rho_1050_v1_tf_7': dict(tf=7),
              'impeller_rho_1050_v1_d_dx_6_tf_4': dict(d_dx=6, tf=4),
              'impeller_rho_1050_v1_d_dx_7_alpha_delta_0.14_tf_6': dict(
                  d_dx=7, alpha=0.14, delta=0.14, tf=6)}
    windows = ((1, 2), (2, 3), (3, 5), (5, 7), (7, 9), (9, 11))
    bin_s = 0.5
    # The blades' half-length (examples/stirred_tank_mixing.py, BLADE), and
    # the stretch of them whose torque the figure shows, where the disk of
    # the D/dx = 6 run rode over 3-5 s.
    blade_radius = 0.45
    plotted_band = 'T_fluid_0.3-0.4m'

    def get_name(self):
        return 'impeller_caught_disk'

    def variants(self, study_runs):
        return [(name, dict(study_runs['impeller_rho_1050_v1'], **changes),
                 'impeller_rho_1050_v1')
                for name, changes in self.trials.items()]

    def setup(self):
        super().setup()
        self.dissipation = ImpellerDissipation(self.sim_dir, self.out_dir)
        self.dissipation.setup()

    def compared_runs(self):
        """(label, problem, name, case, options) of each run: these three
        and ImpellerDissipation's at 1 m/s, in the order of D/dx."""
        d = self.dissipation
        (name, opts, _), case = next(
            (run, case) for run, case in zip(d.runs, d.cases)
            if run[2] == 'impeller_rho_1050_v1')
        runs = [(n, self.get_name(), n, c, o)
                for (n, o, _), c in zip(self.runs, self.cases)]
        return runs[:2] + [(name, d.get_name(), name, case, opts)] + runs[2:]

    @staticmethod
    def band_names(series):
        return [k for k in series if k.startswith('T_fluid_')]

    def read_run(self, problem, name, case, opts):
        """Run ``name``'s results and where they come from (its run or
        record), and why the table cannot use them (None where it can)."""
        res, source = record_or_results(problem, name, case, opts=opts,
                                        since=self.since)
        note = not_completed(res, source, case.input_path())
        if not note and 'impeller' not in res['curves']:
            note = ('%s without the impeller series (run its --post-process)'
                    % source)
        return res, source, note

    def run(self):
        self.make_output_dir()
        rows, curves = [], []
        for label, problem, name, case, opts in self.compared_runs():
            res, source, note = self.read_run(problem, name, case, opts)
            if note:
                rows.append([label, note])
                continue
            t, power = fluid_power(res, source)
            series = self.impeller_series(name, res, curves)
            for a, b in self.windows:
                if a >= res['t_final']:
                    break
                b = min(b, res['t_final'])
                rows.append([label, source, '%g-%g s' % (a, b)] +
                            self.window_cells(t, power, series, a, b))
            curves.append((label, res['t_final'], t, power, series))
        write_table(self.output_path('table.md'), [
            'run', 'source', 'window'] + self.window_header(curves), rows)
        self.plot(curves)

    def impeller_series(self, name, res, curves):
        """Run ``name``'s impeller series (from its results ``res``), as
        arrays, checked to have the bands of those in ``curves``."""
        series = curve_arrays(res, 'impeller')
        bands = self.band_names(series)
        if self.plotted_band not in bands or any(
                self.band_names(c[4]) != bands for c in curves):
            raise ValueError('%s: its impeller series has the bands %s, '
                             'not those of the other runs with %s.' % (
                                 name, bands, self.plotted_band))
        return series

    def window_cells(self, t, power, series, a, b):
        """A run's means over a <= t <= b: the power into the fluid
        (``power`` at ``t``) and the impeller ``series``, and how many of its
        outputs then have a disk inside the blades' circle."""
        s = series['t']
        return ['%.0f' % window_mean(t, power, a, b),
                '%.3f' % (window_mean(s, series['fluid_rate_inside'], a, b) /
                          window_mean(s, series['omega'], a, b))] + [
            '%.1f' % window_mean(s, series[k], a, b)
            for k in self.band_names(series)] + [
            '%.3f' % window_mean(s, series['nearest_disk_r'], a, b),
            '%d/%d' % self.outputs_caught(series, a, b)]

    def outputs_caught(self, series, a, b):
        """How many of the outputs over a <= t <= b in the impeller
        ``series`` have a disk inside the blades' circle, and of how many."""
        s = series['t']
        window = (s >= a) & (s <= b)
        caught = series['nearest_disk_r'][window] < self.blade_radius
        return np.count_nonzero(caught), np.count_nonzero(window)

    def window_header(self, curves):
        """The headings of :meth:`window_cells`, with the bands of the runs
        in ``curves``."""
        bands = self.band_names(curves[0][4]) if curves else []
        return ['power into the fluid [W/m]',
                "fluid's rotation inside the blades' circle / impeller's"] + [
            'torque on the blades, r = %s [N m/m]' % k[len('T_fluid_'):]
            for k in bands] + [
            "nearest disk's distance from the shaft [m]",
            "outputs with a disk's centre inside the blades' circle"]

    def plot(self, curves, figure='caught_disk.png'):
        fig, axes = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
        for label, t_final, t, power, series in curves:
            line = power_stairs(axes[0], t, power, t_final, self.bin_s,
                                label)
            colour = line.get_edgecolor()
            axes[1].plot(series['t'], series[self.plotted_band], '.-',
                         color=colour, ms=3)
            axes[2].plot(series['t'], series['nearest_disk_r'], '.-',
                         color=colour, ms=3)
        axes[0].set_ylabel('power into\nthe fluid [W/m]')
        axes[0].legend(fontsize=6)
        axes[1].set_ylabel('torque on the blades\nat r = %s [N m/m]'
                           % self.plotted_band[len('T_fluid_'):])
        axes[2].axhspan(0.0, self.blade_radius, color='0.9')
        axes[2].set_ylabel("nearest disk's\ndistance from the shaft [m]")
        axes[2].set_ylim(0.0, 1.0)
        axes[2].set_xlabel('t [s]')
        fig.tight_layout()
        fig.savefig(self.output_path(figure), dpi=200)
        plt.close(fig)


class ImpellerRepeats(ImpellerCaughtDisk):
    """How often a disk is caught between the 1 m/s impeller's blades. The
    disks' flow amplifies small differences, so a run is one sample of its
    case: the study's 1 m/s impeller is run again to 5 s from starts with
    each disk moved by up to 1e-4 m (``--disk-jitter``, D / 1100), five
    times at the study's D/dx = 5 and four times at D/dx = 6 with alpha =
    delta = 0.12 (:class:`ImpellerDissipation`'s run, in which a disk was caught),
    beside :class:`ImpellerCaughtDisk`'s runs, which are one more sample of
    each from the unmoved start.

    ``table.md`` gives each run's means over 3-5 s (:meth:`window_cells`;
    to the run's end where it ends sooner) and the closest a disk came to
    the shaft from 2 s to the window's end; then, for each resolution and
    dissipation with more than one run to 5 s, the power's mean, standard
    deviation and range, how many runs had a caught disk (a disk's centre
    inside the blades' circle at more than half the outputs of 3-5 s; a
    disk that passes the blades' tips and leaves is not one), how many had
    a disk ride a blade (touching the blades at more than half the
    samples; each run's power into the disks is given too), and the mean,
    spread and range of the Lacey index over 3-5 s beside the runs' mean
    chance spread (the s.d. of random relabellings); ``repeats.png`` the
    runs at D/dx = 5 as ``caught_disk.png`` draws them. Each run is kept as
    a record (``docs/records/impeller_repeats/``)."""
    jitter = 1e-4
    window = (3, 5)
    # Disks first come inside the blades' circle at 1.9-2.5 s, where the
    # cloud meets the spun-up impeller: the closest approach counts from 2 s.
    approach_from = 2.0
    # A run caught a disk where a disk's centre is inside the blades'
    # circle at more than this fraction of the window's outputs (the caught
    # disk of ImpellerDissipation's D/dx = 6 run: all; disks passing the
    # tips and leaving: up to a quarter), and had one ride a blade where a
    # disk touches the blades at more than this fraction of its samples.
    caught_fraction = 0.5
    # Seeds of the moved starts, by (D/dx, alpha = delta; None: the
    # study's).
    seeds = {(5, None): (1, 2, 3, 4, 5), (6, 0.12): (1, 2, 3, 4)}

    @property
    def trials(self):
        trials = {}
        for (d_dx, alpha_delta), seeds in self.seeds.items():
            case, changes = 'impeller_rho_1050_v1', {}
            if d_dx != 5:
                case += '_d_dx_%d' % d_dx
                changes['d_dx'] = d_dx
            if alpha_delta is not None:
                case += '_alpha_delta_%g' % alpha_delta
                changes.update(alpha=alpha_delta, delta=alpha_delta)
            for seed in seeds:
                trials['%s_disk_jitter_%g_seed_%d_tf_%g' % (
                    case, self.jitter, seed, self.window[1])] = dict(
                        changes, disk_jitter=self.jitter, seed=seed,
                        tf=self.window[1])
        return trials

    def get_name(self):
        return 'impeller_repeats'

    def setup(self):
        # Not ImpellerCaughtDisk.setup: the problem set up below sets up
        # ImpellerDissipation itself.
        StudyVariants.setup(self)
        self.caught_disk = ImpellerCaughtDisk(self.sim_dir, self.out_dir)
        self.caught_disk.setup()

    def compared_runs(self):
        """(label, problem, name, case, options) of each run:
        ImpellerCaughtDisk's, then these."""
        return self.caught_disk.compared_runs() + [
            (n, self.get_name(), n, c, o)
            for (n, o, _), c in zip(self.runs, self.cases)]

    def blade_contact(self, res, source, a, b):
        """A run's power into the disks through their contact with the blades
        over a <= t <= b [W/m], and at how many of its samples then (every
        tenth, :func:`stirrer_series`) a disk touches the blades, of how
        many."""
        from sph_dem.stirrers import stirrer_power
        st = stirrer_series(res, source)
        window = (st['t'] >= a) & (st['t'] <= b)
        power = stirrer_power(st['F_particles'], st['T_particles'], st['v'],
                              st['omega'])
        touching = np.any(st['F_particles'][window] != 0, axis=1) | np.any(
            st['T_particles'][window] != 0, axis=1)
        return (float(power[window].mean()), int(np.count_nonzero(touching)),
                int(np.count_nonzero(window)))

    def read_run(self, problem, name, case, opts):
        """As :meth:`ImpellerCaughtDisk.read_run`, and a note where the run
        lacks the Lacey index's chance spread."""
        res, source, note = ImpellerCaughtDisk.read_run(self, problem, name,
                                                        case, opts)
        if not note and 'lacey_relabelled_sd' not in res['curves']['mixing']:
            note = '%s without the Lacey index\'s chance spread' % source
        return res, source, note

    def run(self):
        self.make_output_dir()
        rows, curves, resolutions, samples = [], [], [], {}
        a = self.window[0]
        for label, problem, name, case, opts in self.compared_runs():
            res, source, note = self.read_run(problem, name, case, opts)
            if note:
                rows.append([label, note])
                continue
            if res['t_final'] <= a:
                rows.append([label, '%s, ending at %g s, before the window'
                             % (source, res['t_final'])])
                continue
            t, power = fluid_power(res, source)
            series = self.impeller_series(name, res, curves)
            b = min(self.window[1], res['t_final'])
            s = series['t']
            mixing = curve_arrays(res, 'mixing')
            lacey, chance = (window_mean(mixing['t'], mixing[k], a, b) for k
                             in ('lacey', 'lacey_relabelled_sd'))
            disks_power, touching, samples_in = self.blade_contact(
                res, source, a, b)
            cells = self.window_cells(t, power, series, a, b) + [
                '%.3f' % series['nearest_disk_r'][
                    (s >= self.approach_from) & (s <= b)].min(),
                '%.3f' % lacey, '%.3f' % chance, '%.0f' % disks_power,
                '%d/%d' % (touching, samples_in)]
            p = res['parameters']
            rows.append([label, source, '%g' % p['d_dx'],
                         '%g, %g' % (res['scheme']['alpha'],
                                     res['scheme']['delta']),
                         '%g m, seed %d' % (p['disk_jitter'], p['seed'])
                         if p.get('disk_jitter') else 'none',
                         '%g-%g s' % (a, b)] + cells)
            curves.append((label, res['t_final'], t, power, series))
            resolutions.append(p['d_dx'])
            # Only runs over the whole window are samples of its mean (a
            # shorter run, such as ImpellerCaughtDisk's to 4 s, is shown
            # alone).
            if res['t_final'] >= self.window[1] - 1e-9:
                scheme = res['scheme']
                inside, outputs = self.outputs_caught(series, a, b)
                samples.setdefault((p['d_dx'], scheme['alpha'],
                                    scheme['delta']), []).append(
                    (window_mean(t, power, a, b),
                     inside > self.caught_fraction * outputs,
                     touching > self.caught_fraction * samples_in,
                     lacey, chance))
        header = ['run', 'source', 'D/dx', 'alpha, delta', 'start moved by',
                  'window'] + self.window_header(curves) + [
            "closest disk to the shaft, %g s to the window's end [m]"
            % self.approach_from, 'Lacey index',
            'Lacey s.d. of random relabellings', 'power into the disks [W/m]',
            'samples with a disk touching the blades']
        for (d_dx, alpha, delta), runs in samples.items():
            if len(runs) < 2:
                continue
            power, caught, riding, lacey, chance = (np.array(v)
                                                    for v in zip(*runs))
            cells = {
                'run': 'the %d runs at D/dx = %g, alpha = %g, delta = %g' % (
                    len(runs), d_dx, alpha, delta),
                'D/dx': '%g' % d_dx, 'alpha, delta': '%g, %g' % (alpha, delta),
                'window': '%g-%g s' % self.window,
                'power into the fluid [W/m]': spread(power, '%.0f'),
                "outputs with a disk's centre inside the blades' circle":
                    '%d of %d runs caught a disk' % (np.count_nonzero(caught),
                                                     len(runs)),
                'Lacey index': spread(lacey, '%.3f'),
                'Lacey s.d. of random relabellings': '%.3f' % chance.mean(),
                'samples with a disk touching the blades':
                    '%d of %d runs had a disk ride a blade' % (
                        np.count_nonzero(riding), len(runs))}
            rows.append([cells.get(h, '') for h in header])
        write_table(self.output_path('table.md'), header, rows)
        self.plot([c for c, d_dx in zip(curves, resolutions) if d_dx == 5],
                  'repeats.png')


PROBLEMS = [PoiseuilleProfile, PoiseuilleErrorVsRunTime, HydrostaticPressure,
            HydrostaticErrorVsRunTime, ChungOoiImpact, KharazObliqueImpact,
            DEMStability, CylinderWaterEntry, SettlingCylinder,
            TwoParticlesSettling, WedgeEntry, FloatingBody, CubeWaterEntry3D,
            CoupledExtremeCases, FastWaterEntry, StirredTankStudy,
            StirredTankResolution, StirredTankSafeguard, StirredTank3D,
            WallSafeguardRange, PaddleTurn, StudyResolution,
            ImpellerDissipation, ImpellerCaughtDisk, ImpellerRepeats]

SIMULATION_DIR, OUTPUT_DIR = 'outputs', os.path.join('manuscript', 'figures')


def summarise(name):
    """Make a problem's figures and tables from the cases that have run,
    without running the others (automan's ``-m`` runs a subset of cases but
    then skips the figures): ``python -c "import automate;
    automate.summarise('StirredTankStudy')"``."""
    problem = {p.__name__: p for p in PROBLEMS}[name](SIMULATION_DIR,
                                                      OUTPUT_DIR)
    problem.setup()
    problem.run()


if __name__ == '__main__':
    automator = Automator(simulation_dir=SIMULATION_DIR,
                          output_dir=OUTPUT_DIR, all_problems=PROBLEMS)
    automator.run()
