"""DEM contact: equations against hand-computed values, lean schemes, and
short physical runs (impacts, restitution, sliding into rolling)."""

import numpy as np
import pytest
from pysph.base.kernels import CubicSpline
from pysph.sph.equation import Group
from pysph.tools.sph_evaluator import SPHEvaluator

from sph_dem.contact import (DEMBodyForce, HertzMindlinPlaneContact,
                             HertzMindlinSphereContact, HertzPlaneContact,
                             HertzSphereContact)
from sph_dem.geometry import sphere_array, tank_faces
from sph_dem.materials import (Material, _restitution_of,
                               hertz_damping_coefficient)
from sph_dem.scheme import ContactModel, PlaneWall, SPHDEMScheme, box_planes

from conftest import load_example
from test_scheme import names

MAT = Material(E=1e8, nu=0.25, rho=2000.0)
WALLMAT = Material(E=2e8, nu=0.3)
R1, R2 = 0.01, 0.006
DT = 1e-5
ALPHA, BETA_T, MU = 0.4, 0.3, 0.5
PLANE = PlaneWall((0.0, -0.0095, 0.0), (0.0, 1.0, 0.0))


def _pair(name, n_slots=None):
    """Sphere 0 at the origin, sphere 1 touching it from +x (+ a bit of y),
    a third far away; velocities and spins in all directions."""
    pa = sphere_array(name, [np.array([0.0, 0.0155, 1.0]),
                             np.array([0.0, 0.003, 0.0]),
                             np.array([0.0, 0.0, 0.0])],
                      np.array([R1, R2, R1]), MAT, 3,
                      u=np.array([0.3, -0.2, 0.0]),
                      v=np.array([0.1, 0.4, 0.0]),
                      w=np.array([-0.05, 0.2, 0.0]))
    contact = ContactModel(restitution=0.5, friction=MU, n_slots=n_slots or 4)
    SPHDEMScheme(dim=3, spheres=[name], contact=contact,
                 kernel='CubicSpline')._setup_spheres(pa, clean=False)
    pa.wxp[:], pa.wyp[:], pa.wzp[:] = [1.0, -2.0, 0.0], [3.0, 0.5, 0.0], \
        [-4.0, 1.0, 0.0]
    return pa


@pytest.fixture(scope='module')
def evaluated():
    arrays = {n: _pair(n) for n in ('normal', 'mindlin', 'plane',
                                    'plane_mindlin', 'gravity')}
    arrays['crowded'] = _pair('crowded', n_slots=1)
    # A third sphere touching sphere 0 of 'crowded' from -x.
    arrays['crowded'].x[2] = -0.0195
    arrays['crowded'].y[2] = 0.0
    plane = dict(point=PLANE.point, normal=PLANE.normal, E_wall=WALLMAT.E,
                 poisson_wall=WALLMAT.nu, alpha=ALPHA)
    groups = [
        Group([DEMBodyForce('normal', None),
               HertzSphereContact('normal', ['normal'], alpha=ALPHA)]),
        Group([DEMBodyForce('mindlin', None),
               HertzMindlinSphereContact('mindlin', ['mindlin'], alpha=ALPHA,
                                         beta_t=BETA_T, mu=MU, n_slots=4)]),
        Group([DEMBodyForce('crowded', None),
               HertzMindlinSphereContact('crowded', ['crowded'], alpha=ALPHA,
                                         beta_t=BETA_T, mu=MU, n_slots=1)]),
        Group([DEMBodyForce('plane', None),
               HertzPlaneContact('plane', None, **plane)]),
        Group([DEMBodyForce('plane_mindlin', None),
               HertzMindlinPlaneContact('plane_mindlin', None, k=0,
                                        n_planes=1, beta_t=BETA_T, mu=MU,
                                        **plane)]),
        Group([DEMBodyForce('gravity', None, gx=1.0, gy=-9.81, gz=0.5)]),
    ]
    for name in ('plane', 'plane_mindlin'):
        pa = arrays[name]
        pa.up[2], pa.vp[2], pa.wzp[2] = 0.2, -0.1, 5.0
        pa.add_property('tw_x', stride=1)
        pa.add_property('tw_y', stride=1)
        pa.add_property('tw_z', stride=1)
    # Stale forces and torques from an earlier step: DEMBodyForce must set
    # them (to the weight and zero), not add to them.
    for pa in arrays.values():
        for prop in ('fx', 'fy', 'fz', 'tx', 'ty', 'tz'):
            pa.get(prop, only_real_particles=False)[:] = 123.0
    ev = SPHEvaluator(list(arrays.values()), groups, dim=3,
                      kernel=CubicSpline(dim=3))
    ev.evaluate(t=0.0, dt=DT)
    return arrays


