"""A 2D wedge entering calm water, free-falling or at constant speed.

Wedge: breadth 1.2 m, deadrise 25 degrees, mass 94 kg per unit depth,
keel touching the free surface at t = 0 with a downward speed of 5.05 m/s
(Sun et al. 2015; experiment of Yettou et al.). Tank 3 m wide, 1.5 m of
water; no viscosity, delta-SPH diffusion, artificial viscosity alpha = 0.05,
c0 = 10 x 5.05 m/s; to 40 ms.

The force oscillates about its mean with the acoustic period of the
artificial sound speed (about 1.5 ms; alpha = 0.05 takes the RMS against
Sun et al.'s force from 30 % to 21 % at dx = 10 mm, where alpha = 0 gives
the speed 1.9 % from BEM and 0.05 gives 1.3 %). The errors are given for the
raw force and for its 2 ms running mean.

- ``--mode free`` (default): the wedge is decelerated by the water. Its
  downward speed is compared with the experiment (Yettou et al.), the BEM
  solution (Zhao & Faltinsen 1993) and SPH (Sun et al. 2015, dx = 2.5 mm),
  and the vertical fluid force with Sun et al.'s SPH; RMS errors relative
  to the entry speed and to the peak SPH force.
- ``--mode forced``: the wedge keeps 5.05 m/s (prescribed motion). The
  slamming force is compared with Wagner's flat-plate theory, F = rho pi
  (pi / (2 tan beta))^2 V^3 t, which over-predicts it, and von Karman's,
  F = rho pi V^3 t / tan^2 beta (no pile-up), which under-predicts it.

In both modes the pressure along the wedge face is recorded at the output
times.

    python examples/wedge_entry.py                     # dx = 10 mm
    python examples/wedge_entry.py --mode forced --dx 0.005
"""

import os

import numpy as np

from sph_dem.analysis import (BodyHistory, load_output, output_files,
                              read_csv, refdata_dir, rms)
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import body_members, solid_body, still_water_tank
from sph_dem.rigid_body import MassProperties
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import Watchdog, require_choice, require_positive
from sph_dem.walls import wall_layers

RHO0, G = 1000.0, 9.81
BREADTH, DEADRISE, MASS, V0 = 1.2, np.radians(25.0), 94.0, 5.05
HEIGHT = 0.5 * BREADTH * np.tan(DEADRISE)
KEEL_TO_CENTRE = 2.0 / 3.0 * HEIGHT     # centroid of the triangle
WIDTH, DEPTH = 3.0, 1.5
PREFIX = 'sun_2015_2d_water_wedge_entry_'
REFS = {'experiment': 'experimental_Yettou_2016_velocity_data.csv',
        'BEM': 'BEM_Zhao_Faltinsen_1993_velocity_data.csv',
        'SPH': 'SPH_2_5_mm_Sun_2015_velocity_data.csv',
        'SPH force': 'SPH_2_5_mm_Sun_2015_force_data.csv'}


def reference(name):
    """(t [s], value) of a reference curve, sorted by time."""
    t, y = read_csv(os.path.join(refdata_dir('wedge_entry'),
                                 PREFIX + REFS[name]), sort=True)
    return 1e-3 * t, y


def running_mean(t, f, window):
    """Mean of f(t) over the centred window (shrunk at the ends)."""
    out = np.empty_like(f)
    for i, ti in enumerate(t):
        near = np.abs(t - ti) <= 0.5 * window
        out[i] = f[near].mean()
    return out


def wagner_force(t, v=V0):
    return RHO0 * np.pi * (np.pi / (2 * np.tan(DEADRISE))) ** 2 * v ** 3 * t


def von_karman_force(t, v=V0):
    return RHO0 * np.pi * v ** 3 * t / np.tan(DEADRISE) ** 2


