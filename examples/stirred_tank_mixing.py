"""Dispersion and mixing of disks in a tank driven by a stirrer (2D; paper
sections 6.6-6.7).

Tank: water 30 D x 15 D (3.3 m x 1.65 m), walls three times the water
height; 54 disks of diameter D = 0.11 m in three columns, each a 3 x 3
block (population 0) under another 3 x 3 block (population 1), released
above the free surface. Particles: E = 1e9 Pa, nu = 0.23, mu = 0.5; walls
E = 69e9 Pa, nu = 0.3. The disks touch each other, the walls and the
stirrer through DEM contact (:class:`sph_dem.body_contact.BodyContact`,
contacts in sub-steps of the fluid step).

Stirrers (``--stirrer``):

- ``paddle``: 0.11 m wide, 0.75 m tall, centred on the free surface, its
  centre 3 D from the left wall; it starts moving at 1 s and travels back
  and forth at ``--speed`` to 3 D from the right wall
  (:class:`sph_dem.stirrers.PaddleMotion`);
- ``impeller``: two crossed blades 0.11 m x 0.9 m turning about a shaft at
  the tank's centre, 5 D above the bottom, with tip speed ``--speed``
  (:class:`sph_dem.stirrers.RotatingImpeller`).

Study axes: ``--density`` (both populations) or ``--densities A,B``
(mixed), ``--size-ratio`` (radius of population 1 over population 0),
``--speed``, ``--stirrer``.

Outputs: PySPH files; ``results.json`` with the time series of the mixing
metrics (:mod:`sph_dem.mixing`: Lacey index of the two populations,
spreads, centre height, suspended fraction,
segregation; the Lacey grid is 10 x 6 cells over the tank up to twice the
water depth), the stirrer's force, torque and power, and the stability
checks (largest contact overlap / R, fluid volume from density against the
start, fluid mass); snapshots; ``mixing.gif``.

Not yet validated. At D/dx = 5 and 3 m/s, alpha = 0.02 let fluid shoot up
the side walls at the sound speed within 0.07 s. With alpha = 0.1 (the
default) it ran through 0.15 s, but the fluid volume had drifted by 1.1 %
and 13 fluid particles sat more than half a spacing inside the paddle's
nominal outline.

    python examples/stirred_tank_mixing.py --tf 2        # small case
    python examples/stirred_tank_mixing.py --speed 5 --density 2500
"""

import os

import numpy as np

from sph_dem.analysis import (BodyHistory, fluid_inside_body, load_output,
                              output_files)
from sph_dem.app import SPHDEMApplication
from sph_dem.body_contact import BodyContact, Obstacle
from sph_dem.geometry import (disk_mass_properties, particle_array, shrunk,
                              solid_body, still_water_tank, surface_normals)
from sph_dem.materials import Material
from sph_dem.mixing import (dispersion, lacey_index, segregation_index,
                            suspended_fraction)
from sph_dem.rigid_body import MassProperties
from sph_dem.scheme import PlaneWall, SPHDEMScheme
from sph_dem.stirrers import PaddleMotion, RotatingImpeller, stirrer_power
from sph_dem.validation import (SimulationUnstable, Watchdog, require_choice,
                                require_positive)
from sph_dem.walls import wall_layers

RHO0, G, NU = 1000.0, 9.81, 1e-6
D = 0.11
WIDTH, DEPTH = 30 * D, 15 * D
PARTICLE = dict(E=1e9, nu=0.23)
WALL = Material(69e9, 0.3, 2700.0)
MU = 0.5
COLUMNS = (9 * D, 15 * D, 21 * D)
PADDLE = (D, 0.75)
BLADE = (0.9, D)
MAX_OVERLAP = 0.01
# Lacey cells over the tank up to twice the water depth (where the disks
# start): 0.33 m x 0.55 m, about 3 x 5 disk diameters.
LACEY = (10, 6)


