"""DEM throughput: spheres settling in a 3D box, ours against PySPH's.

1,000 and 10,000 spheres (R = 5 mm, glass, friction 0.5, restitution 0.5)
start packed on a cubic lattice (each pressing slightly on its six
neighbours) on the floor of a box of plane walls and are advanced a fixed
number of steps under gravity, with the same particles,
time step and neighbour search, by

- sph_dem: Hertz-Mindlin contact with per-pair tangential history, plane
  walls, the sphere kick-drift-kick stepper;
- PySPH: its ``RigidBodyCollision`` equation (a *linear* spring-dashpot
  with a hard-coded effective mass and a tangential spring that is never
  integrated) and its ``BodyForce``, stepped by the same kick-drift-kick
  sphere stepper (PySPH's rigid-body steppers need the per-body
  ``RigidBodyMoments`` reduction, a Python loop over bodies that is
  quadratic for one-sphere bodies). PySPH has no plane walls, so its spheres
  see no walls: it is timed on the sphere-sphere work alone.

Prints sphere-steps per second, contacts per sphere and the ratio ours /
PySPH's, and how the cost per step grows from 1k to 10k spheres.

    python benchmarks/dem_throughput.py [--steps 300]
"""

import argparse
import os
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

import numpy as np  # noqa: E402
from pysph.base.kernels import CubicSpline  # noqa: E402
from pysph.base.utils import get_particle_array_rigid_body  # noqa: E402
from pysph.solver.application import Application  # noqa: E402
from pysph.solver.solver import Solver  # noqa: E402
from pysph.sph.equation import Group  # noqa: E402
from pysph.sph.rigid_body import BodyForce, RigidBodyCollision  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

from sph_dem.geometry import sphere_array  # noqa: E402
from sph_dem.integrator import KickDriftKickIntegrator  # noqa: E402
from sph_dem.integrator import SphereStep  # noqa: E402
from sph_dem.materials import Material  # noqa: E402
from sph_dem.scheme import ContactModel, SPHDEMScheme, box_planes  # noqa

R, G = 5e-3, 9.81
GLASS = Material(E=5e10, nu=0.25, rho=2500.0)


SPACING = 1.998 * R     # a packed bed: each sphere presses on its neighbours


def lattice(n):
    """n sphere centres on a cubic lattice, 5 layers, on the floor."""
    side = int(np.ceil((n / 5) ** 0.5))
    idx = np.indices((side, 5, side)).reshape(3, -1)[:, :n]
    return (idx + 0.5) * SPACING, side * SPACING


class Settling(Application):
    def __init__(self, which, n):
        self.which, self.n = which, n
        super().__init__(output_dir=tempfile.mkdtemp(prefix='bench_'))

    def create_scheme(self):
        _, width = lattice(self.n)
        # The floor and the four sides of a box of side width.
        planes = box_planes((0, 0, 0), (width, width, width),
                            ('-x', '+x', '-y', '-z', '+z'))
        self.contact = ContactModel(
            restitution=0.5, friction=0.5, wall_restitution=0.5,
            wall_friction=0.5, wall_material=GLASS, planes=tuple(planes),
            v_max=0.5)
        return SPHDEMScheme(dim=3, spheres=['spheres'], contact=self.contact,
                            gravity=(0.0, -G, 0.0), kernel='CubicSpline')

    def create_solver(self):
        if self.which == 'sph_dem':
            return self.scheme.get_solver()
        return Solver(dim=3, integrator=KickDriftKickIntegrator(
            spheres=SphereStep()), kernel=CubicSpline(dim=3))

    def configure_scheme(self):
        self.scheme.configure_solver(tf=1e9, pfreq=10**9)

    def create_equations(self):
        if self.which == 'sph_dem':
            return self.scheme.get_equations()
        return [Group(equations=[
            BodyForce(dest='spheres', sources=None, gy=-G),
            RigidBodyCollision(dest='spheres', sources=['spheres'], kn=1e5,
                               mu=0.5, en=0.5)])]

    def create_particles(self):
        xyz, _ = lattice(self.n)
        pa = sphere_array('spheres', list(xyz), R, GLASS, 3)
        self.scheme.setup_properties([pa])
        if self.which == 'pysph':
            rigid = get_particle_array_rigid_body(
                name='spheres', x=pa.x, y=pa.y, z=pa.z, m=pa.m, h=pa.h,
                rad_s=pa.rad, body_id=np.arange(self.n))
            for prop in ('I_inv', 'wx', 'wy', 'wz', 'tx', 'ty', 'tz', 'up',
                         'vp', 'wp', 'wxp', 'wyp', 'wzp', 'rad'):
                rigid.add_property(prop)
            rigid.I_inv[:] = pa.I_inv
            rigid.total_mass[:] = pa.m
            return [rigid]
        return [pa]


def run(which, n, steps, dt):
    app = Settling(which, n)
    app.setup(['-q', '--disable-output', '--max-steps', str(steps),
               '--no-openmp', '--timestep', str(dt)])
    pa = app.particles[0]
    start = time.perf_counter()
    app.solver.solve(show_progress=False)
    elapsed = time.perf_counter() - start
    assert app.solver.count == steps
    xyz = np.c_[pa.x, pa.y, pa.z]
    contacts = 2 * len(cKDTree(xyz).query_pairs(2 * R)) / n  # touching
    return n * steps / elapsed, elapsed / steps, contacts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--steps', type=int, default=300)
    args = parser.parse_args()
    probe = Settling('sph_dem', 1000)
    dt = probe.scheme.dem_time_step(probe.create_particles()[0])
    print('time step %.3e s (sph_dem DEM limit), %d steps' % (dt, args.steps))
    print('%-8s %7s %14s %12s %10s' % ('scheme', 'spheres', 'sphere-steps/s',
                                       'ms / step', 'contacts'))
    per_step = {}
    for n in (1000, 10000):
        rates = {}
        for which in ('sph_dem', 'pysph'):
            rate, step_time, contacts = run(which, n, args.steps, dt)
            rates[which] = rate
            per_step[(which, n)] = step_time
            print('%-8s %7d %14.4g %12.3f %10.2f' % (which, n, rate,
                                                     1e3 * step_time,
                                                     contacts))
        print('%d spheres: ratio sph_dem / PySPH RigidBodyCollision = %.2fx'
              % (n, rates['sph_dem'] / rates['pysph']))
    for which in ('sph_dem', 'pysph'):
        print('%s: cost per step 10k / 1k spheres = %.1f (10 is linear)'
              % (which, per_step[(which, 10000)] / per_step[(which, 1000)]))


if __name__ == '__main__':
    main()
