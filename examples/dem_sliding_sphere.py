"""A sphere (disk in 2D) launched sliding on a plane floor starts rolling.

Two balls are launched in opposite directions, so that both signs of the
friction torque are exercised (and because PySPH's neighbour search bins a
unit box around a lone particle, which is slow and was seen to corrupt memory
in 2D).

Friction decelerates the centre and spins the sphere up forwards until it
rolls without slip. Rigid-body theory: v = v0 - mu g t and
omega = -(mu m g R / I) t until rolling, then v = 5/7 v0 for a solid sphere
(I = 2/5 m R^2), 2/3 v0 for a disk (I = 1/2 m R^2). This pins the sign of
the friction torque: the contact point lies at -R n from the centre.

    python examples/dem_sliding_sphere.py [--dim 2] [--mu 0.3] [--v0 1]
"""

import numpy as np

from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import ball_volume, sphere_array
from sph_dem.materials import Material, effective_modulus
from sph_dem.scheme import ContactModel, PlaneWall, SPHDEMScheme
from sph_dem.validation import Watchdog, require_choice, require_positive

R, G = 0.01, 9.81
BALL = Material(E=1e9, nu=0.3, rho=2500.0)
FLOOR = Material(E=1e9, nu=0.3)


def rolling_theory(t, v0, mu, dim):
    """Centre speed and spin of the rigid sphere/disk; rolling speed."""
    shape = 0.4 if dim == 3 else 0.5
    spin_rate = mu * G / (shape * R)
    t_roll = v0 / (mu * G + spin_rate * R)
    ts = np.minimum(t, t_roll)
    return v0 - mu * G * ts, -spin_rate * ts, v0 - mu * G * t_roll, t_roll


class SlidingSphere(SPHDEMApplication):
    case = 'dem_sliding_sphere'

    def add_user_options(self, group):
        group.add_argument('--dim', type=int, default=3, help='2 or 3.')
        group.add_argument('--mu', type=float, default=0.3,
                           help='Friction coefficient with the floor.')
        group.add_argument('--v0', type=float, default=1.0,
                           help='Initial sliding speed [m/s].')

    def consume_user_options(self):
        o = self.options
        require_choice('--dim', o.dim, (2, 3))
        require_positive('--mu', o.mu)
        require_positive('--v0', o.v0)
        self.scheme.configure(dim=o.dim, gravity=(0.0, -G, 0.0),
                              contact=ContactModel(
            wall_restitution=0.5, wall_friction=o.mu, wall_material=FLOOR,
            v_max=o.v0, planes=(PlaneWall((0, 0, 0), (0, 1, 0)),)))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, spheres=['ball'], contact=ContactModel(),
                            kernel='CubicSpline')

    def configure_scheme(self):
        o = self.options
        t_roll = rolling_theory(0.0, o.v0, o.mu, o.dim)[3]
        self.scheme.configure_solver(tf=2.5 * t_roll, pfreq=10**9)

    def create_particles(self):
        o = self.options
        m = BALL.rho * ball_volume(R, o.dim)
        e_star = effective_modulus(BALL, FLOOR)
        resting = (m * G / (4 / 3 * e_star * np.sqrt(R))) ** (2 / 3)
        centre = [np.array([0.0, -0.5]), np.full(2, R - resting)]
        centre += [np.zeros(2)] * (o.dim - 2)
        pa = sphere_array('ball', centre, R, BALL, o.dim,
                          u=np.array([o.v0, -o.v0]))
        self.scheme.setup_properties([pa])
        self.history = {'t': [], 'u': [], 'wz': [], 'u_mirror': [],
                        'wz_mirror': []}
        self.watchdog = Watchdog({'ball': ([-1.0] * o.dim, [1.0] * o.dim)})
        return [pa]

    def post_step(self, solver):
        super().post_step(solver)
        pa = self.particles[0]
        self.history['t'].append(self.state_time(solver))
        self.history['u'].append(pa.u[0])
        self.history['wz'].append(pa.wz[0])
        self.history['u_mirror'].append(pa.u[1])
        self.history['wz_mirror'].append(pa.wz[1])

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = self.step_history()
        o = self.options
        v_th, w_th, v_roll, _ = rolling_theory(h['t'], o.v0, o.mu, o.dim)
        errors = {
            'final_speed_rel': abs(h['u'][-1] / v_roll - 1),
            'rolling_mismatch_rel': abs(h['u'][-1] + h['wz'][-1] * R) / o.v0,
            'speed_linf_rel': float(np.max(np.abs(h['u'] - v_th)) / o.v0),
            'spin_linf_rel': float(np.max(np.abs(h['wz'] - w_th)) * R /
                                   o.v0),
            'mirror_asymmetry_rel': float(max(
                np.max(np.abs(h['u'] + h['u_mirror'])),
                np.max(np.abs(h['wz'] + h['wz_mirror'])) * R) / o.v0)}
        curves = {'speed_vs_time': {'t': h['t'], 'u_dem': h['u'],
                                    'u_theory': v_th},
                  'spin_vs_time': {'t': h['t'], 'wz_dem': h['wz'],
                                   'wz_theory': w_th}}
        out = self.save_results(errors, curves, final_speed_over_v0=float(
            h['u'][-1] / o.v0), theory_final_speed_over_v0=v_roll / o.v0)
        self._plot(h, v_th, w_th)
        print('Sliding %dD: final v/v0 = %.4f (theory %.4f), errors %s' % (
            o.dim, h['u'][-1] / o.v0, v_roll / o.v0,
            {k: '%.2f%%' % (100 * v) for k, v in errors.items()}))
        return out

    def _plot(self, h, v_th, w_th):
        fig, ax = self.new_figure(figsize=(5, 4))
        ax.plot(h['t'], h['u'], 'r-', label='centre speed, DEM')
        ax.plot(h['t'], v_th, 'k--', label='rigid-body theory')
        ax.plot(h['t'], -h['wz'] * R, 'b-', label=r'$-\omega_z R$, DEM')
        ax.plot(h['t'], -w_th * R, 'k:')
        ax.set_xlabel('t [s]')
        ax.set_ylabel('speed [m/s]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'sliding_sphere.png')


if __name__ == '__main__':
    app = SlidingSphere()
    app.run()
