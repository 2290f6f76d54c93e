"""Kharaz, Gorham & Salman (2001): oblique impact of an alumina sphere on a
wall at 3.9 m/s, incidence angles 0-85 deg from the wall normal.

Sphere: R = 2.5 mm, E = 3.8e11 Pa, nu = 0.23, rho = 4000 kg/m^3; wall:
E = 7.0e10 Pa, nu = 0.25; friction 0.092; normal restitution 0.98; no
gravity. All angles run at once: one sphere per angle, far apart, each
hitting the plane y = 0 at the same time. Compared with the experiment and
with Lethe-DEM (``../shared/refdata/kharaz_2001/``) for the rebound angular
velocity; the rebound angle and tangential restitution are recorded too.

    python examples/dem_oblique_impact.py [--dim 2]
"""

import os

import numpy as np

from sph_dem.analysis import load_output, output_files, refdata_dir, rms
from sph_dem.app import SPHDEMApplication
from sph_dem.geometry import ball_volume, sphere_array
from sph_dem.materials import (Material, effective_modulus,
                               hertz_contact_time)
from sph_dem.scheme import ContactModel, PlaneWall, SPHDEMScheme
from sph_dem.validation import Watchdog, require_choice, require_positive

ALUMINA = Material(E=3.8e11, nu=0.23, rho=4000.0)
WALL = Material(E=7.0e10, nu=0.25)
R = 2.5e-3
MU = 0.092
RESTITUTION = 0.98
REF = {'experiment': '04_oblique_particle_wall_different_angles_omega_vs_'
                     'incident_angle_Kharaz_Gorham_Salman_experimental_data.csv',
       'lethe': '04_oblique_particle_wall_different_angles_omega_vs_'
                'incident_angle_Lethe_DEM_data.csv'}


def reference_curves():
    """The rebound angular velocity [rad/s] against the incidence angle
    [deg] of Kharaz et al.'s experiment and of Lethe-DEM, by the names of
    ``REF``."""
    return {k: np.loadtxt(os.path.join(refdata_dir('kharaz_2001'), f),
                          delimiter=',') for k, f in REF.items()}


class ObliqueImpact(SPHDEMApplication):
    case = 'dem_oblique_impact'

    def add_user_options(self, group):
        group.add_argument('--dim', type=int, default=3,
                           help='2 (disks) or 3 (spheres).')
        group.add_argument('--speed', type=float, default=3.9,
                           help='Impact speed [m/s].')
        group.add_argument('--angle-step', type=float, default=2.5,
                           dest='angle_step',
                           help='Spacing of incidence angles [deg].')
        group.add_argument('--steps-per-contact', type=int, default=50,
                           dest='steps_per_contact',
                           help='Time steps per Hertz contact time.')

    def consume_user_options(self):
        o = self.options
        require_choice('--dim', o.dim, (2, 3))
        require_positive('--speed', o.speed)
        require_positive('--angle-step', o.angle_step)
        require_positive('--steps-per-contact', o.steps_per_contact)
        self.angles = np.arange(0.0, 85.0 + 1e-9, o.angle_step)
        self.scheme.configure(dim=o.dim, contact=ContactModel(
            restitution=RESTITUTION, wall_restitution=RESTITUTION,
            wall_friction=MU, wall_material=WALL, v_max=o.speed,
            steps_per_contact=o.steps_per_contact,
            planes=(PlaneWall((0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),)))

    def create_scheme(self):
        return SPHDEMScheme(dim=3, spheres=['spheres'],
                            contact=ContactModel(), kernel='CubicSpline')

    def configure_scheme(self):
        o = self.options
        m = ball_volume(R, o.dim) * ALUMINA.rho
        vn_min = o.speed * np.cos(np.radians(self.angles.max()))
        tc = hertz_contact_time(effective_modulus(ALUMINA, WALL), R, m,
                                vn_min)
        self.t_hit = 0.2 * R / o.speed
        self.scheme.configure_solver(tf=self.t_hit + 2.0 * tc, pfreq=10**9)

    def create_particles(self):
        o = self.options
        theta = np.radians(self.angles)
        vt, vn = o.speed * np.sin(theta), o.speed * np.cos(theta)
        x = 20 * R * np.arange(len(theta))
        y = R + vn * self.t_hit
        centres = [x, y] + [np.zeros_like(x)] * (o.dim - 2)
        pa = sphere_array('spheres', centres, R, ALUMINA, o.dim, u=vt, v=-vn)
        self.scheme.setup_properties([pa])
        self.watchdog = Watchdog({'spheres': ([-R] + [-1.0] * (o.dim - 1),
                                              [x[-1] + R] + [1.0] *
                                              (o.dim - 1))})
        return [pa]

    def post_process(self, info_fname):
        self.read_info(info_fname)
        o = self.options
        arrays, _ = load_output(output_files(self.output_dir, self.fname)[-1])
        pa = arrays['spheres']
        theta = np.radians(self.angles)
        vt0, vn0 = o.speed * np.sin(theta), o.speed * np.cos(theta)
        omega = np.abs(pa.wz)
        rebound_angle = np.degrees(np.arctan2(pa.u, pa.v))
        with np.errstate(invalid='ignore', divide='ignore'):
            e_t = np.where(vt0 > 0, pa.u / vt0, np.nan)
        curves = {'omega_vs_angle': {'angle_deg': self.angles,
                                     'omega_rad_s': omega},
                  'rebound_angle_vs_angle': {'angle_deg': self.angles,
                                             'rebound_deg': rebound_angle},
                  'tangential_restitution_vs_angle': {
                      'angle_deg': self.angles, 'e_t': e_t},
                  'normal_restitution_vs_angle': {
                      'angle_deg': self.angles, 'e_n': pa.v / vn0}}
        errors = {}
        if o.dim == 3:
            for name, ref in reference_curves().items():
                sim_at_ref = np.interp(ref[:, 0], self.angles, omega)
                errors['omega_rms_rel_peak_' + name] = \
                    rms(sim_at_ref - ref[:, 1]) / ref[:, 1].max()
        path = self.save_results(errors, curves)
        self._plot(curves, o.dim)
        print('Oblique impact (%dD):' % o.dim,
              {k: '%.2f%%' % (100 * v) for k, v in errors.items()})
        return path

    def _plot(self, curves, dim):
        c = curves['omega_vs_angle']
        fig, ax = self.new_figure(figsize=(5, 4))
        if dim == 3:
            refs = reference_curves()
            exp, lethe = refs['experiment'], refs['lethe']
            ax.plot(exp[:, 0], exp[:, 1], 'ks', label='Kharaz et al. (2001)')
            ax.plot(lethe[:, 0], lethe[:, 1], 'g--', label='Lethe-DEM')
        ax.plot(c['angle_deg'], c['omega_rad_s'], 'r.-',
                label='sph_dem, %dD' % dim)
        ax.set_xlabel('incidence angle [deg]')
        ax.set_ylabel('rebound angular velocity [rad/s]')
        ax.legend(fontsize=8)
        self.save_figure(fig, 'oblique_impact.png')


if __name__ == '__main__':
    app = ObliqueImpact()
    app.run()
