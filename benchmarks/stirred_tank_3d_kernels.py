"""The 3D stirred tank with its Wendland C2 kernel against the quintic
spline, in the same script.

Sets up ``examples/stirred_tank_3d.py`` (D/dx = 4) with each kernel and
runs it for ``--steps`` steps from the start. The quintic spline at
h = 1.2 dx (the kernel of the 2D examples) is the baseline; the example's
default is Wendland C2 at h = 1.3 dx; the safeguard's range is 0.75 dx with
both. The kernels differ in support (3.6 dx against 2.6 dx: about 195
against 85 neighbours a fluid particle), in the wall layers that cover it
(4 against 3) and in the time step, which is h-limited (CFL). Prints, for
each, the particles, the step, the wall time a step and per simulated
second, and the ratio of the latter to the baseline's. ``--repeat``
alternates the two that many times (the machine's load changes the times;
the best of each is compared). The first steps have the impeller at rest
(it starts at 0.3 s) and few contacts; a projection to a whole run from
them assumes the step costs the same later.

    python benchmarks/stirred_tank_3d_kernels.py [--steps 30] [--repeat 1]
        [--openmp]
"""

import argparse
import os
import shutil
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from sph_dem.app import load_example  # noqa: E402

KERNELS = (('quintic spline, h = 1.2 dx',
            ['--kernel', 'QuinticSpline', '--hdx', '1.2']),
           ('Wendland C2, h = 1.3 dx (default)', []))


def time_steps(module, argv, steps):
    """Particles, dt and wall time of ``steps`` steps of a new scene."""
    out = tempfile.mkdtemp(prefix='tank3d_kernel_')
    app = module.StirredTank3D()
    app.setup(['-q', '-d', out, '--n-frames', '1'] + argv)
    dt = app.solver.dt
    app.solver.tf = steps * dt
    app.start_records()
    start = time.perf_counter()
    app.solve()
    wall = time.perf_counter() - start
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    shutil.rmtree(out, ignore_errors=True)
    return n, dt, wall / app.solver.count


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--steps', type=int, default=30)
    parser.add_argument('--repeat', type=int, default=1)
    parser.add_argument('--openmp', action='store_true',
                        help="PySPH's --openmp (threads: OMP_NUM_THREADS).")
    args = parser.parse_args()
    module = load_example('stirred_tank_3d')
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
