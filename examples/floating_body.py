"""A light box floating to its equilibrium draft (2D), against Archimedes.

A box B = 0.1 m wide and 0.1 m tall, of density ratio 0.5 to water, is
released at rest with its bottom on the free surface of a tank 6 B wide and
0.3 m deep. It sinks in, heaves about its equilibrium and settles as its
waves radiate away. Archimedes: the draft is ratio x height, 0.05 m.

Measured over the last ``--average`` seconds, relative to Archimedes'
draft d: the mean height of the box's centre against its rest height by
Archimedes, H + d B / W - d + height / 2 (the water it displaces raises the
level by d B / W), which averages out the heave; and the draft itself, the
level of the free surface (mean height of the top fluid particles more than
B from the box, plus half a spacing) less the box's bottom, which the
tank's sloshing disturbs.

The reference file ``floating_body/`` (Qiu et al. 2017) gives a vertical
position against time, but its setup is not given there, so this example
does not compare with it.

    python examples/floating_body.py                 # B/dx = 10, 5 s
    python examples/floating_body.py --b-dx 20 --tf 4
"""

import numpy as np

from sph_dem.analysis import BodyHistory, load_output, output_files
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import body_members, solid_body, still_water_tank
from sph_dem.scheme import SPHDEMScheme
from sph_dem.validation import Watchdog, require_positive
from sph_dem.walls import wall_layers

RHO0, G = 1000.0, 9.81
B = HB = 0.1
WIDTH, DEPTH = 6 * B, 0.3


class FloatingBody(SPHDEMApplication):
    case = 'floating_body'

    def add_user_options(self, group):
        group.add_argument('--b-dx', type=float, default=10.0, dest='b_dx',
                           help='Resolution B / dx.')
        group.add_argument('--ratio', type=float, default=0.5,
                           help='Body to water density ratio, below 1.')
        group.add_argument('--average', type=float, default=2.0,
                           help='Averaging time at the end of the run [s].')
        group.add_argument('--hdx', type=float, default=1.2,
                           help='Smoothing length over particle spacing.')

    def consume_user_options(self):
        o = self.options
        require_positive('--b-dx', o.b_dx, 'Use e.g. 10 or 20.')
        require_positive('--average', o.average)
        require_positive('--hdx', o.hdx)
        if not 0.0 < o.ratio < 1.0:
            raise ValueError('--ratio must be in (0, 1) for a floating body, '
                             'got %r.' % o.ratio)
        self.dx = B / o.b_dx
        self.scheme.configure(c0=10 * np.sqrt(G * DEPTH),
                              h0=o.hdx * self.dx, gravity=(0.0, -G, 0.0))

    def create_scheme(self):
        return SPHDEMScheme(dim=2, fluids=['fluid'], walls=['wall'],
                            rigid_bodies=['box'], rho0=RHO0, c0=1.0, h0=1.0,
                            nu=1e-6, alpha=0.1)

    def configure_scheme(self):
        tf = self.options.final_time or 5.0
        self.scheme.configure_solver(
            tf=tf, pfreq=10**9, output_at_times=np.arange(0.1, tf, 0.1))

    def create_particles(self):
        o, dx = self.options, self.dx
        layers = wall_layers(self.scheme.get_kernel(), o.hdx)
        fluid, wall = still_water_tank(dx, WIDTH, DEPTH, DEPTH + HB, o.hdx,
                                       layers, RHO0, self.scheme.c0, G)
        c = np.array([0.5 * WIDTH, DEPTH + 0.5 * HB])

        def inside(x, y):
            return (np.abs(x - c[0]) < 0.5 * B) & (np.abs(y - c[1]) < 0.5 * HB)
        xy, mass = solid_body(inside, c - 0.5 * B, c + 0.5 * B, dx, layers,
                              o.ratio * RHO0, origin=(0.0, 0.0))
        box = body_members('box', xy, dx, RHO0, o.hdx, inside)
        self.scheme.setup_properties([fluid, wall, box])
        self.bodies = self.scheme.make_rigid_bodies(box,
                                                    mass_properties=[mass])
        self.recorded_bodies = self.bodies
        pad = 0.5 * dx
        self.watchdog = Watchdog({
            'fluid': ((-pad, -pad), (WIDTH + pad, DEPTH + 3 * HB)),
            'bodies': ((0.0, 0.0), (WIDTH, DEPTH + HB))})
        return [fluid, wall, box, self.bodies.array]

    def surface_levels(self):
        """(t, level) of the free surface away from the box."""
        t, level = [], []
        for fname in output_files(self.output_dir, self.fname):
            arrays, data = load_output(fname)
            f, b = arrays['fluid'], arrays['bodies']
            far = np.abs(f.x - b.x[0]) > B
            columns = np.round(f.x[far] / self.dx).astype(int)
            top = np.full(columns.max() + 1, -np.inf)
            np.maximum.at(top, columns, f.y[far])
            t.append(float(data['t']))
            level.append(float(np.mean(top[np.isfinite(top)])) +
                         0.5 * self.dx)
        return np.array(t), np.array(level)

    def post_process(self, info_fname):
        self.read_info(info_fname)
        o = self.options
        h = BodyHistory.load(self.body_history_file)
        t_s, level = self.surface_levels()
        bottom = np.interp(t_s, h['t'], h['x'][:, 0, 1]) - 0.5 * HB
        draft = level - bottom
        late = t_s >= t_s[-1] - o.average
        archimedes = o.ratio * HB
        y_rest = DEPTH + archimedes * B / WIDTH - archimedes + 0.5 * HB
        window = h['t'] >= h['t'][-1] - o.average
        errors = {
            'rest_height_error_over_draft': abs(float(np.mean(
                h['x'][window, 0, 1])) - y_rest) / archimedes,
            'draft_rel': abs(float(np.mean(draft[late])) / archimedes - 1.0),
            'heave_amplitude_over_draft': float(
                0.5 * np.ptp(draft[late]) / archimedes),
        }
        curves = {'draft': {'t': t_s, 'draft': draft, 'level': level},
                  'body': {'t': h['t'], 'y': h['x'][:, 0, 1]}}
        out = self.save_results(errors, curves, draft_archimedes=archimedes,
                                dx=self.dx)
        self._plot(t_s, draft, archimedes)
        print('Floating body (B/dx = %g):' % o.b_dx,
              {k: '%.3g' % v for k, v in errors.items()})
        return out

    def _plot(self, t, draft, archimedes):
        fig, ax = self.new_figure(figsize=(5, 3.5))
        ax.plot(t, draft, 'r.-', label='sph_dem, B/dx = %g' %
                self.options.b_dx)
        ax.axhline(archimedes, color='k', ls='--', label='Archimedes')
        ax.set_xlabel('t [s]')
        ax.set_ylabel('draft [m]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'draft.png')


if __name__ == '__main__':
    app = FloatingBody()
    app.run()
