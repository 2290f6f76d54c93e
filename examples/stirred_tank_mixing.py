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
  (:class:`sph_dem.stirrers.PaddleMotion`). ``--paddle-turn`` moves its
  start and turns to another distance from the walls: with 3 D, the
  paper's, a row of two disks of the size ratio's larger radius between
  its face and a wall is pressed beyond the overlap bound at a turn;
- ``impeller``: two crossed blades 0.11 m x 0.9 m turning about a shaft at
  the tank's centre, 6 D above the bottom, with tip speed ``--speed``
  (:class:`sph_dem.stirrers.RotatingImpeller`).

The stirrer's faces are moved to the nearest cell faces of the fluid
lattice (by at most half a spacing): a face on a row of fluid particle
centres put fluid particles on top of stirrer particles, and they were
pushed into the paddle.

Study axes: ``--density`` (both populations) or ``--densities A,B``
(mixed), ``--size-ratio`` (radius of population 1 over population 0),
``--speed``, ``--stirrer``.

Outputs: PySPH files; ``results.json`` with the time series of the mixing
metrics (:mod:`sph_dem.mixing`: Lacey index of the two populations,
spreads, centre height, suspended fraction,
segregation; the Lacey grid is 10 x 8 cells over the tank up to twice the
height of the interface between the populations at the start), the
stirrer's force, torque and power, and the stability checks (largest
contact overlap / R, fluid volume from density against the start, fluid
mass); for the impeller, the fluid's swirl inside the blades' circle and
its torque on three stretches of the blades at each output, and the disk
nearest the shaft (:func:`sph_dem.analysis.impeller_flow`); snapshots;
``mixing.gif``.

The tank is open at the top unless ``--lid`` closes it there: at 5 m/s
the flip-through jets on the end walls reach 13-16 m/s and overtop walls
of three depths (1.9 s), which ends an open-tank run.

The run stops, keeping its outputs, on a NaN, a particle leaving the tank
(in an open tank, splash may rise above the walls and fall back), an
overlap beyond ``--max-overlap`` (1 % of R), a fluid volume change beyond
1 % or fluid inside the stirrer
(:class:`sph_dem.app.StirredTankApplication`).
Measured cases, cost and the fixes that made them run: docs/stirred_tank.md.

    python examples/stirred_tank_mixing.py --tf 2        # small case
    python examples/stirred_tank_mixing.py --speed 5 --density 2500
    python examples/stirred_tank_mixing.py --stirrer impeller --speed 1 \
        --disk-jitter 1e-4 --seed 1                      # a repeat