class WedgeEntry(SPHDEMApplication):
    case = 'wedge_entry'
    record_every = 2

    def add_user_options(self, group):
        group.add_argument('--dx', type=float, default=0.01,
                           help='Particle spacing [m].')
        group.add_argument('--mode', default='free',
                           help='free (falling) or forced (constant speed).')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')

    def consume_user_options(self):
        o = self.options
        require_positive('--dx', o.dx, 'Use e.g. --dx 0.01.')
        require_choice('--mode', o.mode, ('free', 'forced'))
        require_positive('--hdx', o.hdx)
        self.scheme.configure(c0=10 * V0, h0=o.hdx * o.dx, u_max=V0,
                              gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['wedge'], rho0=RHO0, c0=1.0,
                            h0=1.0, nu=0.0, alpha=0.05)

    def configure_scheme(self):
        tf = self.options.final_time or 0.04
        self.scheme.configure_solver(tf=tf, pfreq=10**9,
                                     output_at_times=np.linspace(0, tf, 9))

    def create_particles(self):
        o, dx = self.options, self.options.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        fluid, wall = still_water_tank(dx, WIDTH, DEPTH, DEPTH + 0.3,
                                       o.hdx, layers, RHO0, self.scheme.c0,
                                       G)
        keel = np.array([0.5 * WIDTH, DEPTH])

        def inside(x, y):
            return ((y > keel[1] + np.abs(x - keel[0]) * np.tan(DEADRISE)) &
                    (y < keel[1] + HEIGHT))
        xy, solid = solid_body(inside, keel - (0.5 * BREADTH, 0.0),
                               keel + (0.5 * BREADTH, HEIGHT), dx, layers,
                               1.0, origin=(0.0, 0.0))
        # The wedge's mass is given, not its density: scale the solid's.
        scale = MASS / solid.mass
        mass = MassProperties(MASS, solid.centre, scale * solid.inertia)
        wedge = body_members('wedge', xy, dx, RHO0, o.hdx, inside)
        self.scheme.setup_properties([fluid, wall, wedge])
        wedge.v[:] = -V0
        self.bodies = self.scheme.make_rigid_bodies(wedge,
                                                    mass_properties=[mass])
        if o.mode == 'forced':
            self.bodies.prescribe(0, lambda t: ((0.0, -V0, 0.0),
                                                (0.0, 0.0, 0.0)))
        self.recorded_bodies = self.bodies
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, DEPTH + 5 * HEIGHT)),
            'bodies': ((0.0, 0.0), (WIDTH, DEPTH + HEIGHT))})
        return [fluid, wall, wedge, self.bodies.array]

    def face_pressure(self):
        """{t: (distance along the face from the keel, p)} of the dummy
        particles of the outer layer of the wedge's faces."""
        out = {}
        for fname in output_files(self.output_dir, self.fname)[1:]:
            arrays, data = load_output(fname)
            w, b = arrays['wedge'], arrays['bodies']
            keel_y = b.y[0] - KEEL_TO_CENTRE
            s = np.hypot(w.x - b.x[0], w.y - keel_y)
            depth_in = (w.y - keel_y) * np.cos(DEADRISE) - \
                np.abs(w.x - b.x[0]) * np.sin(DEADRISE)
            face = depth_in < self.options.dx
            order = np.argsort(s[face])
            out['%.4f' % float(data['t'])] = {
                's': s[face][order], 'p': w.p[face][order]}
        return out

    def post_process(self, info_fname):
        self.read_info(info_fname)
        o = self.options
        h = BodyHistory.load(self.body_history_file)
        t = h['t']
        speed = -h['v'][:, 0, 1]
        force = h['F_members'][:, 0, 1]
        curves = {'history': {'t': t, 'speed': speed, 'force': force},
                  'face_pressure': self.face_pressure()}
        if o.mode == 'free':
            errors = {}
            for name in ('experiment', 'BEM', 'SPH'):
                tr, vr = reference(name)
                use = tr <= t[-1]
                errors['speed_rms_%s_rel' % name] = rms(
                    np.interp(tr[use], t, speed) - vr[use]) / V0
            tf_, fr = reference('SPH force')
            use = tf_ <= t[-1]
            for key, f in (('', force), ('_2ms_mean', running_mean(
                    t, force, 0.002))):
                errors['force_rms_SPH_rel' + key] = rms(
                    np.interp(tf_[use], t, f) - fr[use]) / fr.max()
        else:
            early = (t > 0.002) & (t <= 0.01)
            errors = {
                'force_over_wagner': float(np.mean(force[early] /
                                                   wagner_force(t[early]))),
                'force_over_von_karman': float(np.mean(
                    force[early] / von_karman_force(t[early]))),
            }
        out = self.save_results(errors, curves, dx=o.dx, mode=o.mode)
        self._plot(t, speed, force)
        print('Wedge entry (%s, dx = %g):' % (o.mode, o.dx),
              {k: '%.3g' % v for k, v in errors.items()})
        return out

    def _plot(self, t, speed, force):
        o = self.options
        ms = 1e3 * t
        label = 'sph_dem, dx = %g mm' % (1e3 * o.dx)
        if o.mode == 'free':
            fig, (a1, a2) = self.new_figure(1, 2, figsize=(10, 4))
            for name, style in (('experiment', 'ko'), ('BEM', 'b--'),
                                ('SPH', 'g:')):
                tr, vr = reference(name)
                a1.plot(1e3 * tr, vr, style, ms=3, label=name)
            a1.plot(ms, speed, 'r-', label=label)
            a1.set_ylabel('downward speed [m/s]')
            tr, fr = reference('SPH force')
            a2.plot(1e3 * tr, fr, 'g:', label='SPH, Sun et al. 2015')
        else:
            fig, a2 = self.new_figure(figsize=(5, 4))
            a2.plot(ms, wagner_force(t), 'b--', label='Wagner')
            a2.plot(ms, von_karman_force(t), 'k:', label='von Karman')
        a2.plot(ms, force, 'r-', lw=0.7, label=label)
        a2.plot(ms, running_mean(t, force, 0.002), 'm-', lw=1.5,
                label='its 2 ms running mean')
        a2.set_ylabel('vertical fluid force [N/m]')
        for ax in fig.axes:
            ax.set_xlabel('t [ms]')
            ax.legend(fontsize=8)
        self.save_figure(fig, 'wedge_%s.png' % o.mode)


if __name__ == '__main__':
    app = WedgeEntry()
    app.run()
