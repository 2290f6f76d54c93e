"""Where the time of a stirred-tank run goes (issue 5, performance).

Runs ``examples/stirred_tank_mixing.py`` at its default resolution for a
fixed number of steps under ``cProfile`` and prints the wall time per step
split into:

- each compiled group of the scheme (PySPH's own timer,
  ``profile_info.csv``), named after the equations it holds: fluid
  continuity, ghost state of walls and bodies, fluid momentum, fluid force
  on the bodies' members;
- the neighbour search (``nnps.update``);
- the Python side of the rigid bodies (body-level DEM contact, the
  implicit dummy-particle acceleration, placing the members) and the
  watchdog's checks after each step;
- output and the rest (the body kick and the stirrer's records among it).

Also prints the projected wall time per simulated second, from the step
size. The particle count and the step do not change during a run, but the
body contacts do: the first steps (the paddle starts at 1 s) have the disks
falling apart, a settled bed has about 90 touching pairs.
``--checkpoint DIR`` therefore profiles the steps after the checkpoint of a
run (stopped or finished: a copy is resumed in a temporary directory, with
the options the run was started with).

    python benchmarks/stirred_tank_profile.py [--steps 300] [--stirrer
        impeller] [--speed 3]
    python benchmarks/stirred_tank_profile.py --dim 3 --steps 40 [--openmp]
    python benchmarks/stirred_tank_profile.py --checkpoint \\
        outputs/stirred_tank_study/paddle_rho_2500_v3 --steps 100

``--dim 3`` profiles ``examples/stirred_tank_3d.py`` (its impeller, at its
default tip speed unless ``--speed`` is given) instead.
"""

import argparse
import cProfile
import csv
import json
import os
import pstats
import shutil
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from sph_dem.app import load_example  # noqa: E402


# Python-side functions of sph_dem, by what they do.
PYTHON_PARTS = {
    'body contact (DEM)': ('body_contact.py', None),
    'implicit dummy acceleration': ('rigid_body.py',
                                    'solve_implicit_dummy_pressure'),
    'place members': ('rigid_body.py', 'place_members'),
    'watchdog': ('validation.py', 'check'),
}

GROUP_LABELS = (('ContinuityEquation', 'fluid continuity'),
                ('AdamiWallState', 'ghost state (walls, bodies)'),
                ('PressureGradient', 'fluid momentum'),
                ('FluidForceOnBody', 'fluid force on bodies'),
                ('LinearEOS', 'equation of state'))


def group_labels(equations):
    """PySPH group name -> the label of the first class of
    ``GROUP_LABELS`` that the group holds."""
    stages = getattr(equations, 'groups', [equations])
    labels = {}
    for stage in stages:
        for group in stage:
            names = {type(e).__name__ for e in group.equations}
            labels[group.name] = next(
                (label for cls, label in GROUP_LABELS if cls in names),
                ', '.join(sorted(names)))
    return labels


def compiled_times(output_dir, labels):
    times = {}
    with open(os.path.join(output_dir, 'profile_info.csv')) as f:
        for row in csv.DictReader(f):
            name = row['function']
            if row['level'] == '1' and name.startswith('AccelerationEval.'):
                group = name.split('.', 1)[1]
                if group in labels:
                    times[labels[group]] = times.get(labels[group], 0.0) + \
                        float(row['time'])
            elif name == 'nnps.update':
                times['neighbour search'] = float(row['time'])
            elif name == 'Solver.dump_output':
                times['output'] = float(row['time'])
    return times


def python_times(stats):
    times = dict.fromkeys(PYTHON_PARTS, 0.0)
    for (fname, _, func), (_, _, _, cumtime, _) in stats.stats.items():
        for part, (module, name) in PYTHON_PARTS.items():
            if fname.endswith(os.sep + module) and \
                    (func == name or (name is None and func == 'forces')):
                times[part] += cumtime
    return times


