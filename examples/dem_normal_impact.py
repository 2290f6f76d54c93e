"""Chung & Ooi (2011) DEM test 1: elastic normal impact of two glass spheres.

Two spheres (R = 0.01 m, E = 4.8e10 Pa, nu = 0.2, rho = 2800 kg/m^3) meet
head-on at +-10 m/s, without friction, gravity or damping. Compared with the
closed-form Hertz solution (3D: delta_max = 274.1 um, F_max = 10.70 kN,
contact time 40.3 us) and, in 3D, the reference curves of
``../shared/refdata/chung_ooi_2011/``. In 2D (``--dim 2``) the disks have unit
depth, so the closed form is evaluated with their masses.

    python examples/dem_normal_impact.py [--dim 2] [--steps-per-contact 50]
"""

import os

import numpy as np
from scipy.integrate import solve_ivp

from sph_dem.analysis import refdata_dir
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import ball_volume, sphere_array
from sph_dem.materials import (Material, effective_modulus,
                               hertz_contact_time, hertz_max_overlap)
from sph_dem.scheme import ContactModel, SPHDEMScheme
from sph_dem.validation import Watchdog, require_choice, require_positive

GLASS = Material(E=4.8e10, nu=0.2, rho=2800.0)
R = 0.01
REF_FILES = {
    'force_vs_overlap': '01_elastic_normal_impact_of_two_identical_particles'
                        '_overlap_vs_fn_analytical_data.csv',
    'force_vs_time': '01_elastic_normal_impact_of_two_identical_particles'
                     '_time_vs_fn_analytical_data.csv',
}


def reference_curve(name):
    """Chung & Ooi's 3D curve ``name`` of ``REF_FILES``: columns overlap
    [um] or time [us], and normal force [kN]."""
    return np.loadtxt(os.path.join(refdata_dir('chung_ooi_2011'),
                                   REF_FILES[name]), delimiter=',')


def sphere_mass(dim):
    """Mass of one glass sphere (3D) or unit-depth disk (2D)."""
    return GLASS.rho * ball_volume(R, dim)


def hertz_impact(E_star, R_star, m_star, v, n=400):
    """Closed-form elastic Hertz impact: (t, delta, F) sampled over the
    contact, from m* delta'' = -4/3 E* sqrt(R*) delta^1.5."""
    kn = 4.0 / 3.0 * E_star * np.sqrt(R_star)
    tc = hertz_contact_time(E_star, R_star, m_star, v)
    sol = solve_ivp(lambda t, s: [s[1], -kn / m_star * max(s[0], 0) ** 1.5],
                    (0, tc), [0.0, v], dense_output=True, rtol=1e-12,
                    atol=1e-15)
    t = np.linspace(0, tc, n)
    delta = np.maximum(sol.sol(t)[0], 0.0)
    return t, delta, kn * delta ** 1.5