def _hertz(pa, i, j):
    """Hand computation of the pair force on i from j: normal part, the
    tangential spring after one step, and the torque."""
    xi = np.array([pa.x[i], pa.y[i], pa.z[i]])
    xj = np.array([pa.x[j], pa.y[j], pa.z[j]])
    r = np.linalg.norm(xi - xj)
    n = (xi - xj) / r
    delta = pa.rad[i] + pa.rad[j] - r
    ri, rj = pa.rad[i], pa.rad[j]
    wi = np.array([pa.wxp[i], pa.wyp[i], pa.wzp[i]])
    wj = np.array([pa.wxp[j], pa.wyp[j], pa.wzp[j]])
    vi = np.array([pa.up[i], pa.vp[i], pa.wp[i]])
    vj = np.array([pa.up[j], pa.vp[j], pa.wp[j]])
    vc = vi - vj + np.cross(wi, -ri * n) - np.cross(wj, rj * n)
    vn = vc @ n
    e_star = MAT.E / (2 * (1 - MAT.nu ** 2))
    g_star = MAT.G / (2 * (2 - MAT.nu))
    r_star = ri * rj / (ri + rj)
    m_star = pa.m[i] * pa.m[j] / (pa.m[i] + pa.m[j])
    kn = 4 / 3 * e_star * np.sqrt(r_star)
    fn = kn * delta ** 1.5 - ALPHA * np.sqrt(m_star * kn) * delta ** 0.25 * vn
    vt = vc - vn * n
    kt = 8 * g_star * np.sqrt(r_star * delta)
    ft = -kt * vt * DT - BETA_T * np.sqrt(m_star * kt) * vt
    if np.linalg.norm(ft) > MU * fn:
        ft *= MU * fn / np.linalg.norm(ft)
    return fn * n, ft, np.cross(-ri * n, ft), delta


def _force(pa, i):
    return np.array([pa.fx[i], pa.fy[i], pa.fz[i]])


def _torque(pa, i):
    return np.array([pa.tx[i], pa.ty[i], pa.tz[i]])


def test_pair_overlaps(evaluated):
    assert 0 < _hertz(evaluated['normal'], 0, 1)[3] < 0.05 * R2


def test_hertz_normal_force_with_damping(evaluated):
    pa = evaluated['normal']
    fn, _, _, _ = _hertz(pa, 0, 1)
    np.testing.assert_allclose(_force(pa, 0), fn, rtol=1e-10)
    np.testing.assert_allclose(_force(pa, 1), -fn, rtol=1e-10)
    assert np.all(_torque(pa, 0) == 0) and np.all(_force(pa, 2) == 0)


def test_mindlin_first_step_spring_and_torque(evaluated):
    pa = evaluated['mindlin']
    fn, ft, torque, _ = _hertz(pa, 0, 1)
    assert np.linalg.norm(ft) < MU * np.linalg.norm(fn)   # sticking
    np.testing.assert_allclose(_force(pa, 0), fn + ft, rtol=1e-9)
    np.testing.assert_allclose(_torque(pa, 0), torque, rtol=1e-9)
    # Equal and opposite on the partner, its torque about its own centre.
    fn1, ft1, torque1, _ = _hertz(pa, 1, 0)
    np.testing.assert_allclose(ft1, -ft, rtol=1e-9)
    np.testing.assert_allclose(_force(pa, 1), -(fn + ft), rtol=1e-9)
    np.testing.assert_allclose(_torque(pa, 1), torque1, rtol=1e-9)
    # History created on first touch, keyed by the partner's dem_id.
    assert list(pa.tng_n) == [1, 1, 0]
    assert list(pa.dem_id) == [0, 1, 2]
    assert pa.tng_id[0] == 1 and pa.tng_id[4] == 0
    assert not np.any(pa.contact_overflow)


