"""A solid cube falling into a water tank, in 3D (Wu et al. 2014).

Cube side 20 mm, density 2120; tank 150 mm x 140 mm in plan with 130 mm of
water (the README's sources give 130 or 131 mm; 130 mm fits the lattice);
the cube starts at rest with its centre on the free surface, sinks and
lands on the bottom, which it meets through DEM contact of its surface
particles (:class:`sph_dem.body_contact.BodyContact`, with a contact gap of
two spacings, ``--gap``, that keeps a film of fluid particles under it, so
it rests with its centre at 10 mm + 2 dx; one spacing keeps a film of one
layer, docs/validation.md). The contact (E = 1e8 Pa against a wall
of 3e9 Pa) is resolved for a landing at 0.5 m/s with 15 steps (the cube
lands at 0.54-0.55 m/s; the contact time goes as v^(-1/5), so that is 2 %
shorter), which keeps its time step above the fluid's
(at 50 steps and 1 m/s it was 3.2 times smaller).

Compared with the experiment of Wu et al. (2014) (and Qiu et al.'s
re-digitisation): the height of the cube's centre above the bottom against
time; named errors: the RMS difference and the final resting height less
the experiment's last point. The figure also draws a steady drag and
added-mass balance (:func:`sph_dem.analytic.quasi_steady_sinking`), and
results.json gives the run's RMS difference from it and the balance's own
RMS against the experiment: with the cube's stated density and the steady
coefficients it lands a tenth of a second before the experiment
(docs/validation.md).

    python examples/cube_water_entry_3d.py --openmp       # dx = 10/3 mm
"""

import os

import numpy as np
from scipy.optimize import minimize, minimize_scalar

from sph_dem.analysis import (BodyHistory, fluid_inside_body, read_csv,
                              refdata_dir, rms)
from sph_dem.analytic import quasi_steady_sinking
from sph_dem.app import SPHDEMApplication
from sph_dem.body_contact import BodyContact
from sph_dem.geometry import (body_members, shrunk, solid_body,
                              still_water_tank, tank_faces)
from sph_dem.materials import Material
from sph_dem.scheme import SPHDEMScheme, box_planes
from sph_dem.validation import (Watchdog, require_non_negative,
                                 require_positive)
from sph_dem.walls import wall_layers

RHO0, G, NU = 1000.0, 9.81, 1e-6
SIDE, RHO_B = 0.02, 2120.0
LX, LZ, DEPTH = 0.15, 0.14, 0.13
GAP = 2
REFS = {'Wu et al. 2014': 'wu_2014_falling_solid_y_position_exp_data.csv',
        'Qiu et al. 2017': 'qiu_2017_falling_solid_in_water_vertical_'
                           'displacement_experimental.csv'}


def reference(name):
    return read_csv(os.path.join(refdata_dir('wu_2014_cube'), REFS[name]),
                    sort=True)


