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
  implicit dummy-particle acceleration, placing the members, the body
  kick) and the checks after each step (watchdog, records);
- output and the rest.

Also prints the projected wall time per simulated second, from the step
size. The first steps (the paddle starts at 1 s) are representative: the
particle count and the step do not change during a run.

    python benchmarks/stirred_tank_profile.py [--steps 300] [--stirrer
        impeller] [--speed 3]
    python benchmarks/stirred_tank_profile.py --dim 3 --steps 40 [--openmp]

``--dim 3`` profiles ``examples/stirred_tank_3d.py`` (its impeller, at its
default tip speed unless ``--speed`` is given) instead.
"""

import argparse
import cProfile
import csv
import os
import pstats
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from examples_loader import load_example  # noqa: E402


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
    """PySPH group name -> label from the first equation class it holds."""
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
    args = parser.parse_args()
    out = tempfile.mkdtemp(prefix='stirred_profile_')
    argv = ['-d', out, '--n-frames', '1'] + (['--openmp'] if args.openmp
                                             else [])
    if args.dim == 2:
        app = load_example('stirred_tank_mixing.py').StirredTankMixing()
        argv += ['--stirrer', args.stirrer, '--speed',
                 str(3.0 if args.speed is None else args.speed)]
    else:
        app = load_example('stirred_tank_3d.py').StirredTank3D()
        args.stirrer = 'impeller'
        if args.speed is not None:
            argv += ['--speed', str(args.speed)]
    app.setup(argv)
    dt = app.solver.dt
    app.solver.tf = args.steps * dt
    app.start_records()
    labels = group_labels(app.equations)
    profile = cProfile.Profile()
    start = time.perf_counter()
    profile.runcall(app.solve)
    wall = time.perf_counter() - start
    steps = app.solver.count
    parts = compiled_times(out, labels)
    parts.update(python_times(pstats.Stats(profile)))
    parts['rest'] = wall - sum(parts.values())
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    print('stirred tank (%dD, %s, %g m/s, D/dx = %g): %d particles, '
          'dt = %.3e s, %d steps in %.1f s (%.1f ms a step)' % (
              args.dim, args.stirrer, app.options.speed, app.options.d_dx,
              n, dt, steps, wall,
              1e3 * wall / steps))
    print('projected wall time per simulated second: %.0f s'
          % (wall / steps / dt))
    for part, t in sorted(parts.items(), key=lambda kv: -kv[1]):
        print('  %-30s %6.1f %%  %7.2f ms a step' % (part, 100 * t / wall,
                                                     1e3 * t / steps))


if __name__ == '__main__':
    main()
