"""Free-falling circular cylinder entering calm water (Greenhow & Lin 1983).

A cylinder of diameter D = 0.11 m (the paper's text calls it the radius)
and density 500 or 1000 kg/m^3 reaches the free surface at
v0 = sqrt(2 g 0.445) = 2.955 m/s, as if released with its centre 0.5 m
above the water; it is started touching the surface with that speed.
Water: rho = 1000, nu = 1e-6, no artificial viscosity (delta-SPH density
diffusion only). The tank is 8 D wide and 4 D deep: the density-1000
cylinder reaches 2.5 D by t = 0.16 s, and the published script's 0.3 m of
water let the bottom feel it. The walls rise 8 D above the water at the
benchmark speed: at D/dx = 80 spray from the splash hit the side walls at
0.1 s, 0.31 m above the water and rising at 2.6 m/s (an apex 6 D up), and
went over 4 D walls at 0.155 s. For a fast entry (``--speed``) they rise
4 D times the square of the speed ratio, if that is more, as the splash's
run-up on the walls goes as v^2 / g: at twice the speed the run-up reached
the top of 4 D walls by t = 0.16 s, still rising at 2.3 m/s, and spilled
over it.

Compared with the experiment (Greenhow & Lin), the BEM solution of Sun &
Faltinsen (2006) and the delta-plus-SPH of Sun et al. (2018): penetration
of the cylinder's bottom / D against t sqrt(g / D). Named errors: the RMS
difference from the experiment and from the BEM curve, in units of D. Two
of the six density-1000 experimental points lie deeper than free fall
would take the cylinder (digitising errors); they are left out of the
error and listed in ``results.json``.

``--speed`` enters faster (the extreme cases; the errors against the
references then mean nothing); ``--floor-contact`` adds DEM contact with the
tank floor (a PVC-like E = 3e9 Pa, two spacings' gap), which the benchmark
does not need: at 3 times the speed a density-1000 cylinder reached the
floor at 0.144 s and squeezed fluid through it. ``fluid_inside_body`` counts, over the
outputs, the fluid particles more than half a spacing inside the cylinder.

    python examples/cylinder_water_entry.py                 # D/dx = 20, 500
    python examples/cylinder_water_entry.py --d-dx 50 --density 1000
"""

import os

import numpy as np

from sph_dem.analysis import (BodyHistory, fluid_inside_body, read_csv,
                              refdata_dir, rms)
from sph_dem.app import SPHDEMApplication
from sph_dem.body_contact import BodyContact
from sph_dem.geometry import (body_members, disk_mass_properties, shrunk,
                              solid_body, still_water_tank)
from sph_dem.materials import Material
from sph_dem.scheme import PlaneWall, SPHDEMScheme
from sph_dem.validation import Watchdog, require_choice, require_positive
from sph_dem.walls import wall_layers

RHO0, G, NU = 1000.0, 9.81, 1e-6
D = 0.11
V0 = np.sqrt(2 * G * 0.445)
WIDTH, DEPTH = 8 * D, 4 * D
REF = 'greenhow_lin_1983'


def reference(kind, density):
    """(x, y) of a reference curve, sorted by x: kind is 'experimental',
    'BEM' or 'SPH'."""
    path = os.path.join(refdata_dir(REF), 'sun_2018_falling_%d_rho_%s_data'
                        '.csv' % (density, kind))
    return read_csv(path, sort=True)


START = (0.5 * WIDTH, DEPTH + 0.5 * D)     # centre, touching the water


def in_cylinder(x, y):
    """In the cylinder at its start."""
    return (x - START[0]) ** 2 + (y - START[1]) ** 2 < 0.25 * D * D


def free_fall_depth(t):
    """Penetration / D of a cylinder falling freely from v0."""
    return (V0 * t + 0.5 * G * t ** 2) / D


def beyond_free_fall(x, y, tolerance=0.01):
    """Experimental points (x = t sqrt(g/D), y = depth / D) deeper than free
    fall by more than the digitising tolerance (in D)."""
    return y > free_fall_depth(x / np.sqrt(G / D)) + tolerance