class CubeWaterEntry3D(SPHDEMApplication):
    case = 'cube_water_entry_3d'

    def add_user_options(self, group):
        group.add_argument('--side-dx', type=int, default=6, dest='side_dx',
                           help='Resolution: cube side / dx (an even number '
                           'that divides the tank: 6, 12).')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--gap', type=float, default=GAP,
                           help='Contact gap between the cube and the walls, '
                           'in particle spacings (default %(default)s).')
        self.add_resume_option(group)

    def consume_user_options(self):
        o = self.options
        require_positive('--side-dx', o.side_dx)
        require_non_negative('--gap', o.gap)
        require_positive('--hdx', o.hdx)
        if o.side_dx % 2:
            raise ValueError('--side-dx must be even (the cube starts '
                             'centred on the free surface), got %d.'
                             % o.side_dx)
        self.dx = SIDE / o.side_dx
        self.scheme.configure(c0=10 * np.sqrt(G * DEPTH),
                              h0=o.hdx * self.dx, gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['cube'], rho0=RHO0, c0=1.0,
                            h0=1.0, nu=NU, alpha=0.0)

    def configure_scheme(self):
        tf = self.options.final_time or 0.45
        self.scheme.configure_solver(tf=tf, pfreq=10**9,
                                     output_at_times=np.linspace(0, tf, 10))

    centre = np.array([0.5 * LX, DEPTH, 0.5 * LZ])

    def inside(self, x, y, z):
        """The cube in its starting place."""
        c = self.centre
        return ((np.abs(x - c[0]) < 0.5 * SIDE) &
                (np.abs(y - c[1]) < 0.5 * SIDE) &
                (np.abs(z - c[2]) < 0.5 * SIDE))

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        c = self.centre
        fluid, wall = still_water_tank(dx, (LX, LZ), DEPTH, DEPTH + SIDE,
                                       o.hdx, layers, RHO0, self.scheme.c0,
                                       G, exclude=self.inside)
        xyz, mass = solid_body(self.inside, c - 0.5 * SIDE, c + 0.5 * SIDE, dx,
                               layers, RHO_B, origin=(0.0, 0.0, 0.0))
        cube = body_members('cube', xyz, dx, RHO0, o.hdx, self.inside)
        self.scheme.setup_properties([fluid, wall, cube])
        planes = box_planes((0, 0, 0), (LX, DEPTH + SIDE, LZ),
                            tank_faces(3))
        contact = BodyContact(
            Material(1e8, 0.3, RHO_B), planes=planes,
            wall_material=Material(3e9, 0.35, 1200.0), restitution=0.3,
            wall_restitution=0.3, point_radius=0.5 * dx, gap=o.gap * dx,
            v_max=0.5, steps_per_contact=15)
        self.bodies = self.scheme.make_rigid_bodies(
            cube, mass_properties=[mass], contact=contact)
        self.recorded_bodies = self.bodies
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad, -pad), (LX + pad, 3 * DEPTH, LZ + pad)),
            'bodies': ((0, 0, 0), (LX, DEPTH + SIDE, LZ))})
        return [fluid, wall, cube, self.bodies.array]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        t, y = h['t'], h['x'][:, 0, 1]
        errors = {}
        for name in REFS:
            tr, yr = reference(name)
            use = (tr >= 0) & (tr <= t[-1])
            key = name.split()[0].lower()
            errors['rms_%s_m' % key] = rms(np.interp(tr[use], t, y) -
                                           yr[use])
        tr, yr = reference('Wu et al. 2014')
        errors['final_height_minus_experiment_m'] = float(y[-1] - yr[-1])
        errors['fluid_inside_body'] = fluid_inside_body(
            self.output_dir, self.fname, shrunk(self.inside, 0.5 * self.dx, 3),
            self.centre)
        y_model = self.quasi_steady_model(t)
        errors['rms_vs_quasi_steady_model_m'] = rms(y - y_model)
        errors['quasi_steady_model_rms_wu_m'] = rms(
            self.quasi_steady_model(tr[tr >= 0]) - yr[tr >= 0])
        curves = {'height': {'t': t, 'y': y},
                  'quasi_steady_model': {'t': t, 'y': y_model},
                  'tilt': {'t': t, 'omega': np.linalg.norm(
                      h['omega'][:, 0], axis=1)}}
        out = self.save_results(errors, curves, dx=self.dx,
                                resting_centre_expected=self.resting_centre(),
                                balance_fits={name: self.balance_fits(name)
                                              for name in REFS})
        self._plot(t, y, y_model)
        print('Cube water entry 3D (side/dx = %d):' % self.options.side_dx,
              {k: '%.4g' % v for k, v in errors.items()})
        return out

    def quasi_steady_model(self, t, rho_b=RHO_B, drag=1.05):
        """The cube's height from a steady drag and added-mass balance
        (:func:`sph_dem.analytic.quasi_steady_sinking`, C_d = 1.05,
        C_m = 0.7), stopping at the resting height of the contact gap."""
        return quasi_steady_sinking(
            t, rho_b, RHO0, SIDE, SIDE ** 3, SIDE ** 2, y0=DEPTH,
            surface=DEPTH, drag=drag, g=G, y_stop=self.resting_centre())

    def resting_centre(self):
        """Height of the centre of a cube resting on the floor: half its
        side plus the contact gap."""
        return 0.5 * SIDE + self.options.gap * self.dx

    def balance_fits(self, name):
        """Least-squares fits of the balance to a reference: which change
        of the stated setup (a release lag, the drag, the density) it needs
        to follow the experiment, each with its RMS [m]."""
        tr, yr = reference(name)
        tr, yr = tr[tr >= 0], yr[tr >= 0]

        def misfit(rho_b=RHO_B, drag=1.05, lag=0.0):
            return rms(self.quasi_steady_model(tr - lag, rho_b, drag) - yr)

        def one(key, bounds):
            r = minimize_scalar(lambda v: misfit(**{key: v}), bounds=bounds,
                                method='bounded')
            return {key: float(r.x), 'rms_m': float(r.fun)}

        def two(keys, start):
            r = minimize(lambda v: misfit(**dict(zip(keys, v))), start,
                         method='Nelder-Mead')
            return dict(zip(keys, map(float, r.x)), rms_m=float(r.fun))
        return {'lag': one('lag', (0.0, 0.15)),
                'drag': one('drag', (0.0, 10.0)),
                'density': one('rho_b', (RHO0, RHO_B)),
                'drag_and_lag': two(('drag', 'lag'), (1.05, 0.02)),
                'density_and_lag': two(('rho_b', 'lag'), (1800.0, 0.02))}

    def _plot(self, t, y, y_model):
        fig, ax = self.new_figure(figsize=(5, 4))
        for name, style in zip(REFS, ('ko', 'bs')):
            ax.plot(*reference(name), style, ms=4, mfc='none', label=name)
        ax.plot(t, y, 'r-', label='sph_dem, side/dx = %d'
                % self.options.side_dx)
        ax.plot(t, y_model, 'k--',
                label='steady drag and added mass')
        ax.set_xlabel('t [s]')
        ax.set_ylabel('height of the cube centre [m]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'height.png')


if __name__ == '__main__':
    app = CubeWaterEntry3D()
    app.run()