def test_history_overflow_is_flagged(evaluated):
    pa = evaluated['crowded']
    assert pa.contact_overflow[0] == 1
    assert pa.contact_overflow[1] == 0


def test_plane_contact(evaluated):
    for name in ('plane', 'plane_mindlin'):
        pa = evaluated[name]
        i = 1      # sphere 1 (R2, y = 0.003) is 0.0125 above the plane...
        gap = pa.y[i] - PLANE.point[1]
        assert gap > pa.rad[i]     # ... so it does not touch
        assert np.all(_force(pa, i) == 0)
    pa = evaluated['plane']
    i = 2
    delta = pa.rad[i] - (pa.y[i] - PLANE.point[1])
    e_star = 1 / ((1 - MAT.nu ** 2) / MAT.E + (1 - WALLMAT.nu ** 2) /
                  WALLMAT.E)
    kn = 4 / 3 * e_star * np.sqrt(pa.rad[i])
    vn = pa.vp[i]
    fn = kn * delta ** 1.5 - ALPHA * np.sqrt(pa.m[i] * kn) * delta ** 0.25 * vn
    np.testing.assert_allclose(_force(pa, i), [0, fn, 0], rtol=1e-10)
    pm = evaluated['plane_mindlin']
    assert pm.fy[i] == pytest.approx(fn, rel=1e-10)
    # Contact point of sphere 2 slides along +x at u + wz R = 0.25 m/s;
    # the first step's spring and Tsuji damping, below the Coulomb cap,
    # oppose it, and their torque (-R n) x F_t = R F_x z slows the spin.
    vt = pm.up[i] + pm.wzp[i] * pm.rad[i]
    assert vt == pytest.approx(0.25)
    g_star = 1 / ((2 - MAT.nu) / MAT.G + (2 - WALLMAT.nu) / WALLMAT.G)
    kt = 8 * g_star * np.sqrt(pm.rad[i] * delta)
    ft = -kt * vt * DT - BETA_T * np.sqrt(pm.m[i] * kt) * vt
    assert abs(ft) < MU * fn
    assert pm.fx[i] == pytest.approx(ft, rel=1e-9)
    assert pm.fx[i] == pytest.approx(-4.2571, rel=1e-4)
    assert pm.tz[i] == pytest.approx(pm.rad[i] * pm.fx[i], rel=1e-10)


def test_box_planes_face_the_inside_of_the_box():
    # An open 2D tank 3 m wide with a lid at 2 m, faces in the order given.
    planes = box_planes((0.0, 0.5), (3.0, 2.0), ('-y', '-x', '+x', '+y'))
    assert [(p.point, p.normal) for p in planes] == [
        ((0.0, 0.5, 0.0), (0.0, 1.0, 0.0)),
        ((0.0, 0.5, 0.0), (1.0, 0.0, 0.0)),
        ((3.0, 0.5, 0.0), (-1.0, 0.0, 0.0)),
        ((0.0, 2.0, 0.0), (0.0, -1.0, 0.0))]
    back = box_planes((0, 0, 0), (1, 1, 0.4), ('+z',))[0]
    assert (back.point, back.normal) == ((0, 0, 0.4), (0.0, 0.0, -1.0))
    with pytest.raises(ValueError, match="box_planes: '-z' is not a face "
                       "of a 2D box"):
        box_planes((0, 0), (1, 1), ('-z',))
    with pytest.raises(ValueError, match='lo has 3 coordinates and hi 2'):
        box_planes((0, 0, 0), (1, 1), ('+z',))
    assert tank_faces(2, lid=True) == ('-y', '-x', '+x', '+y')
    assert tank_faces(3) == ('-y', '-x', '+x', '-z', '+z')


def test_weight(evaluated):
    pa = evaluated['gravity']
    np.testing.assert_allclose(pa.fy, -9.81 * pa.m)
    np.testing.assert_allclose(pa.fx, pa.m)
    np.testing.assert_allclose(pa.fz, 0.5 * pa.m)


@pytest.mark.parametrize('e', [0.1, 0.3, 0.5, 0.7, 0.9, 0.98])
def test_damping_coefficient_gives_the_restitution(e):
    assert _restitution_of(hertz_damping_coefficient(e)) == \
        pytest.approx(e, rel=1e-8)


