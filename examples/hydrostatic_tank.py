"""Water at rest in a 2D tank (after Adami et al. 2012, section 6).

A column of water of height H in an open tank of Adami ghost walls, started
from the hydrostatic density, is run until the acoustic transients have
died out. Checked against the hydrostatic solution p = rho0 g (H - y):

- the pressure of the bottom wall's first ghost layer (mean over the last
  quarter of the run), relative to rho0 g H; also against the equilibrium
  of the weakly-compressible model itself, whose bottom pressure is the
  weight of the column, rho0 g H (1 + g H / (2 c0^2)): 0.25 % above rho0 g H
  with c0 = 10 sqrt(2 g H);
- the spurious speed max|u| / sqrt(g H) over the second half of the run;
- the drift of the free surface (highest fluid particle) from its start;
- the largest pressure error of the fluid below the top three spacings at
  the last output, relative to rho0 g H (``pressure_linf_rel``).

    python examples/hydrostatic_tank.py                # H/dx = 40, to 2 s
    python examples/hydrostatic_tank.py --dx 0.05 --tf 1
"""

import numpy as np

from sph_dem.analysis import linf, load_output, output_files
from sph_dem.analytic import hydrostatic_pressure
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import still_water_tank
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import Watchdog, require_inside, require_positive
from sph_dem.walls import wall_layers

RHO0 = 1000.0
G = 9.81


def sound_speed(height):
    """c0 = 10 sqrt(2 g H): ten times the fastest free-fall speed."""
    return 10.0 * np.sqrt(2.0 * G * height)


class HydrostaticTank(SPHDEMApplication):
    case = 'hydrostatic_tank'

    def add_user_options(self, group):
        group.add_argument('--dx', type=float, default=0.025,
                           help='Particle spacing [m].')
        group.add_argument('--height', type=float, default=1.0,
                           help='Water depth H [m].')
        group.add_argument('--width', type=float, default=1.0,
                           help='Tank (and water) width [m].')
        group.add_argument('--tank-height', type=float, default=1.2,
                           dest='tank_height', help='Tank wall height [m].')
        group.add_argument('--nu', type=float, default=1e-6,
                           help='Kinematic viscosity [m^2/s].')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--n-outputs', type=int, default=40,
                           dest='n_outputs', help='Output files per run.')

    def consume_user_options(self):
        o = self.options
        require_positive('--dx', o.dx, 'Use e.g. --dx 0.025 (H/40).')
        require_positive('--height', o.height)
        require_positive('--width', o.width)
        require_positive('--tank-height', o.tank_height)
        require_positive('--hdx', o.hdx)
        require_positive('--n-outputs', o.n_outputs)
        require_inside('fluid block', (0.0, 0.0), (o.width, o.height),
                       (0.0, 0.0), (o.width, o.tank_height),
                       'Make --tank-height at least --height.')
        self.scheme.configure(c0=sound_speed(o.height), h0=o.hdx * o.dx,
                              nu=o.nu, gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(fluids=['fluid'], walls=['wall'], dim=2,
                            rho0=RHO0, c0=1.0, h0=1.0, alpha=0.1)

    def configure_scheme(self):
        tf = self.options.final_time or 2.0
        steps = tf / self.scheme.time_step()
        self.scheme.configure_solver(
            tf=tf, pfreq=max(1, int(steps / self.options.n_outputs)))

    def create_particles(self):
        o = self.options
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        fluid, wall = still_water_tank(o.dx, o.width, o.height,
                                       o.tank_height, o.hdx, layers, RHO0,
                                       self.scheme.c0, G)
        self.scheme.setup_properties([fluid, wall])
        self.watchdog = Watchdog({'fluid': ((0.0, 0.0),
                                            (o.width, 2 * o.tank_height))})
        return [fluid, wall]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        o = self.options
        H, dx = o.height, o.dx
        p_scale = RHO0 * G * H
        t, p_bottom, u_max, y_top = [], [], [], []
        for fname in output_files(self.output_dir, self.fname):
            arrays, data = load_output(fname)
            fluid, wall = arrays['fluid'], arrays['wall']
            bottom = ((np.abs(wall.y + 0.5 * dx) < 1e-9 * max(1.0, H)) &
                      (wall.x > 0.0) & (wall.x < o.width))
            p_ref = hydrostatic_pressure(wall.y[bottom], RHO0, G, H)
            t.append(float(data['t']))
            p_bottom.append(np.mean(wall.p[bottom] - p_ref) / p_scale)
            u_max.append(np.sqrt(np.max(fluid.u ** 2 + fluid.v ** 2)))
            y_top.append(float(np.max(fluid.y)))
        t, p_bottom, u_max, y_top = map(np.asarray,
                                        (t, p_bottom, u_max, y_top))
        late, settled = t >= 0.75 * t[-1], t >= 0.5 * t[-1]
        y = fluid.y     # the fluid of the last output, from the loop
        interior = y < H - 3 * dx
        p_exact = hydrostatic_pressure(y, RHO0, G, H)
        wc_offset = G * H / (2.0 * sound_speed(H) ** 2)
        errors = {
            'bottom_pressure_rel': abs(float(np.mean(p_bottom[late]))),
            'bottom_pressure_rel_wc': abs(float(np.mean(p_bottom[late])) -
                                          wc_offset),
            'spurious_speed_rel': float(np.max(u_max[settled]) /
                                        np.sqrt(G * H)),
            'surface_drift_rel': float(np.max(np.abs(y_top - y_top[0])) / H),
            'pressure_linf_rel': linf(fluid.p[interior] -
                                      p_exact[interior]) / p_scale,
        }
        order = np.argsort(y)
        curves = {
            'pressure_vs_y': {'y': y[order], 'p_sph': fluid.p[order],
                              'p_exact': p_exact[order]},
            'history': {'t': t, 'bottom_pressure_err_rel': p_bottom,
                        'max_speed': u_max, 'surface_height': y_top},
        }
        path = self.save_results(errors, curves)
        self._plot(curves, H)
        print('Hydrostatic tank errors:',
              {k: '%.3g%%' % (100 * v) for k, v in errors.items()})
        return path

    def _plot(self, curves, H):
        c, h = curves['pressure_vs_y'], curves['history']
        fig, (ax1, ax2) = self.new_figure(1, 2, figsize=(9, 3.8))
        ax1.plot(c['p_sph'] / (RHO0 * G * H), c['y'], '.', ms=2,
                 label='SPH (fluid particles)')
        ax1.plot(c['p_exact'] / (RHO0 * G * H), c['y'], 'k-', lw=1,
                 label=r'$\rho_0 g (H - y)$')
        ax1.set_xlabel(r'$p / \rho_0 g H$')
        ax1.set_ylabel('y [m]')
        ax1.legend(fontsize=8)
        ax2.semilogy(h['t'], h['max_speed'] / np.sqrt(G * H), 'b-',
                     label=r'max$|u| / \sqrt{gH}$')
        ax2.axhline(5e-3, color='r', ls='--', lw=1, label='0.5 % bound')
        ax2.set_xlabel('t [s]')
        ax2.legend(fontsize=8)
        self.save_figure(fig, 'hydrostatic.png')


if __name__ == '__main__':
    app = HydrostaticTank()
    app.run()
