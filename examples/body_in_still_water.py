"""A rigid body in water at rest: buoyancy, and nothing else (2D).

A square (or disk) of side (diameter) D and density ratio rho_b / rho_f
is released at rest, centred at mid-depth in a tank of still water that
starts from the hydrostatic density. The body is held still for the first
``--settle`` seconds while the start-up pressure waves of the tank die
down, then released (released at once, the neutral body picks up about
1.5e-3 m/s from them and drifts by 0.016 D in 1 s; after 0.3 s of
settling 0.012 D, after 1 s 0.009 D, at D/dx = 8). Artificial viscosity
alpha = 0.1 damps those waves. Checked: the fluid force on the
body against Archimedes, rho_f g V (V the body's lattice fill,
sph_dem.geometry.round_body), over the second half of the run; a neutrally
buoyant body must stay put (drift of its centre after release, / D) and,
being symmetric and torque-free, must not start turning (largest angle).

With ``--ratio`` far from 1 the body rises to the surface or sinks to the
bottom, where it meets the walls through DEM contact
(:class:`sph_dem.body_contact.BodyContact`); ``--on-bottom`` starts it
resting on the bottom. These are the extreme cases of docs/stability.md:
the run must stay finite, no fluid particle may end up inside the body
(``fluid_inside_body``, counted at every output) and the body must stay in
the tank.

    python examples/body_in_still_water.py                  # neutral square
    python examples/body_in_still_water.py --ratio 10 --shape disk
"""

import numpy as np

from sph_dem.analysis import BodyHistory, fluid_inside_body
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import (body_members, round_body, shrunk, solid_body,
                              still_water_tank, tank_faces)
from sph_dem.body_contact import BodyContact
from sph_dem.materials import Material
from sph_dem.scheme import SPHDEMScheme, box_planes
from sph_dem.validation import (Watchdog, require_choice,
                                require_non_negative, require_positive)
from sph_dem.walls import wall_layers

RHO0, G = 1000.0, 9.81
WIDTH = DEPTH = 0.5
SIDE = 0.1
# Contact gap between body and walls, in spacings: with one, a body of ten
# times the water density landing on the bottom pushed two fluid particles
# half a spacing into the wall; with two the film holds.
GAP = 2