class NormalImpact(SPHDEMApplication):
    case = 'dem_normal_impact'

    def add_user_options(self, group):
        group.add_argument('--dim', type=int, default=3,
                           help='2 (disks of unit depth) or 3 (spheres).')
        group.add_argument('--speed', type=float, default=10.0,
                           help='Speed of each sphere towards the other [m/s].')
        group.add_argument('--restitution', type=float, default=1.0,
                           help='Coefficient of restitution (1 = elastic, '
                           'the Chung & Ooi case).')
        group.add_argument('--steps-per-contact', type=int, default=50,
                           dest='steps_per_contact',
                           help='Time steps per Hertz contact time.')

    def consume_user_options(self):
        o = self.options
        require_choice('--dim', o.dim, (2, 3))
        require_positive('--speed', o.speed)
        require_positive('--steps-per-contact', o.steps_per_contact)
        # 2D disks of unit depth are heavy: at 20 m/s they overlap by 15 % of
        # R, beyond the default bound of the Hertz range; the closed form
        # they are compared with is the same law, so allow it here.
        self.scheme.configure(dim=o.dim, contact=ContactModel(
            restitution=o.restitution, v_max=2 * o.speed,
            steps_per_contact=o.steps_per_contact, max_overlap=0.2))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, spheres=['spheres'],
                            contact=ContactModel(), kernel='CubicSpline')

    def configure_scheme(self):
        tc = hertz_contact_time(effective_modulus(GLASS, GLASS), R / 2,
                                sphere_mass(self.options.dim) / 2,
                                2 * self.options.speed)
        gap = 0.5 * R
        self.t_contact = gap / (2 * self.options.speed)
        self.scheme.configure_solver(tf=self.t_contact + 2.0 * tc,
                                     pfreq=10**9)

    def create_particles(self):
        o = self.options
        gap = 0.5 * R
        xc = [np.array([-(R + gap / 2), R + gap / 2])]
        xc += [np.zeros(2)] * (o.dim - 1)
        pa = sphere_array('spheres', xc, R, GLASS, o.dim,
                          u=np.array([o.speed, -o.speed]))
        self.scheme.setup_properties([pa])
        self.history = {'t': [], 'overlap': [], 'force': [],
                        'relative_speed': []}
        self.watchdog = Watchdog({'spheres': ([-1.0] * o.dim, [1.0] * o.dim)})
        return [pa]

    def post_step(self, solver):
        super().post_step(solver)
        pa = self.particles[0]
        self.history['t'].append(self.state_time(solver))
        self.history['overlap'].append(2 * R - (pa.x[1] - pa.x[0]))
        self.history['force'].append(pa.fx[1])
        self.history['relative_speed'].append(pa.u[1] - pa.u[0])

    def post_process(self, info_fname):
        self.read_info(info_fname)
        h = self.step_history()
        o = self.options
        E_star = effective_modulus(GLASS, GLASS)
        m_star, v = sphere_mass(o.dim) / 2, 2 * o.speed
        t_ref, d_ref, f_ref = hertz_impact(E_star, R / 2, m_star, v)
        exact = {'overlap_max': hertz_max_overlap(E_star, R / 2, m_star, v),
                 'force_max': f_ref.max(),
                 'contact_time': hertz_contact_time(E_star, R / 2, m_star, v)}
        touching = h['overlap'] > 0
        sim = {'overlap_max': h['overlap'].max(),
               'force_max': h['force'].max(),
               'contact_time': contact_duration(h['t'], h['overlap'])}
        if o.restitution < 1.0:
            exact = {}
        errors = {'%s_rel' % k: abs(sim[k] / exact[k] - 1) for k in exact}
        restitution = h['relative_speed'][-1] / v
        errors['restitution_rel'] = abs(restitution / o.restitution - 1)
        t0 = contact_start(h['t'], h['overlap'])
        curves = {
            'force_vs_overlap': {'overlap_um': 1e6 * h['overlap'][touching],
                                 'force_kN': 1e-3 * h['force'][touching]},
            'force_vs_time': {'time_us': 1e6 * (h['t'][touching] - t0),
                              'force_kN': 1e-3 * h['force'][touching]},
            'hertz_closed_form': {'time_us': 1e6 * t_ref,
                                  'overlap_um': 1e6 * d_ref,
                                  'force_kN': 1e-3 * f_ref}}
        path = self.save_results(errors, curves, simulated=sim, exact=exact,
                                 restitution_measured=restitution)
        self._plot(curves)
        print('Normal impact: %s; restitution %.5f (requested %g)' % (
            ', '.join('%s %.4g (exact %.4g, error %.3f %%)' % (
                k, sim[k], exact[k], 100 * errors[k + '_rel'])
                for k in exact), restitution, o.restitution))
        return path

    def _plot(self, curves):
        fig, axes = self.new_figure(1, 2, figsize=(9, 3.8))
        hz = curves['hertz_closed_form']
        for ax, name, x, label in zip(
                axes, ('force_vs_overlap', 'force_vs_time'),
                ('overlap_um', 'time_us'),
                (r'overlap [$\mu$m]', r'time since contact [$\mu$s]')):
            ax.plot(hz[x], hz['force_kN'], 'k-', lw=1, label='Hertz')
            if self.options.dim == 3:
                ref = reference_curve(name)
                ax.plot(ref[:, 0], ref[:, 1], 'g--', lw=1,
                        label='Chung & Ooi (2011)')
            ax.plot(curves[name][x], curves[name]['force_kN'], 'r.', ms=3,
                    label='sph_dem, %dD' % self.options.dim)
            ax.set_xlabel(label)
            ax.set_ylabel('normal force [kN]')
            ax.legend(fontsize=8)
        self.save_figure(fig, 'normal_impact.png')


def _crossing(t, d, i):
    """Time where d crosses zero between samples i and i + 1."""
    return t[i] - d[i] * (t[i + 1] - t[i]) / (d[i + 1] - d[i])


def contact_start(t, overlap):
    first = np.argmax(overlap > 0)
    return _crossing(t, overlap, first - 1)


def contact_duration(t, overlap):
    """First to last zero crossing of the overlap, linearly interpolated."""
    last = len(overlap) - 1 - np.argmax(overlap[::-1] > 0)
    return _crossing(t, overlap, last) - contact_start(t, overlap)


if __name__ == '__main__':
    app = NormalImpact()
    app.run()