def test_undamped_impact_is_elastic():
    """Pins the impact model itself, which the round trip above would
    not: without damping the rebound speed is the approach speed."""
    assert _restitution_of(0.0) == pytest.approx(1.0, abs=1e-8)


def test_dem_only_scene_is_lean():
    plain = SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel())
    assert names(plain) == {'DEMBodyForce', 'HertzSphereContact'}
    assert isinstance(plain.get_equations(), list)     # one stage, no fluid
    walls = SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel(
        planes=(PLANE,), wall_material=WALLMAT))
    assert names(walls) == {'DEMBodyForce', 'HertzSphereContact',
                            'HertzPlaneContact'}
    rough = SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel(
        friction=0.3, wall_friction=0.2, planes=(PLANE, PLANE),
        wall_material=WALLMAT))
    assert names(rough) == {'DEMBodyForce', 'HertzMindlinSphereContact',
                            'HertzMindlinPlaneContact'}


def test_frictionless_spheres_carry_no_history_arrays():
    pa = sphere_array('s', [np.zeros(2), np.zeros(2), np.zeros(2)], 0.01,
                      MAT, 3)
    SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel(
        planes=(PLANE,), wall_material=WALLMAT))._setup_spheres(pa, True)
    assert not [p for p in pa.properties if p.startswith(('tng', 'tw_'))]
    rough = sphere_array('s', [np.zeros(2), np.zeros(2), np.zeros(2)], 0.01,
                         MAT, 3)
    SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel(
        friction=0.3, n_slots=7))._setup_spheres(rough, True)
    assert rough.stride['tng_x'] == 7 and 'tw_x' not in rough.properties


@pytest.mark.parametrize('kw, word', [
    (dict(restitution=0.0), 'restitution'),
    (dict(friction=-0.1), 'friction'),
    (dict(planes=(PLANE,)), 'wall_material'),
    (dict(v_max=0.0), 'v_max')])
def test_bad_contact_settings(kw, word):
    with pytest.raises(ValueError, match=word):
        ContactModel(**kw)


def test_scene_with_spheres_needs_a_contact_model():
    with pytest.raises(ValueError, match='a scene with spheres needs'):
        SPHDEMScheme(dim=3, spheres=['s'])


@pytest.mark.slow
@pytest.mark.parametrize('example, cls, args', [
    ('dem_bed', 'Bed', ['--check-every', '0']),
    ('dem_oblique_impact', 'ObliqueImpact', ['--steps-per-contact', '0']),
])
def test_dem_examples_name_a_bad_option(run_example, example, cls, args):
    with pytest.raises(ValueError, match='%s must be a positive number'
                       % args[0]):
        run_example(example, cls, *args)


def test_chung_ooi_normal_impact(run_example):
    """Peak overlap, peak force and contact time against Hertz theory, 3D
    and 2D: measured 1.2e-4 to 2.9e-4 (relative)."""
    for dim, extra in ((3, []), (2, ['--dim', '2'])):
        app = run_example('dem_normal_impact', 'NormalImpact', *extra)
        from sph_dem.analysis import read_results
        err = read_results(app.output_dir)['errors']
        for name in ('overlap_max_rel', 'force_max_rel', 'contact_time_rel'):
            assert err[name] < 1e-3, (dim, name, err[name])


@pytest.mark.slow
@pytest.mark.parametrize('e, tol', [(0.1, 0.02), (0.3, 0.01), (0.5, 0.006),
                                    (0.7, 0.004), (0.9, 0.002)])
def test_measured_restitution(tmp_path, e, tol):
    """The rebound of two spheres at 0.1 and 10 m/s: the damping gives the
    requested restitution, a little low in discrete time (measured 0.7-1.1 %
    at e = 0.1, 0.4-0.55 % at 0.3, 0.2-0.3 % at 0.5, 0.12-0.16 % at 0.7,
    0.05 % at 0.9)."""
    from sph_dem.analysis import read_results
    for speed in (0.05, 5.0):       # relative impact speeds 0.1 and 10 m/s
        app = load_example('dem_normal_impact').NormalImpact()
        out = str(tmp_path / ('v%g' % speed))
        app.run(['-q', '-d', out, '--restitution', str(e), '--speed',
                 str(speed)])
        res = read_results(out)
        assert res['restitution_measured'] == pytest.approx(e, rel=tol)


