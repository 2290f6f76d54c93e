"""A circular cylinder settling in a closed channel (Glowinski et al. 2001).

Channel 2 cm x 6 cm of fluid (rho_f = 1000, nu = 1e-5) closed by walls; a
cylinder of diameter 0.25 cm and density 1250 starts at rest with its
centre at (1 cm, 4 cm) and settles to its terminal velocity (Re about 14),
reached by t = 0.3 s, before it nears the bottom at 0.75 s.

The fluid's weight is balanced exactly by its hydrostatic pressure, so it
is left out of both: the fluid has no gravity and the cylinder feels its
weight less its buoyancy, (1 - rho_f / rho_b) g. For an incompressible
fluid this is the same problem, and it lets the sound speed follow the
flow speed (10 x 0.06 m/s) instead of sqrt(g H).

Compared with the FEM velocity of Glowinski et al. (2001): the terminal
velocity (the mean over 0.3-0.5 s, against the FEM curve's mean over
0.3-0.6 s; the target is 5 %) and the RMS of the velocity over the run,
relative to the FEM terminal velocity.

    python examples/settling_cylinder.py                  # D/dx = 10, 0.5 s
    python examples/settling_cylinder.py --d-dx 16 --tf 0.7
"""

import os

import numpy as np

from sph_dem.analysis import BodyHistory, read_csv, refdata_dir, rms
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import (ball, body_members, disk_mass_properties,
                              solid_body, still_water_tank)
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import Watchdog, require_positive
from sph_dem.walls import wall_layers

RHO_F, RHO_B, NU, G = 1000.0, 1250.0, 1e-5, 9.81
WIDTH, HEIGHT, D = 0.02, 0.06, 0.0025
START = (0.01, 0.04)
U_REF = 0.06
FEM = ('settling_cylinder', 'hashemi_2012_falling_circular_cylinder_in_'
       'closed_channel_Glowinski_2001_fem_v_vel_data.csv')


def fem_velocity():
    return read_csv(os.path.join(refdata_dir(FEM[0]), FEM[1]))


class SettlingCylinder(SPHDEMApplication):
    case = 'settling_cylinder'

    def add_user_options(self, group):
        group.add_argument('--d-dx', type=float, default=10.0, dest='d_dx',
                           help='Resolution D / dx.')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')

    def consume_user_options(self):
        o = self.options
        require_positive('--d-dx', o.d_dx, 'Use e.g. 10 or 16.')
        require_positive('--hdx', o.hdx)
        self.dx = D / o.d_dx
        self.scheme.configure(h0=o.hdx * self.dx)

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['cylinder'], rho0=RHO_F,
                            c0=10 * U_REF, h0=1.0, nu=NU, u_max=U_REF)

    def configure_scheme(self):
        tf = self.options.final_time or 0.5
        self.scheme.configure_solver(tf=tf, pfreq=10**9,
                                     output_at_times=np.linspace(0, tf, 6))

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        centre = np.array(START)

        inside = ball(centre, 0.5 * D)
        # No gravity in the fluid: a closed channel of uniform density.
        fluid, wall = still_water_tank(dx, WIDTH, HEIGHT, HEIGHT, o.hdx,
                                       layers, RHO_F, self.scheme.c0, 0.0,
                                       exclude=inside, closed=True)
        body_xy, _ = solid_body(inside, centre - 0.5 * D, centre + 0.5 * D,
                                dx, layers, RHO_B, origin=(0.0, 0.0))
        cylinder = body_members('cylinder', body_xy, dx, RHO_F, o.hdx, inside)
        self.scheme.setup_properties([fluid, wall, cylinder])
        mass = disk_mass_properties(centre, 0.5 * D, RHO_B, 2)
        g_reduced = (0.0, -(1.0 - RHO_F / RHO_B) * G, 0.0)
        self.bodies = self.scheme.make_rigid_bodies(
            cylinder, mass_properties=[mass], gravity=g_reduced)
        self.recorded_bodies = self.bodies
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, HEIGHT + pad)),
            'bodies': ((0.0, 0.0), (WIDTH, HEIGHT))})
        return [fluid, wall, cylinder, self.bodies.array]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        t, v = h['t'], h['v'][:, 0, 1]
        t_fem, v_fem = fem_velocity()
        plateau = (t_fem >= 0.3) & (t_fem <= 0.6)
        v_terminal_fem = float(np.mean(v_fem[plateau]))
        late = (t >= 0.3) & (t <= 0.5)
        v_terminal = float(np.mean(v[late])) if late.any() else np.nan
        upto = t_fem <= t[-1]
        errors = {
            'terminal_velocity_rel': abs(v_terminal / v_terminal_fem - 1.0),
            'velocity_rms_rel': rms(np.interp(t_fem[upto], t, v) -
                                    v_fem[upto]) / abs(v_terminal_fem),
            'lateral_drift_over_D': float(np.max(np.abs(
                h['x'][:, 0, 0] - START[0])) / D),
        }
        curves = {'velocity': {'t': t, 'v': v},
                  'position': {'t': t, 'y': h['x'][:, 0, 1]}}
        out = self.save_results(errors, curves, v_terminal=v_terminal,
                                v_terminal_fem=v_terminal_fem, dx=self.dx)
        self._plot(t, v, t_fem, v_fem)
        print('Settling cylinder (D/dx = %g): v_t = %.4f m/s (FEM %.4f)'
              % (self.options.d_dx, v_terminal, v_terminal_fem),
              {k: '%.3g' % e for k, e in errors.items()})
        return out

    def _plot(self, t, v, t_fem, v_fem):
        fig, ax = self.new_figure(figsize=(5, 4))
        ax.plot(t_fem, v_fem, 'ko', ms=4, label='FEM, Glowinski et al. 2001')
        ax.plot(t, v, 'r-', label='sph_dem, D/dx = %g' % self.options.d_dx)
        ax.set_xlabel('t [s]')
        ax.set_ylabel('vertical velocity [m/s]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'velocity.png')


if __name__ == '__main__':
    app = SettlingCylinder()
    app.run()