class BodyInStillWater(SPHDEMApplication):
    case = 'body_in_still_water'

    def add_user_options(self, group):
        group.add_argument('--dx', type=float, default=0.0125,
                           help='Particle spacing [m] (D/dx = 8 default).')
        group.add_argument('--ratio', type=float, default=1.0,
                           help='Body to fluid density ratio.')
        group.add_argument('--shape', default='square',
                           help='square or disk.')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')
        group.add_argument('--settle', type=float, default=1.0,
                           help='Time the body is held still [s].')
        group.add_argument('--E', type=float, default=1e9,
                           help="Body Young's modulus [Pa] for its contacts.")
        group.add_argument('--single-rate', action='store_true',
                           dest='single_rate', default=False,
                           help='Shrink the whole step to the contact step '
                           'instead of sub-stepping the contacts.')
        group.add_argument('--on-bottom', action='store_true',
                           dest='on_bottom', default=False,
                           help='Start the body resting on the bottom.')

    def consume_user_options(self):
        o = self.options
        require_positive('--dx', o.dx, 'Use e.g. --dx 0.0125.')
        require_positive('--ratio', o.ratio)
        require_choice('--shape', o.shape, ('square', 'disk'))
        require_non_negative('--settle', o.settle)
        require_positive('--E', o.E)
        require_positive('--hdx', o.hdx)
        self.scheme.configure(c0=10.0 * np.sqrt(2 * G * DEPTH),
                              h0=o.hdx * o.dx, gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['body'], rho0=RHO0, c0=1.0,
                            h0=1.0, nu=1e-6, alpha=0.1)

    def configure_scheme(self):
        o = self.options
        tf = o.final_time or o.settle + 1.0
        self.scheme.configure_solver(tf=tf, pfreq=10**9,
                                     output_at_times=np.arange(0.1, tf, 0.1))

    def centre(self):
        # On the bottom: resting a contact gap above it.
        return 0.5 * WIDTH, (0.5 * SIDE + GAP * self.options.dx
                             if self.options.on_bottom else 0.5 * DEPTH)

    def inside(self, x, y):
        """In the body at its start."""
        cx, cy = self.centre()
        half = 0.5 * SIDE
        if self.options.shape == 'square':
            return (np.abs(x - cx) < half) & (np.abs(y - cy) < half)
        return (x - cx) ** 2 + (y - cy) ** 2 < half ** 2

    def body(self, layers):
        """Dummy particles and mass properties, on the fluid's lattice; a
        disk's are those of its lattice fill, the body the fluid sees
        (sph_dem.geometry.round_body)."""
        o = self.options
        c = np.array(self.centre())
        if o.shape == 'disk':
            return round_body(c, 0.5 * SIDE, o.dx, layers, o.ratio * RHO0,
                              origin=(0.0, 0.0))
        return solid_body(self.inside, c - 0.5 * SIDE, c + 0.5 * SIDE, o.dx,
                          layers, o.ratio * RHO0, origin=(0.0, 0.0))

    def body_volume(self):
        """The volume the fluid's buoyancy acts on: the body's fill."""
        layers = wall_layers(self.scheme.get_kernel(), self.options.hdx)
        return self.body(layers)[1].mass / (self.options.ratio * RHO0)

    def create_particles(self):
        o = self.options
        dx, layers = o.dx, wall_layers(self.scheme.get_kernel(), o.hdx)
        fluid, wall = still_water_tank(dx, WIDTH, DEPTH, 1.2 * DEPTH, o.hdx,
                                       layers, RHO0, self.scheme.c0, G,
                                       exclude=self.inside)
        body_xy, mass = self.body(layers)
        body = body_members('body', body_xy, dx, RHO0, o.hdx, self.inside)
        self.scheme.setup_properties([fluid, wall, body])
        contact = BodyContact(
            Material(o.E, 0.3, o.ratio * RHO0),
            radius=[0.5 * SIDE] if o.shape == 'disk' else None,
            planes=box_planes((0, 0), (WIDTH, 1.2 * DEPTH), tank_faces(2)),
            wall_material=Material(69e9, 0.3, 2700.0), restitution=0.5,
            wall_restitution=0.5, point_radius=0.5 * dx, gap=GAP * dx)
        self.bodies = self.scheme.make_rigid_bodies(
            body, mass_properties=[mass], contact=contact,
            contact_substeps=not o.single_rate)
        self.bodies.prescribe(0, lambda t: (
            (0, 0, 0), (0, 0, 0)) if t < o.settle else None)
        self.recorded_bodies = self.bodies
        # A fluid particle more than half a spacing into a wall has escaped
        # (a jet from under a landing body grazes the wall by 1 % of dx).
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, DEPTH * 2)),
            'bodies': ((0.0, 0.0), (WIDTH, DEPTH * 2))})
        return [fluid, wall, body, self.bodies.array]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = BodyHistory.load(self.body_history_file)
        t = h['t']
        late = t >= 0.5 * t[-1]
        buoyancy = RHO0 * G * self.body_volume()
        fy = h['F_members'][:, 0, 1]
        free = t >= min(self.options.settle, t[-1])   # after release
        x = h['x'][:, 0, :2]
        angle = np.concatenate([[0.0], np.cumsum(
            0.5 * (h['omega'][1:, 0, 2] + h['omega'][:-1, 0, 2]) *
            np.diff(t))])
        errors = {
            'final_height_over_D': float(x[-1, 1] / SIDE),
            'final_vertical_velocity': float(h['v'][-1, 0, 1]),
            'fluid_inside_body': fluid_inside_body(
                self.output_dir, self.fname,
                shrunk(self.inside, 0.5 * self.options.dx, 2),
                self.centre() + (0.0,)),
            'buoyancy_rel': abs(np.mean(fy[late]) / buoyancy - 1.0),
            'drift_over_D': float(np.max(np.linalg.norm(
                x[free] - x[free][0], axis=1)) / SIDE),
            'max_angle_rad': float(np.max(np.abs(angle))),
        }
        curves = {'history': {'t': t, 'fluid_force_y': fy,
                              'buoyancy': np.full(t.size, buoyancy),
                              'x_cm': x[:, 0], 'y_cm': x[:, 1],
                              'angle': angle}}
        contact = getattr(getattr(self, 'bodies', None), 'contact', None)
        extra = {} if contact is None else {
            'largest_contact_overlap_over_radius': contact.largest_overlap,
            'contact_substeps': self.bodies.substeps}
        out = self.save_results(errors, curves, **extra)
        print('Body in still water:', {k: '%.3g' % v
                                       for k, v in errors.items()})
        return out


if __name__ == '__main__':
    app = BodyInStillWater()
    app.run()
