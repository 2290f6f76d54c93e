"""Coupled throughput: cylinder water entry against the same tank without
the cylinder.

``examples/cylinder_water_entry.py`` at D/dx = 20 and 50 is advanced a
fixed number of steps from the moment the cylinder touches the water, once
with the cylinder (dummy particles, fluid force on the body, rigid-body
step) and once as fluid and walls only, with the same particles, kernel and
time step. Prints particle-steps per second (all particles, dummy ones
included) and the ratio coupled / fluid-only. Setup and compilation are
excluded (PySPH caches kernels).

    python benchmarks/coupled_throughput.py [--steps 300] [--openmp]
"""

import argparse
import os
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from sph_dem.app import load_example  # noqa: E402

from sph_dem.scheme import SPHDEMScheme  # noqa: E402


ENTRY = load_example('cylinder_water_entry')


class FluidOnly(ENTRY.CylinderWaterEntry):
    """The entry tank with no cylinder: fluid and walls only."""

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rho0=ENTRY.RHO0, c0=1.0, h0=1.0, nu=ENTRY.NU,
                            alpha=0.0)

    def create_particles(self):
        self.watchdog = None
        return list(self.create_tank())


def throughput(cls, d_dx, steps, openmp):
    app = cls()
    app.setup(['-q', '--disable-output', '--max-steps', str(steps),
               '--d-dx', str(d_dx), '-d', tempfile.mkdtemp(prefix='bench_'),
               '--openmp' if openmp else '--no-openmp'])
    app.start_records()
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    start = time.perf_counter()
    app.solver.solve(show_progress=False)
    elapsed = time.perf_counter() - start
    assert app.solver.count == steps
    return n, n * steps / elapsed, elapsed, app.solver.dt


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--steps', type=int, default=300)
    parser.add_argument('--openmp', action='store_true')
    args = parser.parse_args()
    print('%-6s %-11s %9s %12s %9s %11s' % ('D/dx', 'scene', 'particles',
                                            'p-steps/s', 'time [s]', 'dt [s]'))
    for d_dx in (20, 50):
        rates = {}
        for name, cls in (('coupled', ENTRY.CylinderWaterEntry),
                          ('fluid-only', FluidOnly)):
            n, rate, elapsed, dt = throughput(cls, d_dx, args.steps,
                                              args.openmp)
            rates[name] = rate
            print('%-6d %-11s %9d %12.4g %9.2f %11.4e' % (d_dx, name, n,
                                                          rate, elapsed, dt))
        print('D/dx = %d: coupled / fluid-only = %.2fx'
              % (d_dx, rates['coupled'] / rates['fluid-only']))


if __name__ == '__main__':
    main()