@pytest.mark.slow
def test_kharaz_oblique_impact(run_example):
    from sph_dem.analysis import read_results
    app = run_example('dem_oblique_impact', 'ObliqueImpact')
    res = read_results(app.output_dir)
    assert res['errors']['omega_rms_rel_peak_lethe'] <= 0.05
    # Measured 0.033 against Lethe, 0.053 against the experiment, and the
    # normal restitution 0.98 to 2.3e-5 at every angle.
    assert res['errors']['omega_rms_rel_peak_experiment'] <= 0.08
    e_n = res['curves']['normal_restitution_vs_angle']['e_n']
    assert np.allclose(e_n, 0.98, rtol=1e-4)


@pytest.mark.slow
@pytest.mark.parametrize('dim, ratio', [(3, 5 / 7), (2, 2 / 3)])
def test_sliding_sphere_ends_rolling(run_example, dim, ratio):
    from sph_dem.analysis import read_results
    app = run_example('dem_sliding_sphere', 'SlidingSphere', '--dim',
                      str(dim))
    res = read_results(app.output_dir)
    # Measured: 5/7 and 2/3 to 1e-12, rolling without slip to 1e-16.
    assert res['final_speed_over_v0'] == pytest.approx(ratio, rel=1e-9)
    assert res['errors']['rolling_mismatch_rel'] < 1e-12
    assert res['errors']['mirror_asymmetry_rel'] < 1e-9
    spin = res['curves']['spin_vs_time']['wz_dem']
    assert spin[len(spin) // 10] < 0      # spins forwards from the start


@pytest.mark.slow
@pytest.mark.parametrize('args', [
    ['--E', '4e11', '--speed', '50', '--radius-ratio', '10'],
    ['--E', '4e11', '--speed', '50', '--target', 'wall'],
    ['--E', '1e6', '--speed', '0.01'],
    ['--E', '1e6', '--speed', '0.01', '--radius-ratio', '10', '--dim', '2'],
    ['--E', '1e10', '--speed', '1', '--target', 'wall', '--dim', '2']])
def test_stability_subset(run_example, args):
    """Corners of the stability matrix: stiffest/fastest, softest/slowest,
    radius ratio 10, walls, 2D and 3D."""
    from sph_dem.analysis import read_results
    app = run_example('dem_stability', 'StabilityCase', *args)
    res = read_results(app.output_dir)
    s = res['stability']
    assert res['status'] == 'completed' and s['finite']
    assert s['ke_gain'] <= 1e-9               # energy never grows (e < 1)
    assert s['overlap_within_hertz']          # never beyond elastic Hertz
    assert res['errors']['restitution_rel'] < 0.02


def test_overlap_range_is_checked_at_the_smaller_of_two_disk_sizes():
    """A unit-depth disk's mass goes as R^2, so in 2D the Hertz overlap
    ratio goes as R^-0.4: the small disks decide. Disks of radius 1 and
    4 mm, E = 3e10 Pa, 5 m/s: a small disk struck by a large one overlaps
    (15 m* v^2 / (16 E* sqrt(R*)))^0.4 / R_small = 16.9 %, two small ones
    14.4 %, two large ones 8.3 %."""
    glass = Material(E=3e10, nu=0.3, rho=2500.0)
    e_star = glass.E / (2 * (1 - glass.nu ** 2))
    r, big = 1e-3, 4e-3
    m, m_big = 2500.0 * np.pi * r ** 2, 2500.0 * np.pi * big ** 2

    def ratio(r1, m1, r2, m2, radius):
        r_star, m_star = r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2)
        return (15 * m_star * 25.0 / (16 * e_star * r_star ** 0.5)) ** 0.4 \
            / radius
    assert ratio(big, m_big, big, m_big, big) == pytest.approx(0.0828,
                                                               abs=1e-4)
    assert ratio(r, m, r, m, r) == pytest.approx(0.1442, abs=1e-4)
    expected = ratio(r, m, big, m_big, r)
    assert expected == pytest.approx(0.1691, abs=1e-4)

    scheme = SPHDEMScheme(dim=2, spheres=['disks'],
                          contact=ContactModel(v_max=5.0))
    large_only = sphere_array('disks', [np.zeros(2), np.array([0.0, 0.01])],
                              np.array([big, big]), glass, 2)
    scheme.check_overlap_range(large_only)
    mixed = sphere_array('disks', [np.zeros(2), np.array([0.0, 0.01])],
                         np.array([r, big]), glass, 2)
    with pytest.raises(ValueError, match='overlap by %.0f %% of the smaller'
                       % (100 * expected)):
        scheme.check_overlap_range(mixed)