def resumed_application(run_dir, out, openmp):
    """The application of the run in ``run_dir``, set to resume a copy of
    its checkpoint in ``out``, and its command line."""
    info_files = [f for f in os.listdir(run_dir) if f.endswith('.info')]
    checkpoint = os.path.join(run_dir, 'checkpoint.pkl')
    if len(info_files) != 1 or not os.path.exists(checkpoint):
        raise SystemExit('--checkpoint: %s needs one .info file and '
                         'checkpoint.pkl (a run of a stirred-tank example).'
                         % run_dir)
    with open(os.path.join(run_dir, info_files[0])) as f:
        info = json.load(f)
    shutil.copy(checkpoint, out)
    argv, skip = [], False
    for a in info['args']:
        if skip or a in ('-d', '--directory'):
            skip = not skip
            continue
        if not a.startswith('--resume'):
            argv.append(a)
    argv += ['-d', out, '--resume'] + (['--openmp'] if openmp else [])
    cls = {'stirred_tank_mixing': 'StirredTankMixing',
           'stirred_tank_3d': 'StirredTank3D'}[info['fname']]
    return (getattr(load_example(info['fname']), cls)(fname=info['fname']),
            argv)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--steps', type=int, default=300)
    parser.add_argument('--stirrer', default='paddle',
                        help='2D only: paddle or impeller.')
    parser.add_argument('--speed', type=float, default=None,
                        help='Stirrer speed [m/s]; default 3 in 2D, the '
                        "example's own in 3D.")
    parser.add_argument('--dim', type=int, choices=(2, 3), default=2)
    parser.add_argument('--openmp', action='store_true',
                        help="PySPH's --openmp (threads: OMP_NUM_THREADS).")
    parser.add_argument('--checkpoint', metavar='DIR', default=None,
                        help='Profile the steps after the checkpoint of the '
                        'run in DIR (its own options; --stirrer, --speed and '
                        '--dim are then ignored).')
    args = parser.parse_args()
    out = tempfile.mkdtemp(prefix='stirred_profile_')
    argv = ['-d', out, '--n-frames', '1'] + (['--openmp'] if args.openmp
                                             else [])
    if args.checkpoint:
        app, argv = resumed_application(args.checkpoint, out, args.openmp)
    elif args.dim == 2:
        app = load_example('stirred_tank_mixing').StirredTankMixing()
        argv += ['--stirrer', args.stirrer, '--speed',
                 str(3.0 if args.speed is None else args.speed)]
    else:
        app = load_example('stirred_tank_3d').StirredTank3D()
        args.stirrer = 'impeller'
        if args.speed is not None:
            argv += ['--speed', str(args.speed)]
    app.setup(argv)
    dt = app.solver.dt
    t0, count0 = app.solver.t, app.solver.count
    app.solver.tf = t0 + args.steps * dt
    app.start_records()
    labels = group_labels(app.equations)
    profile = cProfile.Profile()
    start = time.perf_counter()
    profile.runcall(app.solve)
    wall = time.perf_counter() - start
    steps = app.solver.count - count0
    parts = compiled_times(out, labels)
    parts.update(python_times(pstats.Stats(profile)))
    parts['rest'] = wall - sum(parts.values())
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    print('stirred tank (%s, %g m/s, D/dx = %g): %d particles, dt = %.3e s, '
          '%d steps from t = %g s in %.1f s (%.1f ms a step)' % (
              args.checkpoint or '%dD, %s' % (args.dim, args.stirrer),
              app.options.speed, app.options.d_dx, n, dt, steps, t0, wall,
              1e3 * wall / steps))
    print('projected wall time per simulated second: %.0f s'
          % (wall / steps / dt))
    for part, t in sorted(parts.items(), key=lambda kv: -kv[1]):
        print('  %-30s %6.1f %%  %7.2f ms a step' % (part, 100 * t / wall,
                                                     1e3 * t / steps))


if __name__ == '__main__':
    main()
