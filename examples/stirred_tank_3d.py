"""Spheres stirred by a bottom impeller in a box tank (3D; issue 5).

Tank: water 0.2 m x 0.2 m in plan, 0.15 m deep, walls 0.2 m high. A
four-bladed impeller (two crossed bars 0.14 m x 2 dx thick, 0.02 m tall,
their bottom 0.01 m above the floor) turns about the vertical axis through
the tank's centre at ``--speed`` tip speed, spun up over 0.3 s from 0.3 s
(:class:`sph_dem.stirrers.RotatingImpeller`). 108 spheres of diameter
D = 0.02 m start at rest in the water as a 6 x 6 x 3 block above the
impeller, 0.1 D beyond the contact gap apart; population 0 is the half with
x below the axis, population 1 the other (``--densities`` gives them
different densities). Particles: E = 1e9 Pa, nu = 0.23, mu = 0.5; walls
E = 69e9 Pa, nu = 0.3 (as in the 2D study). The spheres touch each other,
the floor, the side walls and the impeller through DEM contact
(:class:`sph_dem.body_contact.BodyContact`, contacts in sub-steps of the
fluid step).

Outputs as in ``stirred_tank_mixing.py``: ``results.json`` with the mixing
metrics over time (Lacey index of the two populations on 4 x 3 x 4 cells
over the water, spreads, mean height, suspended fraction, segregation),
the impeller's torque and power, the stability checks (largest overlap,
fluid volume and mass, fluid inside the impeller), ``mixing.png``,
snapshots and ``mixing.gif`` (side and top views).

The runs stop, keeping their outputs, on a NaN, a particle leaving the
tank, an overlap beyond ``--max-overlap`` (1 % of R), a fluid volume
change beyond 1 % or fluid inside the impeller.

Kernel: Wendland C2 (PySPH's ``WendlandQuintic``) with h = 1.3 dx, whose
support (2.6 dx) holds about 85 neighbours in 3D, against about 195 for the
quintic spline at h = 1.2 dx, the kernel of the 2D examples. The
safeguard's range is 0.75 dx at any ``--hdx`` (``repulsion`` = 0.75 / hdx
of h) unless ``--repulsion`` sets it. Per simulated second it runs 1.96
times faster than the quintic spline, and the cube entry of
``cube_water_entry_3d.py`` at the same resolution falls the same to
0.04 mm over its first 0.1 s; the two were not compared once the impeller
turns (docs/stirred_tank.md). ``--kernel QuinticSpline --hdx 1.2`` runs
the quintic spline.

Cost: D/dx = 4 (dx = 5 mm) has 74k particles and 31 contact sub-steps a
step (docs/stirred_tank.md). The spheres and the impeller have the
surface form of the no-penetration safeguard; ``--body-guard proximity``
gives them the proximity form, with which the first run was made (its
Lacey index 0.11 higher over the last quarter, 1.2 chance spreads).

    python examples/stirred_tank_3d.py --tf 0.1            # a short check
    python examples/stirred_tank_3d.py --openmp            # 3 s, hours
"""

import numpy as np
from scipy.spatial import cKDTree

from sph_dem.analysis import BodyHistory
from sph_dem.app import StirredTankApplication, draw_disks
from sph_dem.geometry import (add_surface_layer, ball, box_union, jittered,
                              lattice_box, particle_array, round_bodies,
                              solid_body, still_water_tank, tank_faces,
                              union)
from sph_dem.mixing import mixing_series
from sph_dem.scheme import SPHDEMScheme, box_planes
from sph_dem.stirrers import RotatingImpeller
from sph_dem.validation import (Watchdog, require_positive,
                                 require_whole_cells)
from sph_dem.walls import wall_layers

RHO0, G, NU = 1000.0, 9.81, 1e-6
D = 0.02
LX = LZ = 0.2
DEPTH, TANK_HEIGHT = 0.15, 0.2
BLADE = (0.14, 0.02)              # span, height
HUB_HEIGHT = 0.02                 # centre of the blades above the floor
BLOCK = (6, 3, 6)                 # spheres along x, y, z
LACEY = (4, 3, 4)
HDX = 1.3                         # h / dx of the Wendland C2 kernel
GUARD_RANGE = 0.75                # the safeguard's range / dx


