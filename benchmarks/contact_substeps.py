"""Contact sub-steps against a single-rate run, in the stirred tank.

The disks' DEM contact (E = 1e9 Pa) needs a shorter step than the fluid.
``examples/stirred_tank_mixing.py`` integrates the contacts in sub-steps
of each fluid step (r-RESPA, :meth:`sph_dem.rigid_body.RigidBodies.drift`);
``--single-rate`` instead steps the whole scene at the contact step. Both
runs start from the same state and cover the same time, while the 54 disks
enter the water and their blocks press on each other (the paddle starts
at 1 s; ``--tf`` beyond that includes it). Prints the wall time of each,
the speed-up, and how far the disks' final positions and velocities differ
(relative to D and to the largest disk speed).

    python benchmarks/contact_substeps.py [--tf 0.4] [--speed 3]
"""

import argparse
import os
import tempfile
import time

import numpy as np

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from sph_dem.app import load_example  # noqa: E402


def run(module, tf, speed, single_rate):
    app = module.StirredTankMixing()
    argv = ['-d', tempfile.mkdtemp(prefix='substeps_'), '--tf', str(tf),
            '--speed', str(speed), '--n-frames', '1']
    app.setup(argv + (['--single-rate'] if single_rate else []))
    app.start_records()
    dt = app.solver.dt          # the last step is cut to end at tf
    start = time.perf_counter()
    app.solve()
    wall = time.perf_counter() - start
    b = app.bodies
    return dict(wall=wall, steps=app.solver.count, dt=dt,
                substeps=b.substeps, x=b.x.copy(), v=b.v.copy(),
                overlap=b.contact.largest_overlap)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--tf', type=float, default=0.4)
    parser.add_argument('--speed', type=float, default=3.0)
    args = parser.parse_args()
    module = load_example('stirred_tank_mixing')
    sub = run(module, args.tf, args.speed, single_rate=False)
    single = run(module, args.tf, args.speed, single_rate=True)
    D = module.D
    dx = np.linalg.norm(sub['x'] - single['x'], axis=1)
    dv = np.linalg.norm(sub['v'] - single['v'], axis=1)
    vmax = np.linalg.norm(single['v'], axis=1).max()
    for name, r in (('sub-stepped', sub), ('single-rate', single)):
        print('%-12s dt %.3e s, %d contact sub-step(s), %d steps, %.1f s, '
              'largest overlap beyond the gap %.2g R'
              % (name, r['dt'], r['substeps'], r['steps'], r['wall'],
                 r['overlap']))
    print('speed-up of the sub-stepped run: %.2fx' % (single['wall'] /
                                                      sub['wall']))
    print('disk positions at t = %g s differ by at most %.2g D (mean %.2g '
          'D); velocities by at most %.2g of the largest speed (%.2f m/s)'
          % (args.tf, dx.max() / D, dx.mean() / D, dv.max() / vmax, vmax))


if __name__ == '__main__':
    main()