class CylinderWaterEntry(SPHDEMApplication):
    case = 'cylinder_water_entry'
    record_every = 5

    def add_user_options(self, group):
        group.add_argument('--d-dx', type=float, default=20.0, dest='d_dx',
                           help='Resolution D / dx (20, 50, 80).')
        group.add_argument('--density', type=int, default=500,
                           help='Cylinder density [kg/m^3]: 500 or 1000.')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--c0-factor', type=float, default=10.0,
                           dest='c0_factor',
                           help='Sound speed over the entry speed.')
        group.add_argument('--speed', type=float, default=V0,
                           help='Entry speed [m/s] (2.955 in the experiment; '
                           'faster for the extreme cases).')
        group.add_argument('--floor-contact', action='store_true',
                           dest='floor_contact', default=False,
                           help='DEM contact of the cylinder with the tank '
                           'floor (a fast, dense cylinder reaches it).')
        self.add_resume_option(group)

    def consume_user_options(self):
        o = self.options
        require_positive('--d-dx', o.d_dx, 'Use 20, 50 or 80.')
        require_choice('--density', o.density, (500, 1000))
        require_positive('--hdx', o.hdx)
        require_positive('--c0-factor', o.c0_factor)
        require_positive('--speed', o.speed)
        self.dx = D / o.d_dx
        self.freeboard = self.dx * np.ceil(
            max(8 * D, 4 * D * (o.speed / V0) ** 2) / self.dx - 1e-6)
        c0 = o.c0_factor * o.speed
        self.scheme.configure(c0=c0, h0=o.hdx * self.dx, u_max=o.speed,
                              gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['cylinder'], rho0=RHO0, c0=1.0,
                            h0=1.0, nu=NU, alpha=0.0)

    def configure_scheme(self):
        tf = self.options.final_time or 0.16
        self.scheme.configure_solver(tf=tf, output_at_times=np.linspace(
            0.0, tf, 9)[1:], pfreq=10**9)

    def create_tank(self):
        """Still water (hydrostatic) and the tank's walls."""
        o = self.options
        fluid, wall = still_water_tank(
            self.dx, WIDTH, DEPTH, DEPTH + self.freeboard, o.hdx,
            wall_layers(self.scheme.get_kernel(), o.hdx), RHO0,
            self.scheme.c0, G)
        self.scheme.setup_properties([fluid, wall])
        return fluid, wall

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        fluid, wall = self.create_tank()
        centre = np.array(START)
        xy, _ = solid_body(in_cylinder, centre - 0.5 * D, centre + 0.5 * D, dx,
                           layers, o.density, origin=(0.0, 0.0))
        cylinder = body_members('cylinder', xy, dx, RHO0, o.hdx, in_cylinder)
        self.scheme.setup_properties([cylinder])
        cylinder.v[:] = -o.speed
        # The experiment's mass. The fill the fluid's buoyancy acts on is
        # within 0.6 % of pi R^2 at D/dx = 20, 50 and 80 (1.0059, 1.0064,
        # 0.9995), so once immersed the buoyancy is off by no more.
        mass = disk_mass_properties(centre, 0.5 * D, o.density, 2)
        contact = None
        if o.floor_contact:
            pvc = Material(3e9, 0.38, o.density)
            contact = BodyContact(pvc, radius=[0.5 * D], planes=[PlaneWall(
                (0, 0, 0), (0, 1, 0))], wall_material=pvc, restitution=0.5,
                wall_restitution=0.5, gap=2 * dx, v_max=o.speed)
        self.bodies = self.scheme.make_rigid_bodies(
            cylinder, mass_properties=[mass], contact=contact)
        self.recorded_bodies = self.bodies
        pad = 0.5 * dx      # more than half a spacing into a wall: escaped
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad,
                                     DEPTH + self.freeboard + 20 * D)),
            'bodies': ((0.0, 0.0), (WIDTH, DEPTH + self.freeboard))})
        return [fluid, wall, cylinder, self.bodies.array]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        o = self.options
        h = BodyHistory.load(self.body_history_file)
        tau = h['t'] * np.sqrt(G / D)
        depth = (DEPTH - (h['x'][:, 0, 1] - 0.5 * D)) / D
        x_exp, y_exp = reference('experimental', o.density)
        physical = ~beyond_free_fall(x_exp, y_exp)
        used = physical & (x_exp <= tau[-1] + 1e-9)
        x_bem, y_bem = reference('BEM', o.density)
        bem = x_bem <= tau[-1]
        errors = {
            'fluid_inside_body': fluid_inside_body(
                self.output_dir, self.fname,
                shrunk(in_cylinder, 0.5 * self.dx, 2), START + (0.0,)),
            'rms_experiment_over_D': rms(np.interp(x_exp[used], tau, depth) -
                                         y_exp[used]),
            'rms_bem_over_D': rms(np.interp(x_bem[bem], tau, depth) -
                                  y_bem[bem]),
        }
        curves = {'penetration': {'t_sqrt_g_over_D': tau, 'depth_over_D':
                                  depth},
                  'velocity': {'t': h['t'], 'v': h['v'][:, 0, 1]}}
        out = self.save_results(
            errors, curves, excluded_experimental_points=[
                [float(a), float(b)] for a, b in
                zip(x_exp[~physical], y_exp[~physical])],
            dx=self.dx)
        self._plot(tau, depth)
        print('Cylinder water entry (D/dx = %g, rho = %d):' % (o.d_dx,
                                                               o.density),
              {k: '%.4f' % v for k, v in errors.items()})
        return out

    def _plot(self, tau, depth):
        o = self.options
        fig, ax = self.new_figure(figsize=(5, 4))
        x, y = reference('experimental', o.density)
        bad = beyond_free_fall(x, y)
        ax.plot(x[~bad], y[~bad], 'ko', label='Greenhow & Lin (1983)')
        if bad.any():
            ax.plot(x[bad], y[bad], 'kx', label='beyond free fall '
                    '(left out)')
        for kind, style, label in (('BEM', 'b--', 'BEM, Sun & Faltinsen'),
                                   ('SPH', 'g:', r'$\delta^+$-SPH, Sun '
                                    'et al.')):
            ax.plot(*reference(kind, o.density), style, label=label)
        ax.plot(tau, depth, 'r-', label='sph_dem, D/dx = %g' % o.d_dx)
        ax.set_xlabel(r'$t\sqrt{g/D}$')
        ax.set_ylabel('penetration / D')
        ax.set_title(r'$\rho_b$ = %d kg/m$^3$' % o.density)
        ax.legend(fontsize=8)
        self.save_figure(fig, 'penetration.png')


if __name__ == '__main__':
    app = CylinderWaterEntry()
    app.run()
