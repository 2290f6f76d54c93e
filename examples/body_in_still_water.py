"""A rigid body in water at rest: buoyancy, and nothing else (2D).

A square (or disk) of side (diameter) D and density ratio rho_b / rho_f
is released at rest, centred at mid-depth in a tank of still water that
starts from the hydrostatic density. The body is held still for the first
``--settle`` seconds while the start-up pressure waves of the tank die
down, then released (released at once, the neutral body picks up about
1.5e-3 m/s from them and drifts by 0.016 D in 1 s; after 0.3 s of
settling 0.012 D, after 1 s 0.009 D, at D/dx = 8). Artificial viscosity
alpha = 0.1 damps those waves. Checked: the fluid force on the
body against Archimedes, rho_f g V, over the second half of the run; a
neutrally buoyant body must stay put (drift of its centre after release,
/ D) and, being symmetric and torque-free, must not start turning (largest
angle).

    python examples/body_in_still_water.py                  # neutral square
    python examples/body_in_still_water.py --ratio 0.5 --shape disk
"""

import numpy as np

from sph_dem.analysis import BodyHistory
from sph_dem.analytic import hydrostatic_pressure
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import (block, box_walls, disk_mass_properties,
                              particle_array, solid_body)
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import (Watchdog, require_choice,
                                require_non_negative, require_positive)
from sph_dem.walls import wall_layers

RHO0, G = 1000.0, 9.81
WIDTH = DEPTH = 0.5
SIDE = 0.1


class BodyInStillWater(SPHDEMApplication):
    case = 'body_in_still_water'

    def add_user_options(self, group):
        group.add_argument('--dx', type=float, default=0.0125,
                           help='Particle spacing [m] (D/dx = 8 default).')
        group.add_argument('--ratio', type=float, default=1.0,
                           help='Body to fluid density ratio.')
        group.add_argument('--shape', default='square',
                           help='square or disk.')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--settle', type=float, default=1.0,
                           help='Time the body is held still [s].')

    def consume_user_options(self):
        o = self.options
        require_positive('--dx', o.dx, 'Use e.g. --dx 0.0125.')
        require_positive('--ratio', o.ratio)
        require_choice('--shape', o.shape, ('square', 'disk'))
        require_non_negative('--settle', o.settle)
        self.scheme.configure(c0=10.0 * np.sqrt(2 * G * DEPTH),
                              h0=o.hdx * o.dx, gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['body'], rho0=RHO0, c0=1.0,
                            h0=1.0, nu=1e-6, alpha=0.1)

    def configure_scheme(self):
        o = self.options
        self.scheme.configure_solver(tf=o.final_time or o.settle + 1.0,
                                     pfreq=10**9)

    def inside(self, x, y):
        cx = cy = 0.5 * DEPTH
        if self.options.shape == 'square':
            return (np.abs(x - cx) < 0.5 * SIDE) & (np.abs(y - cy) < 0.5 * SIDE)
        return (x - cx) ** 2 + (y - cy) ** 2 < (0.5 * SIDE) ** 2

    def create_particles(self):
        o = self.options
        dx, layers = o.dx, wall_layers(self.scheme.get_kernel(), o.hdx)
        fluid_xy = block(dx, (0.0, 0.0), (WIDTH, DEPTH))
        wet = ~self.inside(*fluid_xy)
        fluid_xy = [c[wet] for c in fluid_xy]
        K = RHO0 * self.scheme.c0 ** 2
        rho = RHO0 * (1 + hydrostatic_pressure(fluid_xy[1], RHO0, G, DEPTH) /
                      K)
        fluid = particle_array('fluid', fluid_xy, dx, rho, o.hdx)
        wall = particle_array('wall', box_walls(
            dx, (0.0, 0.0), (WIDTH, 1.2 * DEPTH), layers, ('-x', '+x', '-y')),
            dx, RHO0, o.hdx)
        lo, hi = 0.5 * (DEPTH - SIDE), 0.5 * (DEPTH + SIDE)
        body_xy, mass = solid_body(self.inside, (lo, lo), (hi, hi), dx,
                                   layers, o.ratio * RHO0, origin=(0.0, 0.0))
        if o.shape == 'disk':
            mass = disk_mass_properties(mass.centre, 0.5 * SIDE,
                                        o.ratio * RHO0, 2)
        body = particle_array('body', body_xy, dx, RHO0, o.hdx,
                              body_id=np.zeros(body_xy[0].size, int))
        self.scheme.setup_properties([fluid, wall, body])
        fluid.p[:] = K * (fluid.rho / RHO0 - 1.0)
        self.bodies = self.scheme.make_rigid_bodies(body,
                                                    mass_properties=[mass])
        self.bodies.prescribe(0, lambda t: (
            (0, 0, 0), (0, 0, 0)) if t < o.settle else None)
        self.recorded_bodies = self.bodies
        self.watchdog = Watchdog({'fluid': ((0.0, 0.0), (WIDTH, DEPTH * 2))})
        return [fluid, wall, body, self.bodies.array]

    def volume(self):
        return SIDE ** 2 if self.options.shape == 'square' else \
            np.pi * SIDE ** 2 / 4

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        t = h['t']
        late = t >= 0.5 * t[-1]
        buoyancy = RHO0 * G * self.volume()
        fy = h['F_members'][:, 0, 1]
        free = t >= self.options.settle
        x = h['x'][:, 0, :2]
        angle = np.concatenate([[0.0], np.cumsum(
            0.5 * (h['omega'][1:, 0, 2] + h['omega'][:-1, 0, 2]) *
            np.diff(t))])
        errors = {
            'buoyancy_rel': abs(np.mean(fy[late]) / buoyancy - 1.0),
            'drift_over_D': float(np.max(np.linalg.norm(
                x[free] - x[free][0], axis=1)) / SIDE),
            'max_angle_rad': float(np.max(np.abs(angle))),
        }
        curves = {'history': {'t': t, 'fluid_force_y': fy,
                              'buoyancy': np.full(t.size, buoyancy),
                              'x_cm': x[:, 0], 'y_cm': x[:, 1],
                              'angle': angle}}
        out = self.save_results(errors, curves)
        print('Body in still water:', {k: '%.3g' % v
                                       for k, v in errors.items()})
        return out


if __name__ == '__main__':
    app = BodyInStillWater()
    app.run()
