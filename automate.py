"""Reproduce every figure of the study: ``python automate.py``.

Simulations go to ``outputs/<problem>/<case>/``, figures and tables to
``manuscript/figures/<problem>/``. automan's own options select a subset,
e.g. ``python automate.py PoiseuilleProfile`` or ``python automate.py -h``.

Every run is single-threaded and scheduled with one core of this 2-core
machine (``n_core=1``), so at most two run at once, one per core; wall times
in the error-against-run-time figures are those of such runs.
"""

import json
import os

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

import matplotlib  # noqa: E402
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from automan.api import Automator, PySPHProblem, Simulation  # noqa: E402

from sph_dem.analysis import convergence_order  # noqa: E402

JOB = dict(n_core=1, n_thread=1)
PY = 'python examples/'


def results(case):
    with open(case.input_path('results.json')) as f:
        return json.load(f)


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
        plot_error_vs_time(self.output_path('hydrostatic_error_vs_runtime.png'),
                           times, errs, ['H/dx=%d' % round(1 / d) for d in dxs])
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


PROBLEMS = [PoiseuilleProfile, PoiseuilleErrorVsRunTime, HydrostaticPressure,
            HydrostaticErrorVsRunTime]

if __name__ == '__main__':
    automator = Automator(simulation_dir='outputs',
                          output_dir=os.path.join('manuscript', 'figures'),
                          all_problems=PROBLEMS)
    automator.run()