class StirredTankMixing(SPHDEMApplication):
    case = 'stirred_tank_mixing'
    record_every = 20

    def add_user_options(self, group):
        group.add_argument('--d-dx', type=float, default=5.0, dest='d_dx',
                           help='Resolution D / dx.')
        group.add_argument('--stirrer', default='paddle',
                           help='paddle or impeller.')
        group.add_argument('--speed', type=float, default=1.0,
                           help='Paddle speed or blade tip speed [m/s].')
        group.add_argument('--density', type=float, default=1050.0,
                           help='Particle density [kg/m^3].')
        group.add_argument('--densities', default=None,
                           help='Mixed population: densities of the lower '
                           'and upper blocks, e.g. 1050,2500.')
        group.add_argument('--size-ratio', type=float, default=1.0,
                           dest='size_ratio',
                           help='Radius of the upper blocks over the lower.')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--n-frames', type=int, default=40,
                           dest='n_frames', help='Outputs (and GIF frames).')

    def consume_user_options(self):
        o = self.options
        require_positive('--d-dx', o.d_dx, 'Use 5 (small) to 10.')
        require_choice('--stirrer', o.stirrer, ('paddle', 'impeller'))
        require_positive('--speed', o.speed)
        require_positive('--density', o.density)
        require_positive('--size-ratio', o.size_ratio)
        if o.densities is None:
            self.rho = (o.density, o.density)
        else:
            try:
                self.rho = tuple(float(r) for r in o.densities.split(','))
            except ValueError:
                self.rho = ()
            if len(self.rho) != 2 or min(self.rho) <= 0:
                raise ValueError('--densities must be two positive numbers, '
                                 'e.g. 1050,2500, got %r.' % o.densities)
        self.dx = D / o.d_dx
        v_max = max(o.speed, np.sqrt(2 * G * 8 * D))
        self.scheme.configure(c0=10 * max(v_max, np.sqrt(G * DEPTH)),
                              h0=o.hdx * self.dx, u_max=v_max,
                              gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['disks', 'stirrer'], rho0=RHO0,
                            c0=1.0, h0=1.0, nu=NU, alpha=0.1)

    def configure_scheme(self):
        o = self.options
        tf = o.final_time or 11.0
        self.scheme.configure_solver(
            tf=tf, pfreq=10**9,
            output_at_times=np.linspace(0, tf, o.n_frames + 1)[1:])

    # ------------------------------------------------------------------
    def radii(self):
        r0 = 0.5 * D
        return r0, r0 * self.options.size_ratio

    def disk_centres(self):
        """Centres and population (0 lower, 1 upper) of the 54 disks."""
        r0, r1 = self.radii()
        centres, population = [], []
        gap = 0.1 * D
        for xc in COLUMNS:
            y = DEPTH + 0.5 * D
            for pop, r in ((0, r0), (1, r1)):
                pitch = 2 * r + gap
                for row in range(3):
                    for col in (-1, 0, 1):
                        centres.append((xc + col * pitch, y + r + row * pitch))
                        population.append(pop)
                y += 3 * pitch
        return np.array(centres), np.array(population)

    def stirrer_shape(self):
        """inside(x, y) of the stirrer, its centre and its motion."""
        o = self.options
        if o.stirrer == 'paddle':
            c = (3 * D, DEPTH)
            half = 0.5 * np.array(PADDLE)

            def inside(x, y):
                return (np.abs(x - c[0]) < half[0]) & (np.abs(y - c[1]) <
                                                       half[1])
            motion = PaddleMotion(o.speed, c[0], WIDTH - 3 * D, start=1.0,
                                  ramp=0.2)
            return inside, c, motion
        c = (0.5 * WIDTH, 5 * D)
        half = 0.5 * np.array(BLADE)

        def inside(x, y):
            dx_, dy_ = x - c[0], y - c[1]
            return ((np.abs(dx_) < half[0]) & (np.abs(dy_) < half[1])) | \
                ((np.abs(dy_) < half[0]) & (np.abs(dx_) < half[1]))
        motion = RotatingImpeller(o.speed / half[0], start=1.0, ramp=1.0)
        return inside, c, motion

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        centres, pop = self.disk_centres()
        radius = np.where(pop == 0, *self.radii())
        stir_inside, stir_c, motion = self.stirrer_shape()

        def in_stirrer_or_disk(x, y):
            out = stir_inside(x, y)
            for (xc, yc), r in zip(centres, radius):
                out |= (x - xc) ** 2 + (y - yc) ** 2 < r * r
            return out
        fluid, wall = still_water_tank(dx, WIDTH, DEPTH, 3 * DEPTH, o.hdx,
                                       layers, RHO0, self.scheme.c0, G,
                                       exclude=in_stirrer_or_disk)
        # Disks: dummy layers on lattices through their own centres.
        coords, ids, masses = [[], []], [], []
        for k, ((xc, yc), r) in enumerate(zip(centres, radius)):
            pts, _ = solid_body(
                lambda x, y: (x - xc) ** 2 + (y - yc) ** 2 < r * r,
                (xc - r, yc - r), (xc + r, yc + r), dx, layers, 1.0,
                origin=(xc - 0.5 * dx, yc - 0.5 * dx))
            coords[0].append(pts[0])
            coords[1].append(pts[1])
            ids.append(np.full(pts[0].size, k))
            masses.append(disk_mass_properties((xc, yc), r,
                                               self.rho[pop[k]], 2))
        disks = particle_array('disks', [np.concatenate(c) for c in coords],
                               dx, RHO0, o.hdx, body_id=np.concatenate(ids))
        half = 0.5 * np.array(PADDLE if o.stirrer == 'paddle' else
                              (BLADE[0], BLADE[0]))
        st_xy, st_mass = solid_body(stir_inside, np.array(stir_c) - half,
                                    np.array(stir_c) + half, dx, layers,
                                    7800.0, origin=(0.0, 0.0))
        stirrer = particle_array('stirrer', st_xy, dx, RHO0, o.hdx,
                                 body_id=np.zeros(st_xy[0].size, int))
        self.scheme.setup_properties([fluid, wall, disks, stirrer])
        self.stirrer = self.scheme.make_rigid_bodies(
            stirrer, name='stirrer_body', mass_properties=[MassProperties(
                st_mass.mass, st_mass.centre, st_mass.inertia)])
        self.stirrer.prescribe(0, motion)
        obstacle = Obstacle(self.stirrer, surface_normals(stir_inside, st_xy,
                                                          dx),
                            WALL, 0.5 * dx)
        contact = BodyContact(
            Material(PARTICLE['E'], PARTICLE['nu'], max(self.rho)),
            radius=radius, planes=[PlaneWall((0, 0, 0), (0, 1, 0)),
                                   PlaneWall((0, 0, 0), (1, 0, 0)),
                                   PlaneWall((WIDTH, 0, 0), (-1, 0, 0))],
            wall_material=WALL, restitution=0.5, wall_restitution=0.5,
            friction=MU, wall_friction=MU, gap=dx, obstacles=[obstacle],
            v_max=max(o.speed, 4.0))
        self.obstacle = obstacle
        self.bodies = self.scheme.make_rigid_bodies(
            disks, name='disk_bodies', mass_properties=masses,
            contact=contact)
        self.recorded_bodies = self.bodies
        self.stirrer_log = {k: [] for k in ('t', 'x', 'v', 'omega', 'F_fluid',
                                            'T_fluid', 'F_disks')}
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, 3 * DEPTH)),
            'disk_bodies': ((0, 0), (WIDTH, 3 * DEPTH))})
        return [fluid, wall, disks, stirrer, self.bodies.array,
                self.stirrer.array]

    def post_step(self, solver):
        super().post_step(solver)
        contact = self.bodies.contact
        if contact.max_overlap > MAX_OVERLAP:
            raise SimulationUnstable(
                'a disk overlaps another disk, a wall or the stirrer by %.1f '
                '%% of its radius beyond the contact gap at t = %.4g s '
                '(bound %g %%).' % (100 * contact.max_overlap,
                                    self.state_time(solver),
                                    100 * MAX_OVERLAP))
        if solver.count % self.record_every == 0:
            s, log = self.stirrer, self.stirrer_log
            log['t'].append(self.state_time(solver))
            log['x'].append(s.x[0].copy())
            log['v'].append(s.v[0].copy())
            log['omega'].append(s.omega[0].copy())
            log['F_fluid'].append(s.F_members[0].copy())
            log['T_fluid'].append(s.T_members[0].copy())
            log['F_disks'].append(self.obstacle.force[0].copy())

    def _save_body_history(self):
        super()._save_body_history()
        if getattr(self, 'stirrer_log', None):
            np.savez(os.path.join(self.output_dir, 'stirrer.npz'),
                     largest_overlap=self.bodies.contact.largest_overlap,
                     **{k: np.asarray(v) for k, v in self.stirrer_log.items()})

    # ------------------------------------------------------------------
    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        _, pop = self.disk_centres()
        radius = np.where(pop == 0, *self.radii())
        upper = pop == 1
        t = h['t']
        metrics = {k: [] for k in ('lacey', 'std_x', 'std_y', 'mean_y',
                                   'suspended', 'segregation')}
        for x in h['x'][:, :, :2]:
            std, mean = dispersion(x)
            metrics['lacey'].append(lacey_index(x, upper, (0, 0),
                                                (WIDTH, 2 * DEPTH), LACEY))
            metrics['std_x'].append(std[0])
            metrics['std_y'].append(std[1])
            metrics['mean_y'].append(mean[1])
            metrics['suspended'].append(suspended_fraction(
                x[:, 1], radius, clearance=0.1 + self.dx / radius.min()))
            metrics['segregation'].append(segregation_index(x, upper, DEPTH))
        st = dict(np.load(os.path.join(self.output_dir, 'stirrer.npz')))
        power = stirrer_power(st['F_fluid'] + st['F_disks'], st['T_fluid'],
                              st['v'], st['omega'])
        volume, mass = self.fluid_volume_and_mass()
        inside, centre, _ = self.stirrer_shape()
        stability = {
            'largest_overlap_over_R': float(st['largest_overlap']),
            'fluid_volume_change_rel': float(np.max(np.abs(
                volume / volume[0] - 1.0))),
            'fluid_mass_change_rel': float(np.max(np.abs(
                mass / mass[0] - 1.0))),
            'fluid_inside_stirrer': fluid_inside_body(
                self.output_dir, self.fname,
                shrunk(inside, 0.5 * self.dx, 2), tuple(centre) + (0.0,),
                bodies='stirrer_body'),
        }
        errors = {'final_lacey_index': float(metrics['lacey'][-1]),
                  'final_suspended_fraction':
                      float(metrics['suspended'][-1]),
                  **stability}
        curves = {'mixing': {'t': t, **metrics},
                  'stirrer': {'t': st['t'], 'x': st['x'][:, 0],
                              'power': power,
                              'F_fluid_x': st['F_fluid'][:, 0],
                              'F_disks_x': st['F_disks'][:, 0],
                              'torque_z': st['T_fluid'][:, 2]}}
        out = self.save_results(errors, curves, densities=list(self.rho),
                                dx=self.dx)
        self._figures(t, metrics, pop)
        print('Stirred tank (%s, %g m/s, rho %s):' % (
            self.options.stirrer, self.options.speed, self.rho),
              {k: v if v is None else '%.3g' % v for k, v in errors.items()})
        return out

    def fluid_volume_and_mass(self):
        volume, mass = [], []
        for fname in output_files(self.output_dir, self.fname):
            f = load_output(fname)[0]['fluid']
            volume.append(np.sum(f.m / f.rho))
            mass.append(np.sum(f.m))
        return np.array(volume), np.array(mass)

    def _figures(self, t, metrics, pop):
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        from matplotlib.animation import PillowWriter
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(t, metrics['lacey'], label='Lacey index')
        ax.plot(t, metrics['suspended'], label='suspended fraction')
        ax.plot(t, metrics['segregation'], label='segregation')
        ax.set_xlabel('t [s]')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(self.output_dir, 'mixing.png'), dpi=150)
        plt.close(fig)
        files = output_files(self.output_dir, self.fname)
        fig, ax = plt.subplots(figsize=(8, 4))
        writer = PillowWriter(fps=8)
        colours = np.array(['tab:blue', 'tab:red'])[pop]
        with writer.saving(fig, os.path.join(self.output_dir, 'mixing.gif'),
                           dpi=80):
            for k, fname in enumerate(files):
                arrays, data = load_output(fname)
                ax.clear()
                f, s = arrays['fluid'], arrays['stirrer']
                ax.plot(f.x, f.y, ',', color='0.6')
                ax.plot(s.x, s.y, 's', ms=1, color='k')
                b = arrays['disk_bodies']
                ax.scatter(b.x, b.y, s=12, c=colours)
                ax.set_xlim(0, WIDTH)
                ax.set_ylim(0, 2 * DEPTH)
                ax.set_aspect('equal')
                ax.set_title('t = %.2f s' % float(data['t']))
                writer.grab_frame()
                if k in (0, len(files) // 2, len(files) - 1):
                    fig.savefig(os.path.join(
                        self.output_dir, 'snapshot_%03d.png' % k), dpi=120)
        plt.close(fig)


if __name__ == '__main__':
    app = StirredTankMixing()
    app.run()
