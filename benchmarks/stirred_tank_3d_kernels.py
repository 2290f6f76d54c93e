"""The 3D stirred tank with its Wendland C2 kernel against the quintic
spline, in the same script.

Sets up ``examples/stirred_tank_3d.py`` (D/dx = 4) with each kernel and
runs it for ``--steps`` steps from the start. The quintic spline at
h = 1.2 dx (the kernel of the 2D examples, with the safeguard's range
0.625 h = 0.75 dx) is the baseline; the example's default is Wendland C2 at
h = 1.3 dx (range 0.75 / 1.3 h = 0.75 dx). The kernels differ in support
(3.6 dx against 2.6 dx: about 195 against 85 neighbours a fluid particle),
in the wall layers that cover it (4 against 3) and in the time step, which
is h-limited (CFL). Prints, for each, the particles, the step, the wall time
a step and per simulated second, and the ratio of the latter to the
baseline's. ``--repeat`` alternates the two that many times (the machine's
load changes the times; the best of each is compared).

    python benchmarks/stirred_tank_3d_kernels.py [--steps 30] [--repeat 1]
        [--openmp]
"""

import argparse
import os
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from examples_loader import load_example  # noqa: E402

KERNELS = (('quintic spline, h = 1.2 dx',
            ['--kernel', 'QuinticSpline', '--hdx', '1.2',
             '--repulsion', '0.625']),
           ('Wendland C2, h = 1.3 dx (default)', []))


def time_steps(module, argv, steps):
    """Particles, dt and wall time of ``steps`` steps of a new scene."""
    app = module.StirredTank3D()
    app.setup(['-q', '-d', tempfile.mkdtemp(prefix='tank3d_kernel_'),
               '--n-frames', '1'] + argv)
    dt = app.solver.dt
    app.solver.tf = steps * dt
    app.start_records()
    start = time.perf_counter()
    app.solve()
    wall = time.perf_counter() - start
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    return n, dt, wall / app.solver.count


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--steps', type=int, default=30)
    parser.add_argument('--repeat', type=int, default=1)
    parser.add_argument('--openmp', action='store_true',
                        help="PySPH's --openmp (threads: OMP_NUM_THREADS).")
    args = parser.parse_args()
    module = load_example('stirred_tank_3d.py')
    extra = ['--openmp'] if args.openmp else []
    best = {}
    for _ in range(args.repeat):
        for label, argv in KERNELS:
            n, dt, per_step = time_steps(module, argv + extra, args.steps)
            if label not in best or per_step < best[label][2]:
                best[label] = (n, dt, per_step)
    base = best[KERNELS[0][0]]
    for label, _ in KERNELS:
        n, dt, per_step = best[label]
        print('%-36s %6d particles, dt %.3e s, %6.0f ms a step, %6.0f s '
              'per simulated s, %.2fx the quintic spline' % (
                  label, n, dt, 1e3 * per_step, per_step / dt,
                  (base[2] / base[1]) / (per_step / dt)))


if __name__ == '__main__':
    main()
