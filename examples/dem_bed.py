"""A dense bed: spheres (disks in 2D) poured into a box under gravity.

``--n`` glass spheres of radius 5 mm (E = 5e10 Pa, nu = 0.25, rho = 2500
kg/m^3, restitution 0.5, friction 0.5 with each other and the walls) start
on a loose, jittered lattice (spacing 2.1 R) above the floor of a closed box
of plane walls and settle. (In 2D the disks have unit depth, so they are
heavy for the point-contact Hertz law; softer grains or higher drops give
overlaps above 1 % of R there, as the Hertz closed form predicts.) Checked
every ``--check-every`` steps (200) over the whole run: finite values, no
sphere leaves the box, the largest sphere-sphere and sphere-wall overlap
(at most 1 % of the radius), and that the bed comes to rest (largest speed
below 1 % of sqrt(g R) at the end).

    python examples/dem_bed.py [--dim 2] [--n 500] [--tf 0.6]
"""

import numpy as np
from scipy.spatial import cKDTree

from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import sphere_array
from sph_dem.materials import Material
from sph_dem.scheme import ContactModel, SPHDEMScheme, box_planes
from sph_dem.validation import Watchdog, require_choice, require_positive

R, G = 5e-3, 9.81
GRAIN = Material(E=5e10, nu=0.25, rho=2500.0)
SPACING = 2.1 * R       # lattice spacing of the initial loose packing


class Bed(SPHDEMApplication):
    case = 'dem_bed'

    def add_user_options(self, group):
        group.add_argument('--dim', type=int, default=3, help='2 or 3.')
        group.add_argument('--n', type=int, default=500,
                           help='Number of spheres.')
        group.add_argument('--check-every', type=int, default=200,
                           dest='check_every',
                           help='Steps between overlap and energy checks.')

    def consume_user_options(self):
        o = self.options
        require_choice('--dim', o.dim, (2, 3))
        require_positive('--n', o.n)
        require_positive('--check-every', o.check_every)
        # A wide, shallow lattice: 10 layers of disks, 5 layers of spheres.
        self.layers = 10 if o.dim == 2 else 5
        self.columns = int(np.ceil((o.n / self.layers) ** (1 / (o.dim - 1))))
        self.width = self.columns * SPACING
        self.height = (self.layers + 1) * SPACING
        # The top layer falls by the gaps of all the layers below it.
        drop = self.layers * (SPACING - 2 * R)
        lo = [0.0] * o.dim
        hi = [self.width] * o.dim
        hi[1] = 2 * self.height
        planes = box_planes(lo, hi, [side + axis for axis in 'xyz'[:o.dim]
                                     for side in '-+'])
        self.box = (lo, hi)
        self.scheme.configure(dim=o.dim, gravity=(0.0, -G, 0.0),
                              contact=ContactModel(
            restitution=0.5, friction=0.5, wall_restitution=0.5,
            wall_friction=0.5, wall_material=GRAIN, planes=tuple(planes),
            v_max=np.sqrt(2 * G * drop) + 0.1))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, spheres=['grains'], contact=ContactModel(),
                            kernel='CubicSpline')

    def configure_scheme(self):
        self.scheme.configure_solver(tf=0.6, pfreq=10**9)

    def create_particles(self):
        o = self.options
        rng = np.random.default_rng(1)
        idx = np.indices([self.columns] * (o.dim - 1) + [self.layers])
        idx = idx.reshape(o.dim, -1)[:, :o.n]
        horizontal = (idx[:-1] + 0.5) * SPACING
        vertical = (idx[-1] + 0.5) * SPACING + R
        centres = [horizontal[0], vertical] + list(horizontal[1:])
        centres = [c + rng.uniform(-0.05, 0.05, c.size) * R for c in centres]
        velocities = {k: rng.uniform(-0.05, 0.05, o.n)
                      for k in 'uvw'[:o.dim]}
        pa = sphere_array('grains', centres, R, GRAIN, o.dim, **velocities)
        self.scheme.setup_properties([pa])
        lo, hi = self.box
        self.watchdog = Watchdog({'grains': (lo, hi)})
        self.history = {'t': [], 'kinetic_energy': [], 'max_speed': [],
                        'overlap_pair': [], 'overlap_wall': []}
        return [pa]

    def post_step(self, solver):
        super().post_step(solver)
        if solver.count % self.options.check_every:
            return
        pa = self.particles[0]
        real = pa.tag == 0
        xyz = np.c_[[pa.get(a)[real] for a in 'xyz'[:self.options.dim]]].T
        pairs = cKDTree(xyz).query_pairs(2 * R, output_type='ndarray')
        gap = np.linalg.norm(xyz[pairs[:, 0]] - xyz[pairs[:, 1]], axis=1) \
            if len(pairs) else np.array([2 * R])
        lo, hi = self.box
        wall = max(np.max(R - (xyz - np.array(lo))), np.max(R - (np.array(hi)
                                                                - xyz)))
        speed2 = (pa.u ** 2 + pa.v ** 2 + pa.w ** 2)[real]
        h = self.history
        h['t'].append(self.state_time(solver))
        h['kinetic_energy'].append(float(np.sum(0.5 * pa.m[real] * speed2)))
        h['max_speed'].append(float(np.sqrt(speed2.max())))
        h['overlap_pair'].append(float(2 * R - gap.min()))
        h['overlap_wall'].append(float(wall))

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = self.step_history()
        rest = float(h['max_speed'][-1] / np.sqrt(G * R))
        summary = {
            'n_spheres': self.options.n, 'dim': self.options.dim,
            'overlap_pair_max_over_R': float(h['overlap_pair'].max() / R),
            'overlap_wall_max_over_R': float(h['overlap_wall'].max() / R),
            'final_max_speed_over_sqrt_gR': rest,
            'at_rest': rest < 0.01}
        errors = {'overlap_max_over_R': max(
            summary['overlap_pair_max_over_R'],
            summary['overlap_wall_max_over_R'])}
        out = self.save_results(errors, {'history': h}, stability=summary)
        self._plot(h)
        print('Bed (%dD, %d spheres): %s' % (self.options.dim, self.options.n,
                                              summary))
        return out

    def _plot(self, h):
        fig, ax = self.new_figure(figsize=(5, 4))
        ax.semilogy(h['t'], h['max_speed'] / np.sqrt(G * R), 'b-',
                    label=r'max speed / $\sqrt{gR}$')
        ax.semilogy(h['t'], np.maximum(h['overlap_pair'], 1e-12) / R, 'r-',
                    label='max overlap / R (spheres)')
        ax.semilogy(h['t'], np.maximum(h['overlap_wall'], 1e-12) / R, 'm-',
                    label='max overlap / R (walls)')
        ax.axhline(0.01, color='k', ls='--', lw=1)
        ax.set_xlabel('t [s]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'bed.png')


if __name__ == '__main__':
    app = Bed()
    app.run()
