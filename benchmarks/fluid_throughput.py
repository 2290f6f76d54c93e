"""Fluid throughput: our scheme against PySPH's Adami-wall scheme.

A 2D tank of water at rest (about 20,000 fluid particles) is advanced a
fixed number of steps, with the same particles, kernel, smoothing length and
time step, by

- ``SPHDEMScheme`` (kick-drift-kick: one neighbour update and two
  evaluations a step, continuity then forces);
- PySPH's ``AdamiHuAdamsScheme`` (predictor-corrector: two neighbour
  updates and two full evaluations a step), with gamma = 1 so that its
  equation of state is our linear one;

serially and with OpenMP, each with and without PySPH's neighbour cache
(``--cache-nnps``; sph_dem's examples turn it on by default). Prints
particle-steps per second and the ratio ours / PySPH's for each. Compilation
is excluded (PySPH caches it).

    python benchmarks/fluid_throughput.py [--steps 500] [--dx 0.01]
"""

import argparse
import os
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

import numpy as np  # noqa: E402
from pysph.base.kernels import QuinticSpline  # noqa: E402
from pysph.solver.application import Application  # noqa: E402
from pysph.sph.scheme import AdamiHuAdamsScheme  # noqa: E402

from sph_dem.geometry import still_water_tank  # noqa: E402
from sph_dem.scheme import SPHDEMScheme  # noqa: E402
from sph_dem.walls import wall_layers  # noqa: E402

RHO0, G, HDX = 1000.0, 9.81, 1.2


class Tank(Application):
    def __init__(self, which, dx, width=2.0, height=1.0):
        self.which, self.dx = which, dx
        self.width, self.height = width, height
        self.c0 = 10.0 * np.sqrt(2 * G * height)
        super().__init__(output_dir=tempfile.mkdtemp(prefix='bench_'))

    def create_scheme(self):
        h0 = HDX * self.dx
        if self.which == 'sph_dem':
            return SPHDEMScheme(fluids=['fluid'], walls=['wall'], dim=2,
                                rho0=RHO0,
                                c0=self.c0, h0=h0, nu=1e-6, alpha=0.1,
                                delta=0.1, gravity=(0.0, -G, 0.0))
        return AdamiHuAdamsScheme(['fluid'], ['wall'], dim=2, rho0=RHO0,
                                  c0=self.c0, nu=1e-6, h0=h0, gy=-G,
                                  gamma=1.0, alpha=0.1)

    def configure_scheme(self):
        dt = 0.25 * HDX * self.dx / (1.1 * self.c0)
        self.scheme.configure_solver(kernel=QuinticSpline(dim=2), dt=dt,
                                     tf=1e9, pfreq=10**9)

    def create_particles(self):
        layers = wall_layers(QuinticSpline(dim=2), HDX)
        fluid, wall = still_water_tank(self.dx, self.width, self.height,
                                       1.2 * self.height, HDX, layers, RHO0,
                                       self.c0, G)
        self.scheme.setup_properties([fluid, wall])
        return [fluid, wall]


def throughput(which, dx, steps, openmp, cache):
    """Particle-steps per second of ``steps`` steps (setup excluded)."""
    app = Tank(which, dx)
    app.setup(['-q', '--disable-output', '--max-steps', str(steps),
               '--openmp' if openmp else '--no-openmp'] +
              (['--cache-nnps'] if cache else []))
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    start = time.perf_counter()
    app.solver.solve(show_progress=False)
    elapsed = time.perf_counter() - start
    assert app.solver.count == steps
    return n, n * steps / elapsed, elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--steps', type=int, default=500)
    parser.add_argument('--dx', type=float, default=0.01)
    args = parser.parse_args()
    print('%-13s %-8s %9s %12s %9s' % ('mode', 'scheme', 'particles',
                                       'p-steps/s', 'time [s]'))
    for openmp in (False, True):
        for cache in (False, True):
            mode = ('openmp' if openmp else 'serial') + \
                ('+cache' if cache else '')
            rates = {}
            for which in ('sph_dem', 'pysph'):
                n, rate, elapsed = throughput(which, args.dx, args.steps,
                                              openmp, cache)
                rates[which] = rate
                print('%-13s %-8s %9d %12.4g %9.2f' % (mode, which, n, rate,
                                                       elapsed))
            print('%-13s ratio sph_dem / PySPH AdamiHuAdamsScheme = %.2fx'
                  % (mode, rates['sph_dem'] / rates['pysph']))


if __name__ == '__main__':
    main()