"""

import numpy as np

from sph_dem.analysis import BodyHistory, impeller_flow
from sph_dem.app import StirredTankApplication, draw_disks
from sph_dem.geometry import (add_surface_layer, ball, box_union, jittered,
                              lattice_box, particle_array, round_bodies,
                              solid_body, still_water_tank, tank_faces,
                              union)
from sph_dem.materials import Material, worst_squeezed_row
from sph_dem.mixing import mixing_series
from sph_dem.scheme import SPHDEMScheme, box_planes
from sph_dem.stirrers import PaddleMotion, RotatingImpeller
from sph_dem.validation import (Watchdog, require_choice, require_positive,
                                 require_whole_cells)
from sph_dem.walls import wall_layers

RHO0, G, NU = 1000.0, 9.81, 1e-6
D = 0.11
WIDTH, DEPTH = 30 * D, 15 * D
WALL_HEIGHT = 3 * DEPTH
COLUMNS = (9 * D, 15 * D, 21 * D)
PADDLE = (D, 0.75)
BLADE = (0.9, D)
# The impeller's shaft height. Its blade corners sweep down to 0.217 m,
# 0.063 m above a disk lying on the floor with its contact gaps (2 R + 2 dx
# = 0.154 m). With the shaft at 5 D they swept down to 0.107 m and pressed
# such disks into the floor (docs/stirred_tank.md, the impeller at 3 m/s). A
# disk resting on another (2 D + 3 dx = 0.286 m) is still within their
# reach; there only the overlap check guards the contact.
SHAFT_HEIGHT = 6 * D
# Radii [m] between which the impeller's torque is summed: 0-0.3 m,
# 0.3-0.4 m and the ends, 0.4-0.5 m (blade corners at 0.453 m). A disk
# caught between the blades at 0.37 m turned the fluid's torque on 0.3-0.4 m
# from holding the blades back to pushing them on (docs/stirred_tank.md,
# "The 1 m/s impeller's power and a disk caught between its blades").
IMPELLER_BANDS = (0.0, 0.3, 0.4, 0.5)
# Lacey cells: 10 across the tank and 8 up to twice the height of the
# interface between the two populations at the start, so that the start reads
# as segregated (M = 0): 0.33 m x 0.53 m, about 3 x 5 disk diameters. With 54
# disks, 2-3 to an occupied cell, the index jumps by up to 0.3 between
# outputs; results.json also gives its mean over the last quarter of the run.
LACEY = (10, 8)
# A disk slower than this that lies on the floor or on a resting disk is at
# rest: 0.05 sqrt(g D), 5 cm/s (a disk of density 1050 settles at 3.7 cm/s
# in the model's still water, so a disk is also asked for support).
REST_SPEED = 0.05 * np.sqrt(G * D)


class StirredTankMixing(StirredTankApplication):
    case = 'stirred_tank_mixing'
    record_every = 20
    FINAL_TIME = 11.0

    def add_user_options(self, group):
        group.add_argument('--d-dx', type=float, default=5.0, dest='d_dx',
                           help='Resolution D / dx.')
        group.add_argument('--stirrer', default='paddle',
                           help='paddle or impeller.')
        group.add_argument('--size-ratio', type=float, default=1.0,
                           dest='size_ratio',
                           help='Radius of the upper blocks over the lower.')
        group.add_argument('--c0', type=float, default=None,
                           help='Artificial sound speed [m/s] (default: 10 '
                           'times the larger of the stirrer speed and the '
                           'disks\' entry speed). At 5 m/s the jets reach '
                           '15 m/s, and 50 m/s let a slam compress the fluid '
                           'by 1 %%. The artificial viscosity, alpha h c0 / 8, '
                           'grows with c0: lower --alpha in proportion to keep '
                           'the model fluid (the study: c0 100, alpha 0.0416).')
        group.add_argument('--paddle-turn', type=float, default=3.0,
                           dest='paddle_turn',
                           help='Distance of the paddle\'s centre from the '
                           'wall at its start and its turns, in D (3, the '
                           'paper\'s, leaves its face 2.5 D from the wall).')
        group.add_argument('--lid', action='store_true', default=False,
                           help='Close the tank at the top of its walls (for '
                           'fast stirrers, whose jets overtop the walls).')
        self.add_stirred_tank_options(group)

    def consume_user_options(self):
        o = self.options
        require_positive('--d-dx', o.d_dx, 'Use 5 (small) to 10.')
        require_choice('--stirrer', o.stirrer, ('paddle', 'impeller'))
        require_positive('--size-ratio', o.size_ratio)
        # The paddle clear of the wall, and of the left column's lower
        # block (from 9 D - pitch - D / 2, about 7.2 D) at its start.
        if not 1.0 <= o.paddle_turn <= 6.0:
            raise ValueError('--paddle-turn must be from 1 (the paddle\'s '
                             'face half a D from the wall) to 6 (clear of '
                             'the disks\' left column) D, got %g.'
                             % o.paddle_turn)
        self.consume_stirred_tank_options(D)
        self.dx = D / o.d_dx
        require_whole_cells('--d-dx', o.d_dx, self.dx, (WIDTH, DEPTH,
                            WALL_HEIGHT), 'Use a whole number: 5 (default) '
                            'to 10.')
        # The upper blocks' disks at least two spacings across, and those
        # blocks a gap apart from column to column: 6 D - 2 (3 r1 + gap)
        # >= gap, so r1 <= D - gap / 2.
        low, high = 2.0 / o.d_dx, 2.0 - self.gap() / D
        if not low <= o.size_ratio <= high:
            raise ValueError(
                '--size-ratio must be from %.3g (disks two spacings across) '
                'to %.3g (the upper blocks of neighbouring columns a gap '
                'apart) at --d-dx %g, got %g.' % (low, high, o.d_dx,
                                                  o.size_ratio))
        # The disks fall onto the water from up to about 8 D above it, at
        # up to sqrt(2 g 8 D) = 4.16 m/s, faster than the long waves of the
        # tank, sqrt(g depth) = 4.02 m/s.
        v_max = max(o.speed, np.sqrt(2 * G * 8 * D))
        if o.c0 is not None:
            require_positive('--c0', o.c0)
        c0 = o.c0 or 10 * v_max
        self.scheme.configure(c0=c0, h0=o.hdx * self.dx, u_max=v_max,
                              gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        # The scheme's surface safeguard at the bodies, the study's form;
        # --body-guard proximity runs the form of its first runs (the two
        # compared in docs/stirred_tank.md, automate.StirredTankSafeguard).
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['disks', 'stirrer'], rho0=RHO0,
                            c0=1.0, h0=1.0, nu=NU, alpha=0.1)

    # ------------------------------------------------------------------
    def radii(self):
        r0 = 0.5 * D
        return r0, r0 * self.options.size_ratio

    def gap(self):
        return 0.1 * D + self.dx    # 0.1 D beyond the contact gap

    def interface_height(self):
        """Height of the boundary between the blocks at the start."""
        return DEPTH + 0.5 * D + 3 * (2 * self.radii()[0] + self.gap())

    def disk_centres(self):
        """Centres and population (0 lower, 1 upper) of the 54 disks, each
        centre moved by ``--disk-jitter`` (:func:`sph_dem.geometry.
        jittered`)."""
        r0, r1 = self.radii()
        centres, population = [], []
        gap = self.gap()
        for xc in COLUMNS:
            y = DEPTH + 0.5 * D
            for pop, r in ((0, r0), (1, r1)):
                pitch = 2 * r + gap
                for row in range(3):
                    for col in (-1, 0, 1):
                        centres.append((xc + col * pitch, y + r + row * pitch))
                        population.append(pop)
                y += 3 * pitch
        o = self.options
        return jittered(centres, o.disk_jitter, o.seed), np.array(population)

    def stirrer_shape(self):
        """inside(x, y) of the stirrer, its centre, its motion and the
        lattice boxes it is made of."""
        o = self.options
        if o.stirrer == 'paddle':
            boxes = [lattice_box(self.dx, (o.paddle_turn * D, DEPTH),
                                 PADDLE)]
        else:
            c = (0.5 * WIDTH, SHAFT_HEIGHT)
            boxes = [lattice_box(self.dx, c, BLADE),
                     lattice_box(self.dx, c, BLADE[::-1])]
        inside = box_union(boxes)
        centre = 0.5 * (boxes[0][0] + boxes[0][1])
        if o.stirrer == 'paddle':
            motion = PaddleMotion(o.speed, centre[0],
                                  WIDTH - o.paddle_turn * D, start=1.0,
                                  ramp=0.2)
        else:
            motion = RotatingImpeller(o.speed / (0.5 * BLADE[0]), start=1.0,
                                      ramp=1.0)
        return inside, centre, motion, boxes

    def clearances_at_the_turns(self):
        """Distance from the paddle's face to the wall at its left turn (its
        start, moved onto the lattice) and at its right turn."""
        _, centre, motion, boxes = self.stirrer_shape()
        (lo, hi), = boxes
        turn = centre[0] + motion.direction * motion.length
        return lo[0], WIDTH - (turn + 0.5 * (hi[0] - lo[0]))

    def squeeze_at_the_turns(self):
        """How deep the worst row of disks that can form between the
        paddle's face at either turn and the wall is pressed beyond the
        contact gap, over the radius there, and that row's radii (the
        prescribed paddle squeezes such a row whatever the force;
        materials.worst_squeezed_row)."""
        return max(worst_squeezed_row(set(self.radii()), clearance, self.dx,
                                      Material(**self.PARTICLE),
                                      Material(**self.WALL))
                   for clearance in self.clearances_at_the_turns())

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        centres, pop = self.disk_centres()
        radius = np.where(pop == 0, *self.radii())
        stir_inside, _, motion, boxes = self.stirrer_shape()
        squeeze, row = self.squeeze_at_the_turns() \
            if o.stirrer == 'paddle' else (0.0, ())
        if squeeze > o.max_overlap:
            print('sph_dem: warning: a row of disks of radii %s m at the '
                  'paddle\'s turn would be pressed %.1f %% of R beyond '
                  'the contact gap (bound %g %%, --max-overlap); the run '
                  'stops if such a row forms (--paddle-turn, '
                  'docs/stirred_tank.md).'
                  % (', '.join('%g' % r for r in row), 100 * squeeze,
                     100 * o.max_overlap))

        in_disks = [ball(c, r) for c, r in zip(centres, radius)]
        fluid, wall = still_water_tank(dx, WIDTH, DEPTH, WALL_HEIGHT, o.hdx,
                                       layers, RHO0, self.scheme.c0, G,
                                       exclude=union([stir_inside] + in_disks),
                                       closed=o.lid)
        # Disks: dummy layers on lattices through their own centres, with
        # the mass of the fill the fluid sees (else density 1050 floats).
        disks, masses = round_bodies('disks', centres, radius,
                                     np.take(self.rho, pop), dx, layers,
                                     RHO0, o.hdx)
        st_xy, st_mass = solid_body(stir_inside, np.min(boxes, axis=(0, 1)),
                                    np.max(boxes, axis=(0, 1)), dx, layers,
                                    7800.0, origin=(0.0, 0.0))
        stirrer = particle_array('stirrer', st_xy, dx, RHO0, o.hdx,
                                 body_id=np.zeros(st_xy[0].size, int))
        if self.scheme.surface_guard:
            add_surface_layer(disks, in_disks, (disks.x, disks.y), dx)
            add_surface_layer(stirrer, stir_inside, st_xy, dx)
        self.scheme.setup_properties([fluid, wall, disks, stirrer])
        self.make_stirrer(fluid, stirrer, 'stirrer', st_mass, motion,
                          stir_inside, st_xy)
        planes = box_planes((0, 0), (WIDTH, WALL_HEIGHT),
                            tank_faces(2, lid=o.lid))
        self.make_particle_bodies(disks, 'disk_bodies', masses, radius,
                                  planes, v_max=max(o.speed, 4.0))
        # Without a lid, splash may rise above the walls and fall back (at
        # 3 m/s a jet ran up the right wall past its top at 4.6 m/s): only
        # the sides and the floor bound the tank.
        pad = 0.5 * dx
        top = WALL_HEIGHT + pad if o.lid else 20 * DEPTH
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, top)),
            'disk_bodies': ((0, 0), (WIDTH, top))})
        return [fluid, wall, disks, stirrer, self.bodies.array,
                self.stirrer.array]

    # ------------------------------------------------------------------
    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        _, pop = self.disk_centres()
        radius = np.where(pop == 0, *self.radii())
        metrics = mixing_series(
            h['x'][:, :, :2], pop == 1, radius, (0, 0),
            (WIDTH, 2 * self.interface_height()), LACEY, DEPTH,
            clearance=0.1 + self.dx / radius.min(),
            velocities=h['v'][:, :, :2], rest_speed=REST_SPEED)
        impeller = {'impeller': impeller_flow(
            self.output_dir, self.fname, 0.5 * BLADE[0], IMPELLER_BANDS)} \
            if self.options.stirrer == 'impeller' else {}
        errors = self.save_stirred_tank_results(
            h['t'], metrics, self.stirrer_shape()[0], 2, curves=impeller)
        colours = np.array(['tab:blue', 'tab:red'])[pop]

        def draw(axes, arrays):
            """Fluid as dots, the stirrer black, the disks to scale and
            coloured by population (blue lower, red upper block)."""
            ax = axes[0]
            f, s, b = (arrays[k] for k in ('fluid', 'stirrer', 'disk_bodies'))
            ax.plot(f.x, f.y, ',', color='0.6')
            ax.plot(s.x, s.y, 's', ms=1, color='k')
            draw_disks(ax, b.x, b.y, 2 * radius, colours)
            ax.set_xlim(0, WIDTH)
            ax.set_ylim(0, 2 * DEPTH)
            ax.set_aspect('equal')
        self.write_movie(draw, (5, 5.4))
        return errors


if __name__ == '__main__':
    app = StirredTankMixing()
    app.run()
