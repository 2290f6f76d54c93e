"""Drafting, kissing and tumbling of two disks settling in a channel (2D).

Hashemi et al. (2012) / Glowinski et al. (2001): a closed channel 2 cm x
8 cm of fluid (rho_f = 1000, nu = 1e-6) holds two disks of diameter 0.2 cm
and density 1010, one above the other, centres at (0.999 cm, 7.2 cm) and
(1 cm, 6.8 cm) (the 10 um offset of the upper one breaks the symmetry, as
in Glowinski et al.), released at rest. The upper disk drafts in the wake
of the lower, catches it (kissing: their contact goes through the DEM model
with a contact gap of one spacing) and they tumble apart.

As in ``settling_cylinder.py`` the fluid has no gravity and the disks feel
their weight less their buoyancy.

The density is in doubt: at the README's 1010 the disks settle at about
0.016 m/s by 1 s (measured at D/dx = 10), a third of the references'
0.047 m/s. That speed at Re = 94 needs a drag coefficient near 1.4, which
a density difference of 10 % (``--density 1100``) gives and 1 % cannot
(it would need C_d = 0.14). So the reference curves probably belong to a
denser disk; check the paper. Compared with the vertical velocities of
both disks from Hashemi et al. (2012) and Ng et al. (2021): RMS errors
relative to the largest reference speed.

    python examples/two_particles_settling.py              # D/dx = 10, 1 s
"""

import os

import numpy as np

from sph_dem.analysis import BodyHistory, read_csv, refdata_dir, rms
from sph_dem.app import SPHDEMApplication
from sph_dem.body_contact import BodyContact
from sph_dem.geometry import (add_surface_layer, ball, disk_mass_properties,
                              particle_array, solid_body, still_water_tank,
                              tank_faces, union)
from sph_dem.materials import Material
from sph_dem.scheme import SPHDEMScheme, box_planes
from sph_dem.validation import Watchdog, require_positive
from sph_dem.walls import wall_layers

RHO_F, RHO_B, NU, G = 1000.0, 1010.0, 1e-6, 9.81
WIDTH, HEIGHT, D = 0.02, 0.08, 0.002
CENTRES = ((0.00999, 0.072), (0.01, 0.068))
U_REF = 0.05
PREFIX = 'hashemi_2012_dkt_'


def reference(source, particle):
    """(t, v) of the vertical velocity of disk 1 (upper) or 2 (lower)."""
    return read_csv(os.path.join(refdata_dir('dkt_two_particles'),
                                 '%s%s_p%d_velocity_vs_t.csv'
                                 % (PREFIX, source, particle)), sort=True)


class TwoParticlesSettling(SPHDEMApplication):
    case = 'two_particles_settling'

    def add_user_options(self, group):
        group.add_argument('--d-dx', type=float, default=10.0, dest='d_dx',
                           help='Resolution D / dx.')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--density', type=float, default=RHO_B,
                           help='Disk density [kg/m^3].')

    def consume_user_options(self):
        o = self.options
        require_positive('--d-dx', o.d_dx, 'Use e.g. 10 or 16.')
        if o.density <= RHO_F:
            raise ValueError('--density must exceed the fluid density %g '
                             'for the disks to settle, got %r.'
                             % (RHO_F, o.density))
        require_positive('--hdx', o.hdx)
        self.dx = D / o.d_dx
        self.scheme.configure(h0=o.hdx * self.dx)

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['disks'], rho0=RHO_F,
                            c0=10 * U_REF, h0=1.0, nu=NU, u_max=U_REF)

    def configure_scheme(self):
        tf = self.options.final_time or 1.0
        self.scheme.configure_solver(tf=tf, pfreq=10**9,
                                     output_at_times=np.linspace(0, tf, 11))

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)

        disk_insides = [ball(c, 0.5 * D) for c in CENTRES]
        inside = union(disk_insides)
        # No gravity in the fluid: a closed channel of uniform density.
        fluid, wall = still_water_tank(dx, WIDTH, HEIGHT, HEIGHT, o.hdx,
                                       layers, RHO_F, self.scheme.c0, 0.0,
                                       exclude=inside, closed=True)
        coords, ids, masses = [[], []], [], []
        for k, c in enumerate(CENTRES):
            c = np.array(c)
            # On the fluid's lattice, the upper disk shifted with its 10 um
            # offset.
            pts, _ = solid_body(disk_insides[k], c - 0.5 * D,
                                c + 0.5 * D, dx, layers, o.density,
                                origin=(c[0] - CENTRES[1][0], 0.0))
            coords[0].append(pts[0])
            coords[1].append(pts[1])
            ids.append(np.full(pts[0].size, k))
            masses.append(disk_mass_properties(c, 0.5 * D, o.density, 2))
        disks = particle_array('disks', [np.concatenate(c) for c in coords],
                               dx, RHO_F, o.hdx, body_id=np.concatenate(ids))
        add_surface_layer(disks, inside, [disks.x, disks.y], dx)
        self.scheme.setup_properties([fluid, wall, disks])
        contact = BodyContact(
            Material(1e7, 0.3, o.density), radius=[0.5 * D] * 2,
            planes=box_planes((0, 0), (WIDTH, HEIGHT), tank_faces(2)),
            wall_material=Material(1e7, 0.3, o.density), restitution=0.5,
            wall_restitution=0.5, gap=dx, v_max=U_REF)
        self.bodies = self.scheme.make_rigid_bodies(
            disks, mass_properties=masses, contact=contact,
            gravity=(0.0, -(1 - RHO_F / o.density) * G, 0.0))
        self.recorded_bodies = self.bodies
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, HEIGHT + pad)),
            'bodies': ((0.0, 0.0), (WIDTH, HEIGHT))})
        return [fluid, wall, disks, self.bodies.array]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        t = h['t']
        errors, curves = {}, {'history': {'t': t}}
        for k in (1, 2):
            v = h['v'][:, k - 1, 1]
            curves['history']['v%d' % k] = v
            curves['history']['x%d' % k] = h['x'][:, k - 1, 0]
            curves['history']['y%d' % k] = h['x'][:, k - 1, 1]
            for source in ('Hashemi_2012', 'Ng_2021'):
                tr, vr = reference(source, k)
                use = tr <= t[-1]
                errors['v%d_rms_%s_rel' % (k, source)] = rms(
                    np.interp(tr[use], t, v) - vr[use]) / np.abs(vr).max()
        gap = np.linalg.norm(h['x'][:, 0, :2] - h['x'][:, 1, :2], axis=1) - D
        curves['history']['surface_gap'] = gap
        out = self.save_results(errors, curves, dx=self.dx,
                                min_surface_gap=float(gap.min()))
        self._plot(curves['history'])
        print('Two settling disks (D/dx = %g):' % self.options.d_dx,
              {k: '%.3g' % v for k, v in errors.items()})
        return out

    def _plot(self, c):
        fig, ax = self.new_figure(figsize=(5.5, 4))
        for k, colour in ((1, 'r'), (2, 'b')):
            for source, style in (('Hashemi_2012', 'o'), ('Ng_2021', 's')):
                ax.plot(*reference(source, k), colour + style, ms=3,
                        mfc='none', label='disk %d, %s' % (k, source))
            ax.plot(c['t'], c['v%d' % k], colour + '-',
                    label='disk %d, sph_dem' % k)
        ax.set_xlabel('t [s]')
        ax.set_ylabel('vertical velocity [m/s]')
        ax.legend(fontsize=7)
        self.save_figure(fig, 'velocities.png')


if __name__ == '__main__':
    app = TwoParticlesSettling()
    app.run()