class StirredTank3D(StirredTankApplication):
    case = 'stirred_tank_3d'
    record_every = 20
    FINAL_TIME = 3.0

    def add_user_options(self, group):
        group.add_argument('--d-dx', type=float, default=4.0, dest='d_dx',
                           help='Resolution D / dx.')
        self.add_stirred_tank_options(group, speed=0.5, hdx=HDX)

    def consume_user_options(self):
        o = self.options
        require_positive('--d-dx', o.d_dx, 'Use 4 (default) or more.')
        self.consume_stirred_tank_options(D)
        self.dx = D / o.d_dx
        require_whole_cells('--d-dx', o.d_dx, self.dx, (LX, DEPTH,
                            TANK_HEIGHT), 'Use an even number: 4 (default), '
                            '6 or 8.')
        v_max = max(o.speed, np.sqrt(G * DEPTH))
        self.scheme.configure(c0=10 * v_max, h0=o.hdx * self.dx, u_max=v_max,
                              gravity=(0.0, -G, 0.0))
        if o.repulsion is None:
            self.scheme.configure(repulsion=GUARD_RANGE / o.hdx)

    def create_scheme(self):
        # The bodies get the surface form of the safeguard, the scheme's
        # default and the 2D study's; --body-guard proximity runs the form
        # of this tank's first run (docs/stirred_tank.md, "3D").
        return SPHDEMScheme(dim=3, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['spheres', 'impeller'], rho0=RHO0,
                            c0=1.0, h0=1.0, nu=NU, alpha=0.1,
                            kernel='WendlandQuintic')

    def sphere_centres(self):
        """Centres of the block of spheres, each moved by ``--disk-jitter``
        (:func:`sph_dem.geometry.jittered`), and their population."""
        pitch = D + self.dx + 0.1 * D       # 0.1 D beyond the contact gap
        axes = [(np.arange(n) - 0.5 * (n - 1)) * pitch for n in BLOCK]
        x, y, z = np.meshgrid(*axes, indexing='ij')
        bottom = HUB_HEIGHT + 0.5 * BLADE[1] + self.dx + 0.1 * D + 0.5 * D
        centres = np.c_[x.ravel() + 0.5 * LX, y.ravel() - axes[1][0] + bottom,
                        z.ravel() + 0.5 * LZ]
        o = self.options
        return (jittered(centres, o.disk_jitter, o.seed),
                (centres[:, 0] > 0.5 * LX).astype(int))

    def impeller_shape(self):
        """inside(x, y, z) of the impeller (at rest) and its motion."""
        span, height = BLADE
        thick = 2 * self.dx
        c = (0.5 * LX, HUB_HEIGHT, 0.5 * LZ)
        inside = box_union([lattice_box(self.dx, c, (span, height, thick)),
                            lattice_box(self.dx, c, (thick, height, span))])
        motion = RotatingImpeller(self.options.speed / (0.5 * span),
                                  axis=(0.0, 1.0, 0.0), start=0.3, ramp=0.3)
        return inside, motion

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        centres, pop = self.sphere_centres()
        r = 0.5 * D
        imp_inside, motion = self.impeller_shape()

        in_spheres = [ball(c, r) for c in centres]
        fluid, wall = still_water_tank(dx, (LX, LZ), DEPTH, TANK_HEIGHT,
                                       o.hdx, layers, RHO0, self.scheme.c0,
                                       G, exclude=union([imp_inside]
                                                        + in_spheres))
        spheres, masses = round_bodies('spheres', centres,
                                       np.full(len(centres), r),
                                       np.take(self.rho, pop), dx, layers,
                                       RHO0, o.hdx)
        # The spheres' lattices go through their centres, not the fluid's:
        # fluid points just outside a sphere can lie a fraction of a spacing
        # from its outer dummy particles, where the no-penetration safeguard
        # would throw them off. Leave out fluid within its range (by
        # default GUARD_RANGE spacings; --repulsion sets it).
        near, _ = cKDTree(np.c_[spheres.x, spheres.y, spheres.z]).query(
            np.c_[fluid.x, fluid.y, fluid.z])
        guard = self.scheme.repulsion * self.scheme.h0
        fluid.remove_particles(np.nonzero(near < guard)[0])
        span = 0.5 * BLADE[0] + dx
        lo = np.array([0.5 * LX - span, 0.0, 0.5 * LZ - span])
        hi = np.array([0.5 * LX + span, 2 * HUB_HEIGHT, 0.5 * LZ + span])
        imp_xyz, imp_mass = solid_body(imp_inside, lo, hi, dx, layers,
                                       7800.0, origin=(0.0, 0.0, 0.0))
        impeller = particle_array('impeller', imp_xyz, dx, RHO0, o.hdx,
                                  body_id=np.zeros(imp_xyz[0].size, int))
        if self.scheme.surface_guard:
            add_surface_layer(spheres, in_spheres,
                              (spheres.x, spheres.y, spheres.z), dx)
            add_surface_layer(impeller, imp_inside, imp_xyz, dx)
        self.scheme.setup_properties([fluid, wall, spheres, impeller])
        self.make_stirrer(fluid, impeller, 'impeller', imp_mass, motion,
                          imp_inside, imp_xyz)
        planes = box_planes((0, 0, 0), (LX, TANK_HEIGHT, LZ), tank_faces(3))
        self.make_particle_bodies(spheres, 'sphere_bodies', masses,
                                  np.full(len(centres), r), planes,
                                  v_max=max(o.speed, 1.0))
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad, -pad), (LX + pad, 10 * TANK_HEIGHT,
                                           LZ + pad)),
            'sphere_bodies': ((0, 0, 0), (LX, 10 * TANK_HEIGHT, LZ))})
        return [fluid, wall, spheres, impeller, self.bodies.array,
                self.stirrer.array]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        _, pop = self.sphere_centres()
        metrics = mixing_series(h['x'], pop == 1, 0.5 * D, (0, 0, 0),
                                (LX, DEPTH, LZ), LACEY, DEPTH,
                                clearance=0.1 + 2 * self.dx / D,
                                velocities=h['v'],
                                rest_speed=0.05 * np.sqrt(G * D))
        errors = self.save_stirred_tank_results(
            h['t'], metrics, self.impeller_shape()[0], 3)
        colours = np.array(['tab:blue', 'tab:red'])[pop]

        def draw(axes, arrays):
            """Side (x, y) and top (x, z) views: the spheres to scale and
            coloured by population, the impeller black, the water line."""
            b, s = arrays['sphere_bodies'], arrays['impeller']
            for ax, (u, v, label) in zip(axes, ((b.x, b.y, 'side'),
                                               (b.x, b.z, 'top'))):
                draw_disks(ax, u, v, D, colours)
                ax.set_xlim(0, LX)
                ax.set_ylim(0, LZ if label == 'top' else TANK_HEIGHT)
                ax.set_aspect('equal')
                ax.set_title(label, fontsize=8)
            axes[0].plot(s.x, s.y, ',', color='k')
            axes[1].plot(s.x, s.z, ',', color='k')
            axes[0].axhline(DEPTH, color='0.6', lw=0.5)
        self.write_movie(draw, (8, 4.5), n_axes=2)
        return errors


if __name__ == '__main__':
    app = StirredTank3D()
    app.run()
