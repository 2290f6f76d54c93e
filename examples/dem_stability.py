"""One case of the DEM stability matrix: a binary impact with default settings.

Two spheres (radius ratio 1 or up to 10, the small one of radius R) or a
sphere and a plane wall meet head-on at a given speed, with restitution 0.5
and friction 0.5, no gravity. Young's modulus from 1e6 to 4e11 Pa, speeds
from 0.01 to 50 m/s. Checked: the run stays finite and in its box, kinetic
energy never exceeds its initial value, the measured restitution, and the
largest overlap against the elastic Hertz bound (the Hertz law itself
allows overlaps above 1 % of R for soft, fast impacts; the table says which).
``automate.py`` runs the whole matrix and writes ``docs/stability.md``.

    python examples/dem_stability.py --E 4e11 --speed 50 --radius-ratio 10
"""

import numpy as np

from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import ball_volume, sphere_array
from sph_dem.materials import (Material, effective_modulus,
                               hertz_contact_time, hertz_max_overlap)
from sph_dem.scheme import ContactModel, SPHDEMScheme, box_planes
from sph_dem.validation import Watchdog, require_choice, require_positive

R, RHO, NU = 1e-3, 2500.0, 0.25
RESTITUTION, FRICTION = 0.5, 0.5
# The wall case has two spheres flying apart, each onto its own wall: a lone
# sphere has a zero-size bounding box, for which PySPH's neighbour search
# bins a unit box (70 ms a step at R = 1 mm).
WALL_X = 5 * R


class StabilityCase(SPHDEMApplication):
    case = 'dem_stability'

    def add_user_options(self, group):
        group.add_argument('--E', type=float, default=1e9,
                           help="Young's modulus of sphere and wall [Pa].")
        group.add_argument('--speed', type=float, default=1.0,
                           help='Relative impact speed [m/s].')
        group.add_argument('--radius-ratio', type=float, default=1.0,
                           dest='radius_ratio',
                           help='Large over small radius (sphere target).')
        group.add_argument('--target', type=str, default='sphere',
                           help="'sphere' or 'wall'.")
        group.add_argument('--dim', type=int, default=3, help='2 or 3.')

    def consume_user_options(self):
        o = self.options
        require_positive('--E', o.E)
        require_positive('--speed', o.speed)
        require_positive('--radius-ratio', o.radius_ratio)
        require_choice('--target', o.target, ('sphere', 'wall'))
        require_choice('--dim', o.dim, (2, 3))
        self.material = Material(E=o.E, nu=NU, rho=RHO)
        planes = (box_planes((-WALL_X, 0), (WALL_X, 0), ('-x', '+x'))
                  if o.target == 'wall' else ())
        self.scheme.configure(dim=o.dim, contact=ContactModel(
            restitution=RESTITUTION, friction=FRICTION,
            wall_restitution=RESTITUTION, wall_friction=FRICTION,
            wall_material=self.material if planes else None, planes=planes,
            v_max=o.speed))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, spheres=['spheres'], contact=ContactModel(),
                            kernel='CubicSpline')

    def _pair(self):
        """Radii, masses, reduced mass and radius of the pair."""
        o = self.options
        if o.target == 'wall':
            m = RHO * ball_volume(R, o.dim)
            return [R, R], [m, m], m, R
        radii = [R, o.radius_ratio * R]
        m = [RHO * ball_volume(r, o.dim) for r in radii]
        return radii, m, m[0] * m[1] / sum(m), R * radii[1] / sum(radii)

    def configure_scheme(self):
        _, _, m_star, r_star = self._pair()
        E_star = effective_modulus(self.material, self.material)
        self.tc = hertz_contact_time(E_star, r_star, m_star, self.options.speed)
        self.delta_hertz = hertz_max_overlap(E_star, r_star, m_star,
                                             self.options.speed)
        self.t_hit = 0.02 * R / self.options.speed
        self.scheme.configure_solver(tf=self.t_hit + 2 * self.tc, pfreq=10**9)

    def create_particles(self):
        o = self.options
        radii = self._pair()[0]
        gap = o.speed * self.t_hit
        if o.target == 'wall':
            x = np.array([-WALL_X + R + gap, WALL_X - R - gap])
            u = np.array([-o.speed, o.speed])
        else:
            x = np.array([-radii[0] - gap / 2, radii[1] + gap / 2])
            u = np.array([o.speed, 0.0])
        centres = [x] + [np.zeros_like(x)] * (o.dim - 1)
        pa = sphere_array('spheres', centres, np.array(radii), self.material,
                          o.dim, u=u)
        self.scheme.setup_properties([pa])
        box = 10 * max(radii)
        self.watchdog = Watchdog({'spheres': ([-box] * o.dim,
                                              [box] * o.dim)})
        self.history = {'ke': [], 'overlap': []}
        self.ke0 = self._kinetic_energy(pa)
        return [pa]

    def _kinetic_energy(self, pa):
        shape = 0.4 if self.options.dim == 3 else 0.5
        spin = pa.wx ** 2 + pa.wy ** 2 + pa.wz ** 2
        return float(np.sum(0.5 * pa.m * (pa.u ** 2 + pa.v ** 2 + pa.w ** 2)
                            + 0.5 * shape * pa.m * pa.rad ** 2 * spin))

    def _overlap(self, pa):
        if self.options.target == 'wall':
            return pa.rad[0] - (pa.x[0] + WALL_X)
        return pa.rad[0] + pa.rad[1] - abs(pa.x[1] - pa.x[0])

    def post_step(self, solver):
        super().post_step(solver)
        pa = self.particles[0]
        self.history['ke'].append(self._kinetic_energy(pa))
        self.history['overlap'].append(self._overlap(pa))

    def post_process(self, info_fname):
        if getattr(self, 'history', None):
            pa = self.particles[0]
            self.history.update(rebound=(
                pa.u[0] if self.options.target == 'wall'
                else pa.u[1] - pa.u[0]), ke0=self.ke0)
        self.read_info(info_fname)
        h = self.step_history()
        o = self.options
        overlap_max = float(np.max(h['overlap']))
        restitution = float(h['rebound']) / o.speed
        summary = {
            'E': o.E, 'speed': o.speed, 'target': o.target,
            'radius_ratio': o.radius_ratio if o.target == 'sphere' else None,
            'finite': bool(np.all(np.isfinite(h['ke']))),
            'ke_gain': float(np.max(h['ke']) / float(h['ke0']) - 1.0),
            'overlap_max_over_R': overlap_max / R,
            'hertz_elastic_overlap_over_R': self.delta_hertz / R,
            'overlap_within_hertz': overlap_max <= self.delta_hertz,
            'restitution': restitution}
        errors = {'restitution_rel': abs(restitution / RESTITUTION - 1.0)}
        return self.save_results(errors, {'history': {
            'ke': h['ke'], 'overlap': h['overlap']}}, stability=summary)


def refused_at_input(E, speed, radius_ratio=1.0, target='sphere', dim=3):
    """The scheme's message if it refuses this case before running (Hertz
    overlap beyond the model's range), else None."""
    app = StabilityCase()
    args = ['--E', str(E), '--speed', str(speed), '--radius-ratio',
            str(radius_ratio), '--target', target, '--dim', str(dim)]
    app.options = app.arg_parse.parse_args(args)
    app.consume_user_options()
    try:
        app.scheme.check_overlap_range(sphere_array(
            'spheres', [np.zeros(2)] * dim, np.array(app._pair()[0]),
            app.material, dim))
    except ValueError as exc:
        return str(exc)
    return None


if __name__ == '__main__':
    app = StabilityCase()
    app.run()
