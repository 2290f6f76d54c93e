"""Body-force driven Poiseuille flow between two plates (paper Fig. 7).

Plates at y = 0 and y = L = 1 m, periodic in x, nu = 0.01 m^2/s, driven by
the body force F = 8 nu u_max / L^2 with u_max = 1.25e-4 m/s. The start-up
profile is compared with the series solution of Morris et al. (1997) at
t = 10, 25 and 50 s.

    python examples/poiseuille.py            # dx = 1/60, to t = 50 s
    python examples/poiseuille.py --dx 0.05 --tf 5
"""

import numpy as np
from pysph.base.nnps import DomainManager

from sph_dem.analysis import linf, load_output, output_files
from sph_dem.analytic import poiseuille_series
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import block, box_walls, particle_array
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import Watchdog, require_positive
from sph_dem.walls import wall_layers

L = 1.0
RHO0 = 1000.0
COMPARE_AT = (10.0, 25.0, 50.0)


class Poiseuille(SPHDEMApplication):
    case = 'poiseuille'

    def add_user_options(self, group):
        group.add_argument('--dx', type=float, default=1.0 / 60,
                           help='Particle spacing [m] (plates 1 m apart).')
        group.add_argument('--nu', type=float, default=0.01,
                           help='Kinematic viscosity [m^2/s].')
        group.add_argument('--u-max', type=float, default=1.25e-4,
                           dest='u_max', help='Steady centre-line speed [m/s].')
        group.add_argument('--nx', type=int, default=12,
                           help='Particles along the periodic x direction.')
        group.add_argument('--hdx', type=float, default=1.0,
                           help='Smoothing length over particle spacing.')

    def consume_user_options(self):
        o = self.options
        require_positive('--dx', o.dx, 'Use e.g. --dx 0.0166667 (1/60).')
        require_positive('--nu', o.nu, 'Poiseuille flow needs viscosity.')
        require_positive('--u-max', o.u_max)
        require_positive('--hdx', o.hdx)
        reach = self.scheme.get_kernel().radius_scale * o.hdx
        if o.nx < max(6, int(np.ceil(reach)) + 1):
            raise ValueError('--nx must be at least %d so that the periodic '
                             'length covers the kernel support (%g spacings '
                             'at --hdx %g), got %d.'
                             % (max(6, int(np.ceil(reach)) + 1), reach,
                                o.hdx, o.nx))
        self.dx = o.dx
        self.force = 8.0 * o.nu * o.u_max / L ** 2
        self.scheme.configure(
            c0=10.0 * o.u_max, h0=o.hdx * o.dx, nu=o.nu, u_max=o.u_max,
            gravity=(self.force, 0.0, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(fluids=['fluid'], walls=['wall'], dim=2,
                            rho0=RHO0, c0=1.0, h0=1.0)

    def configure_scheme(self):
        self.scheme.configure_solver(tf=COMPARE_AT[-1], pfreq=10**9,
                                     output_at_times=COMPARE_AT)

    def create_domain(self):
        return DomainManager(xmin=0.0, xmax=self.options.nx * self.dx,
                             periodic_in_x=True)

    def create_particles(self):
        dx, hdx = self.dx, self.options.hdx
        lo, hi = (0.0, 0.0), (self.options.nx * dx, L)
        layers = wall_layers(self.scheme.get_kernel(), hdx)
        fluid = particle_array('fluid', block(dx, lo, hi), dx, RHO0, hdx)
        wall = particle_array('wall', box_walls(dx, lo, hi, layers,
                                                ('-y', '+y')), dx, RHO0, hdx)
        self.scheme.setup_properties([fluid, wall])
        margin = layers * dx
        self.watchdog = Watchdog({'fluid': ((-margin, 0.0),
                                            (hi[0] + margin, L))})
        return [fluid, wall]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        o = self.options
        force = 8.0 * o.nu * o.u_max / L ** 2
        errors, curves = {}, {}
        y_ref = np.linspace(0.0, L, 201)
        for fname in output_files(self.output_dir, self.fname)[1:]:
            arrays, data = load_output(fname)
            t = float(data['t'])
            fluid = arrays['fluid']
            u_exact = poiseuille_series(fluid.y, t, force, o.nu, L)
            label = 't%g' % round(t, 6)
            errors['linf_rel_' + label] = linf(fluid.u - u_exact) / o.u_max
            order = np.argsort(fluid.y)
            curves['u_vs_y_' + label] = {
                'y': fluid.y[order], 'u_sph': fluid.u[order],
                'u_series': u_exact[order],
                'y_ref': y_ref,
                'u_series_ref': poiseuille_series(y_ref, t, force, o.nu, L)}
        path = self.save_results(errors, curves)
        self._plot(curves, o.u_max)
        print('Poiseuille errors (L_inf / u_max):',
              {k: '%.3g%%' % (100 * v) for k, v in errors.items()})
        return path

    def _plot(self, curves, u_max):
        fig, ax = self.new_figure(figsize=(5, 4))
        for i, (name, c) in enumerate(sorted(curves.items())):
            ax.plot(np.asarray(c['u_series_ref']) / u_max, c['y_ref'], 'k-',
                    lw=1, label='series (Morris 1997)' if i == 0 else None)
            ax.plot(np.asarray(c['u_sph']) / u_max, c['y'], 'o', ms=2.5,
                    label='SPH, ' + name.split('_')[-1].replace('t', 't = ')
                    + ' s')
        ax.set_xlabel('u / u_max')
        ax.set_ylabel('y [m]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'u_vs_y.png')


if __name__ == '__main__':
    app = Poiseuille()
    app.run()