def test_soft_fast_impact_is_refused_before_running():
    stability = load_example('dem_stability')
    why = stability.refused_at_input(1e6, 50.0)
    assert 'v_max = 50' in why and 'E = 1e+06' in why
    assert stability.refused_at_input(4e11, 50.0, 10.0) is None


@pytest.mark.slow
@pytest.mark.parametrize('dim, tf', [(2, '0.3'), (3, '0.05')])
def test_small_bed_stays_in_the_box_with_small_overlaps(run_example, dim,
                                                         tf):
    from sph_dem.analysis import read_results
    app = run_example('dem_bed', 'Bed', '--dim', str(dim), '--n', '60',
                      '--tf', tf, '--check-every', '20')
    res = read_results(app.output_dir)
    assert res['status'] == 'completed'
    s = res['stability']
    assert s['overlap_pair_max_over_R'] < 0.01
    assert s['overlap_wall_max_over_R'] < 0.01
    if dim == 2:
        assert s['at_rest']


def test_history_is_dropped_on_separation():
    """Evaluate a touching pair, then pull it apart: the slots are freed."""
    pa = _pair('apart')
    ev = SPHEvaluator([pa], [Group([
        DEMBodyForce('apart', None),
        HertzMindlinSphereContact('apart', ['apart'], alpha=ALPHA,
                                  beta_t=BETA_T, mu=MU, n_slots=4)])],
        dim=3, kernel=CubicSpline(dim=3))
    ev.evaluate(t=0.0, dt=DT)
    assert list(pa.tng_n) == [1, 1, 0]
    pa.x[1] += 0.01
    ev.update()
    ev.evaluate(t=DT, dt=DT)
    assert list(pa.tng_n) == [0, 0, 0]
    assert np.all(pa.tng_id == -1)


def test_watchdog_reports_history_overflow():
    from sph_dem.validation import SimulationUnstable, Watchdog
    pa = _pair('full', n_slots=2)
    pa.contact_overflow[1] = 1
    with pytest.raises(SimulationUnstable, match='n_slots'):
        Watchdog({}).check([pa], 0.1)


def test_dem_time_step_is_that_of_the_shortest_pair():
    """Small heavy spheres (R 0.01 m, m 1e-3 kg) with large light ones
    (0.02 m, 5e-4 kg): the contact time goes as (m*^2 / R*)^(1/5), and the
    shortest is that of two large ones (m* 2.5e-4 kg, R* 0.01 m), not that
    of the smallest radius with the smallest mass, 2^(1/5) times longer."""
    from sph_dem.materials import (effective_modulus, hertz_contact_time,
                                   pair_contact_times)
    pa = sphere_array('s', [np.array([0.0, 0.1]), np.zeros(2), np.zeros(2)],
                      np.array([0.01, 0.02]), MAT, 3)
    pa.m[:] = [1e-3, 5e-4]
    scheme = SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel(
        v_max=2.0, steps_per_contact=10))
    e_star = effective_modulus(MAT, MAT)
    two_large = hertz_contact_time(e_star, 0.01, 2.5e-4, 2.0)
    assert scheme.dem_time_step(pa) == pytest.approx(two_large / 10,
                                                     rel=1e-12)
    times = pair_contact_times(e_star, np.array([0.01, 0.02]),
                               np.array([1e-3, 5e-4]), 2.0)
    assert times[0, 1] == times[1, 0] == pytest.approx(hertz_contact_time(
        e_star, 0.02 / 3, 1e-3 / 3, 2.0), rel=1e-12)
    old = hertz_contact_time(e_star, 0.005, 2.5e-4, 2.0)
    assert old / two_large == pytest.approx(2 ** 0.2, rel=1e-12)
