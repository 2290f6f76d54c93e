"""A brick spinning freely near its intermediate axis (the tennis-racket or
Dzhanibekov effect), and, with ``--gravity``, thrown under gravity.

A 0.3 x 0.2 x 0.1 m brick sampled by particles (inertia from the sample)
starts spinning at 2 pi rad/s about its intermediate (y) axis with a small
perturbation, so it flips over and over. Torque-free, the angular momentum
must be conserved to round-off and the kinetic energy closely; the rotation
matrix must stay orthonormal. With gravity, the centre of mass must follow
x0 + v0 t + g t^2 / 2.

    python examples/rigid_body_free_rotation.py [--rotations 100] [--gravity]
"""

import os

import numpy as np

from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import block, particle_array
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import Watchdog, require_positive

SIZE, DX, RHO = (0.3, 0.2, 0.1), 0.025, 1000.0
SPIN = 2 * np.pi
V0, G = np.array([1.0, 2.0, 0.5]), -9.81


class FreeRotation(SPHDEMApplication):
    case = 'rigid_body_free_rotation'

    def add_user_options(self, group):
        group.add_argument('--rotations', type=float, default=100.0,
                           help='Run time in rotation periods.')
        group.add_argument('--gravity', action='store_true', default=False,
                           help='Throw the brick under gravity instead.')

    def consume_user_options(self):
        require_positive('--rotations', self.options.rotations)
        if self.options.gravity:
            self.scheme.configure(gravity=(0.0, G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, rigid_bodies=['brick'],
                            kernel='CubicSpline')

    def configure_scheme(self):
        self.scheme.configure_solver(
            tf=self.options.rotations * 2 * np.pi / SPIN, pfreq=10**9)

    def create_particles(self):
        lo = -0.5 * np.array(SIZE)
        brick = particle_array('brick', block(DX, lo, -lo), DX, RHO, 1.0,
                               body_id=np.zeros(int(np.prod(
                                   np.rint(np.array(SIZE) / DX))), int))
        self.scheme.setup_properties([brick])
        omega = [[0.01 * SPIN, SPIN, 0.01 * SPIN]]
        if self.options.gravity:
            brick.u[:], brick.v[:], brick.w[:] = V0
        self.bodies = self.scheme.make_rigid_bodies(brick, omega=omega)
        self.watchdog = Watchdog({})
        self.history = {'t': [], 'L': [], 'ke': [], 'orthonormality': [],
                        'x': []}
        self._record(0.0)
        return [brick, self.bodies.array]

    def _record(self, t):
        b, h = self.bodies, self.history
        h['t'].append(t)
        h['L'].append(b.L[0].copy())
        h['ke'].append(b.kinetic_energy()[0])
        h['orthonormality'].append(np.abs(b.R[0] @ b.R[0].T -
                                          np.eye(3)).max())
        h['x'].append(b.x[0].copy())

    def post_step(self, solver):
        super().post_step(solver)
        if solver.count % 50 == 0:
            self._record(self.state_time(solver))

    def post_process(self, info_fname):
        path = os.path.join(self.output_dir, 'history.npz')
        if getattr(self, 'history', None):
            self._record(self.solver.t)
            np.savez(path, **{k: np.asarray(v)
                              for k, v in self.history.items()})
        self.read_info(info_fname)
        h = dict(np.load(path))
        L0 = h['L'][0]
        errors = {'angular_momentum_rel': float(
                      np.max(np.linalg.norm(h['L'] - L0, axis=1)) /
                      np.linalg.norm(L0)),
                  'kinetic_energy_rel': float(
                      np.max(np.abs(h['ke'] / h['ke'][0] - 1.0))),
                  'orthonormality': float(h['orthonormality'].max())}
        if self.options.gravity:
            t = h['t']
            exact = h['x'][0] + np.outer(t, V0) + 0.5 * np.outer(
                t ** 2, [0.0, G, 0.0])
            errors = {'trajectory_rel': float(
                np.max(np.linalg.norm(h['x'] - exact, axis=1)) /
                np.max(np.linalg.norm(exact - h['x'][0], axis=1)))}
        curves = {'history': {'t': h['t'], 'Lx': h['L'][:, 0],
                              'Ly': h['L'][:, 1], 'Lz': h['L'][:, 2],
                              'kinetic_energy': h['ke'],
                              'x_cm': h['x'][:, 0], 'y_cm': h['x'][:, 1]}}
        out = self.save_results(errors, curves)
        print('Free rotation:', {k: '%.3g' % v for k, v in errors.items()})
        return out


if __name__ == '__main__':
    app = FreeRotation()
    app.run()
