"""Stirrer kinematics: the paddle's strokes end where they should, with
finite accelerations; the impeller spins up smoothly."""

import numpy as np
import pytest

from sph_dem.stirrers import (PaddleMotion, RotatingImpeller, smooth_ramp,
                              stirrer_power, swirl, torque_by_radius)


def _integrate(motion, t_end, dt=1e-4):
    t = np.arange(0.0, t_end, dt)
    v = np.array([motion(s)[0][0] for s in t])
    return t, v, np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) *
                                                   dt)])


def test_paddle_reverses_at_the_ends_of_its_stroke():
    m = PaddleMotion(speed=3.0, x_start=0.33, x_end=2.97, start=1.0,
                     ramp=0.2)
    t, v, x = _integrate(m, 1.0 + 3 * m.stroke_time)
    assert np.all(v[t < 1.0] == 0.0)
    assert np.abs(v).max() == pytest.approx(3.0)
    # Out to the far end, back, and out again.
    end_1 = np.searchsorted(t, 1.0 + m.stroke_time)
    end_2 = np.searchsorted(t, 1.0 + 2 * m.stroke_time)
    assert x[end_1] == pytest.approx(2.64, abs=1e-3)
    assert x[end_2] == pytest.approx(0.0, abs=1e-3)
    assert x.max() <= 2.64 + 1e-3 and x.min() >= -1e-9
    # The acceleration stays finite: at most 1.5 speed / ramp.
    a = np.diff(v) / np.diff(t)
    assert np.abs(a).max() <= 1.5 * 3.0 / 0.2 * 1.01


def test_paddle_refuses_a_stroke_too_short_for_its_ramps():
    with pytest.raises(ValueError, match='stroke'):
        PaddleMotion(speed=5.0, x_start=0.0, x_end=0.5, ramp=0.2)


def test_impeller_spins_up_smoothly():
    """omega = rate (3 s^2 - 2 s^3), s = (t - start) / ramp: by hand 2 rad/s
    half-way and 0.625 rad/s a quarter of the way, 6 rad/s^2 at most,
    and no jump in angular acceleration where the ramp starts and ends."""
    m = RotatingImpeller(rate=4.0, start=0.5, ramp=1.0)
    assert m(0.4)[1] == (0.0, 0.0, 0.0)
    assert m(1.0)[1][2] == pytest.approx(2.0)
    assert m(0.75)[1][2] == pytest.approx(0.625)
    assert smooth_ramp(0.25) == pytest.approx(0.15625)
    slope = [(m(t + 1e-4)[1][2] - m(t)[1][2]) / 1e-4
             for t in (0.5, 1.0 - 5e-5, 1.5 - 1e-4)]
    assert slope[0] < 0.01 and slope[2] < 0.01
    assert slope[1] == pytest.approx(6.0, rel=1e-6)
    assert m(2.0)[1][2] == 4.0
    assert m(2.0)[0] == (0.0, 0.0, 0.0)


def test_stirrer_power():
    # The fluid pushes back with -10 N on a paddle moving at +2 m/s: 20 W in.
    assert stirrer_power([-10.0, 0, 0], [0, 0, -1.0], [2.0, 0, 0],
                         [0, 0, 3.0]) == pytest.approx(23.0)


def test_swirl_by_hand_and_of_a_rigid_rotation():
    """About (1, 1): 2 kg at (2, 1) moving (0, 3) has L = 2 (1 x 3) = 6
    and m r^2 = 2; 1 kg at (1, 3) moving (-1, 0) has L = 1 (0 - 2 x -1) =
    2 and m r^2 = 4; 5 kg at (4, 1), r = 3, lies outside r_max = 2.5. So
    L = 8 and Omega = 8 / 6; from r = 1.5 only the second: 2, 0.5."""
    m, x, y = [2.0, 1.0, 5.0], [2.0, 1.0, 4.0], [1.0, 3.0, 1.0]
    u, v = [0.0, -1.0, 0.0], [3.0, 0.0, 1.0]
    assert swirl(m, x, y, u, v, (1.0, 1.0), r_max=2.5) == pytest.approx(
        (8.0, 4.0 / 3.0))
    assert swirl(m, x, y, u, v, (1.0, 1.0), 1.5, 2.5) == pytest.approx(
        (2.0, 0.5))
    assert swirl(m, x, y, u, v, (1.0, 1.0)) == pytest.approx((23.0, 23 / 51))
    assert swirl(m, x, y, u, v, (1.0, 1.0), 3.5) == (0.0, 0.0)
    # A lattice turning rigidly at 0.7 rad/s about (0.3, -0.2): 0.5 kg on
    # each node of a 0.1 m square lattice; within r < 0.25 lie the centre,
    # four nodes at r = 0.1, four at 0.141, four at 0.2 and eight at 0.224
    # (sum of r^2 = 0.04 + 0.08 + 0.16 + 0.4 = 0.68 m^2), so L = 0.7 x 0.5
    # x 0.68 = 0.238.
    gx, gy = np.meshgrid(np.linspace(-1, 1, 21), np.linspace(-1, 1, 21))
    gx, gy = gx.ravel(), gy.ravel()
    L, rate = swirl(np.full(gx.size, 0.5), gx + 0.3, gy - 0.2, -0.7 * gy,
                    0.7 * gx, (0.3, -0.2), r_max=0.25)
    assert rate == pytest.approx(0.7, rel=1e-12)
    assert L == pytest.approx(0.238, rel=1e-12)


def test_torque_by_radius_by_hand():
    """About (1, 0): 3 N up at (1.5, 0) gives 0.5 x 3 = 1.5 N m in the
    band [0, 1); 2 N along -x at (1, 2) gives -(2 x -2) = 4 N m and 1 N
    along +y at (-1, 0) gives -2 N m, both in [1, 3), and so does 7 N up
    at (2, 0), on the edge r = 1: 7 N m; the point at r = 3 lies outside
    the last band."""
    T = torque_by_radius([1.5, 1.0, -1.0, 4.0, 2.0],
                         [0.0, 2.0, 0.0, 0.0, 0.0],
                         [0.0, -2.0, 0.0, 0.0, 0.0],
                         [3.0, 0.0, 1.0, 5.0, 7.0],
                         (1.0, 0.0), [0.0, 1.0, 3.0])
    assert T == pytest.approx([1.5, 9.0])


def test_fluid_watch_stops_on_volume_drift_and_fluid_inside_the_stirrer():
    """The run-time checks of the stirred tank: 1 % of fluid volume, and
    no fluid particle inside the (turned, moved) stirrer. A ghost copy
    (``tag`` 1, as of a periodic or remote neighbour) counts for neither."""
    from types import SimpleNamespace

    from pysph.base.utils import get_particle_array

    from sph_dem.geometry import box_union
    from sph_dem.rigid_body import RigidBodies
    from sph_dem.validation import FluidWatch, SimulationUnstable
    fluid = get_particle_array(name='fluid', x=[0.0, 0.0, 0.0],
                               y=[0.0, 1.0, 1.0], m=[1.0, 1.0, 1.0],
                               rho=[1000.0, 1000.0, 1000.0])
    fluid.tag[2] = 1                      # a ghost copy of particle 1
    members = get_particle_array(name='stirrer', x=[2.0, 2.1], y=[0.0, 0.0],
                                 m=[1.0, 1.0])
    members.add_property('body_id', type='int')
    stirrer = RigidBodies(members, inertia=[np.eye(3)])
    inside = box_union([((1.9, -0.1, -1.0), (2.2, 0.1, 1.0))])
    watch = FluidWatch(fluid, [(stirrer, 0, inside, stirrer.x[0].copy())],
                       every=10)
    step = SimpleNamespace(count=10)
    watch(step, 0.1)                      # nothing wrong
    fluid.rho[:] = 1000.0 / 1.009         # volume +0.9 %
    watch(step, 0.2)
    assert watch.volume_change == pytest.approx(0.009)
    fluid.rho[:] = 1000.0 / 1.011
    with pytest.raises(SimulationUnstable, match='volume'):
        watch(step, 0.3)
    fluid.rho[:] = 1000.0
    # The stirrer turned a quarter about z and moved up by 1: the point
    # (2.05, 1.13) is inside it now, along its long side.
    stirrer.array.R[:] = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]],
                                  float).ravel()
    stirrer.array.y[0] += 1.0
    fluid.x[1:], fluid.y[1:] = 2.05, 1.0 + 0.13  # inside only if turned
    with pytest.raises(SimulationUnstable, match='1 fluid particles inside'):
        watch(step, 0.4)
    watch(SimpleNamespace(count=11), 0.5)  # not a checking step


def test_stirrer_faces_move_onto_fluid_cell_faces():
    """The paddle of the 2D study at D/dx = 5 (dx = 0.022 m): 0.11 m wide
    about x = 0.33 m would put its faces on fluid particle centres (12.5 dx
    and 17.5 dx); the faces move to 13 dx and 18 dx, and the 0.75 m height
    rounds to 34 cells. No lattice centre lies on a face."""
    from sph_dem.geometry import box_union, lattice_box
    dx = 0.022
    lo, hi = lattice_box(dx, (0.33, 1.65), (0.11, 0.75))
    np.testing.assert_allclose(lo / dx, [13.0, 58.0], atol=1e-9)
    np.testing.assert_allclose(hi / dx, [18.0, 92.0], atol=1e-9)
    centres = (np.arange(0, 150) + 0.5) * dx
    x, y = np.meshgrid(centres, centres[:100], indexing='ij')
    inside = box_union([(lo, hi)])(x.ravel(), y.ravel())
    assert inside.sum() == 5 * 34
    assert box_union([(lo, hi), (lo + dx, hi + dx)])(
        np.array([hi[0] + 0.5 * dx]), np.array([lo[1] + 1.5 * dx]))[0]


def test_impeller_blades_pass_above_a_disk_lying_on_the_floor():
    """The 2D study's impeller: the corners of its blades (boxes 0.902 m x
    0.11 m on the D/dx = 5 lattice, crossed about the shaft at 0.671 m)
    sweep a circle of radius 0.4543 m, down to 0.2167 m above the floor. A
    disk lying on the floor reaches 2 R + 2 dx = 0.154 m with its contact
    gaps to the floor and to the blade, so the tips pass 0.063 m beyond
    that (0.085 m above the disk's top). With the shaft at 5 D they swept
    down to 0.107 m and squeezed it. A disk resting on another is still
    within their reach."""
    from types import SimpleNamespace

    from conftest import load_example
    module = load_example('stirred_tank_mixing')
    app = module.StirredTankMixing()
    app.options = SimpleNamespace(stirrer='impeller', speed=1.0)
    app.dx = module.D / 5
    _, centre, _, boxes = app.stirrer_shape()
    corners = np.array([(x, y) for lo, hi in boxes
                        for x in (lo[0], hi[0]) for y in (lo[1], hi[1])])
    swept = np.linalg.norm(corners - centre, axis=1).max()
    assert swept == pytest.approx(0.4543, abs=1e-4)
    lowest = centre[1] - swept
    assert lowest == pytest.approx(0.2167, abs=1e-4)
    assert lowest - (module.D + 2 * app.dx) == pytest.approx(0.0627,
                                                             abs=5e-4)
    # A disk resting on another (2 D + 3 dx) is within their reach.
    assert lowest < 2 * module.D + 3 * app.dx


def test_squeezed_row_of_one_disk_against_hand_values():
    """One disk of R = 0.05 m between walls 2 R + 2 g - 0.002 m apart: each
    contact is 0.001 m deep, F = 4/3 E* sqrt(R) 0.001^1.5 with 1 / E* =
    (1 - 0.23^2) / 1e9 + (1 - 0.3^2) / 69e9, E* = 1.04135e9 Pa: F =
    9,818 N/m. A row that fits is not squeezed. Two such disks do not fit
    there touching, so the one disk is the worst row that can form, its
    contacts 0.021 m = 0.42 R short of the gap."""
    from sph_dem.materials import Material, squeezed_row, worst_squeezed_row
    disk, wall = Material(1e9, 0.23), Material(69e9, 0.3)
    F, depths = squeezed_row([0.05], 0.1 + 2 * 0.022 - 0.002, 0.022, disk,
                             wall)
    assert depths == pytest.approx([0.001, 0.001], rel=1e-9)
    assert F == pytest.approx(9818.0, rel=1e-4)
    assert squeezed_row([0.05, 0.05], 0.3, 0.022, disk, wall)[0] == 0.0
    worst, row = worst_squeezed_row({0.05}, 0.1 + 2 * 0.022 - 0.002, 0.022,
                                    disk, wall)
    assert worst == pytest.approx(-0.42, rel=1e-9) and row == (0.05,)
    assert worst_squeezed_row({0.05}, 0.29, 0.022, disk, wall) == (-1.0, ())


def test_paddle_turn_squeezes_two_large_disks_beyond_the_overlap_bound():
    """At its turns the study's paddle (width D, centre 3 D from the wall)
    leaves 2.5 D = 0.275 m to the wall. A row of two disks and their three
    contact gaps (dx = D / 5) takes more: the prescribed paddle squeezes it
    to 47 kN/m for two D = 0.11 m disks, their contact still 0.0055 m into
    its gap, and to 579 kN/m for two of the size-ratio case's large disks,
    their surfaces 8.1 % of R into each other, beyond the 1 % bound
    (paddle_size_ratio_1.2_v3 stopped there, docs/stirred_tank.md)."""
    from types import SimpleNamespace

    from conftest import load_example
    from sph_dem.materials import Material, squeezed_row
    module = load_example('stirred_tank_mixing')
    app = module.StirredTankMixing()
    app.options = SimpleNamespace(stirrer='paddle', speed=3.0,
                                  paddle_turn=3.0)
    D = module.D
    app.dx = dx = D / 5
    start, clearance = app.clearances_at_the_turns()
    # The start's face moved onto the lattice, 0.011 m further from its wall.
    assert start == pytest.approx(0.286)
    assert clearance == pytest.approx(2.5 * D)
    disk, wall = Material(**app.PARTICLE), Material(**app.WALL)
    F, depths = squeezed_row([0.5 * D] * 2, clearance, dx, disk, wall)
    assert F == pytest.approx(47.3e3, rel=2e-3)
    assert depths[1] == pytest.approx(0.0055, abs=1e-4) and depths[1] < dx
    R = 0.6 * D
    F, depths = squeezed_row([R] * 2, clearance, dx, disk, wall)
    assert F == pytest.approx(579e3, rel=2e-3)
    assert (depths[1] - dx) / R == pytest.approx(0.081, abs=1e-3)
    assert (depths[1] - dx) / R > app.MAX_OVERLAP
    # What the example warns of at the start of a paddle run: the worst row
    # that fits touching (three disks do not: 0.33 m).
    app.options.size_ratio = 1.2
    squeeze, row = app.squeeze_at_the_turns()
    assert squeeze == pytest.approx(0.081, abs=1e-3) and row == (R, R)
    app.options.size_ratio = 1.0
    assert app.squeeze_at_the_turns()[0] < 0.0
    # Turning 4 D from the walls leaves 3.5 D at the right turn, room for
    # two large disks and their three gaps (0.330 m). But a row of three,
    # one small and two large, fits there touching (0.374 m) and is pressed
    # 7 % of the small radius beyond its gaps; at the start's end, 0.396 m,
    # three large just fit touching and are pressed 11 % (docs).
    app.options.paddle_turn, app.options.size_ratio = 4.0, 1.2
    start, clearance = app.clearances_at_the_turns()
    assert start == pytest.approx(0.396)
    assert clearance == pytest.approx(3.5 * D)
    assert squeezed_row([R, R], clearance, dx, disk, wall)[0] == 0.0
    F, depths = squeezed_row([0.5 * D, R, R], clearance, dx, disk, wall)
    assert F == pytest.approx(507e3, rel=2e-3)
    assert (max(depths) - dx) / (0.5 * D) == pytest.approx(0.070, abs=1e-3)
    squeeze, row = app.squeeze_at_the_turns()
    assert squeeze == pytest.approx(0.110, abs=1e-3) and row == (R, R, R)
    # At 3.3 D (0.308 m from face to wall at both ends) three disks do not
    # fit touching (0.33 m), and two large ones are pressed to 147 kN/m,
    # their surfaces still 17 % of R apart.
    app.options.paddle_turn = 3.3
    start, clearance = app.clearances_at_the_turns()
    assert clearance == pytest.approx(0.308) and 3 * D > clearance
    assert start == pytest.approx(0.308)
    F, depths = squeezed_row([R, R], clearance, dx, disk, wall)
    assert F == pytest.approx(146.5e3, rel=2e-3)
    assert (dx - depths[1]) / R == pytest.approx(0.167, abs=1e-3)
    squeeze, row = app.squeeze_at_the_turns()
    assert squeeze == pytest.approx(-0.167, abs=1e-3) and row == (R, R)


@pytest.mark.parametrize('args, word', [
    (['--densities', '1050'], '--densities'),
    (['--snapshots', '1,x'], '--snapshots'),
    (['--snapshots', 'nan'], '--snapshots'),
    (['--speed', '0'], '--speed'),
    (['--c0', '-1'], '--c0'),
    (['--densities', 'nan,2500'], '--densities'),
    (['--densities', '1050,inf'], '--densities'),
    (['--n-frames', '0'], '--n-frames'),
    # Upper blocks of neighbouring columns would overlap (1.7 at D/dx = 5).
    (['--size-ratio', '1.75'], '--size-ratio'),
    # Disks under two spacings across.
    (['--size-ratio', '0.3'], '--size-ratio'),
    # 15 D / dx = 82.5 spacings of fluid depth.
    (['--d-dx', '5.5'], '--d-dx = 5.5 gives dx'),
    (['--paddle-turn', '0.5'], '--paddle-turn must be from 1'),
    (['--paddle-turn', '7'], '--paddle-turn must be from 1'),
    # Neighbours 0.1 D beyond their contact gap: at most 0.05 D each.
    (['--disk-jitter', '0.006'], '--disk-jitter must be from 0'),
    (['--disk-jitter=-1e-4'], '--disk-jitter must be from 0'),
    (['--seed=-1'], '--seed must be a whole number from 0'),
])
def test_stirred_tank_bad_input_is_a_clear_value_error(run_example, args,
                                                        word):
    with pytest.raises(ValueError, match=word):
        run_example('stirred_tank_mixing', 'StirredTankMixing', *args)


def test_stirred_tank_3d_resolution_must_fit_the_tank(run_example):
    """``stirred_tank_3d.py --d-dx 5``: 0.15 m of water is 37.5 spacings;
    the error names the option and the values that fit."""
    with pytest.raises(ValueError, match='--d-dx = 5.0 gives dx = 0.004 m.*'
                       'Use an even number'):
        run_example('stirred_tank_3d', 'StirredTank3D', '--d-dx', '5')


def test_stirred_tank_3d_disk_jitter_is_bounded_by_its_spheres_gap(
        run_example):
    """``stirred_tank_3d.py --disk-jitter 0.0011``: beyond 0.05 D = 1 mm of
    its spheres (D = 0.02 m), half their spare gap; the error gives it."""
    with pytest.raises(ValueError, match='--disk-jitter must be from 0 to '
                       '0.05 D = 0.001 m'):
        run_example('stirred_tank_3d', 'StirredTank3D', '--disk-jitter',
                    '0.0011')


@pytest.mark.slow
def test_stirred_tank_short_run_writes_its_study_outputs(run_example):
    """The 2D study's tank for its first 0.05 s (the disks still above the
    water): results.json with the checks and the mixing series, the figure,
    the snapshots and the GIF. The start is segregated (Lacey 0), every disk
    is off the bottom, nothing overlaps, no fluid is inside the paddle and
    the fluid volume (from density) changes by less than the 1 % bound."""
    import os

    from sph_dem.analysis import read_results
    app = run_example('stirred_tank_mixing', 'StirredTankMixing',
                      '--tf', '0.05', '--n-frames', '2',
                      '--snapshots', '0.05')
    res = read_results(app.output_dir)
    assert res['status'] == 'completed'
    e = res['errors']
    assert e['largest_overlap_over_R'] == 0.0
    assert e['fluid_inside_stirrer'] == 0
    assert e['fluid_mass_change_rel'] == 0.0
    assert 0.0 < e['fluid_volume_change_rel'] < 2e-4   # measured 3.8e-5
    mixing = res['curves']['mixing']
    assert mixing['lacey'][0] == pytest.approx(0.0, abs=1e-12)
    # What chance reads for the start's cells (six of 3 disks, six of 6):
    # a standard deviation of 0.0992 over 200,000 random relabellings; 500
    # a record give it to about 4 %.
    assert mixing['lacey_relabelled_sd'][0] == pytest.approx(0.0992,
                                                             rel=0.12)
    t = np.asarray(mixing['t'])
    assert e['mean_lacey_relabelled_sd_last_quarter'] == pytest.approx(
        np.mean(np.asarray(mixing['lacey_relabelled_sd'])[t >= 0.75 * t[-1]]))
    assert min(mixing['suspended']) == 1.0
    # Released at rest above the water: still at first, but on nothing, so
    # none rests; by 0.05 s they fall at 0.5 m/s, freely: g t^2 / 2.
    assert mixing['resting'][0] == mixing['resting'][-1] == 0.0
    assert mixing['mean_up'][0] - mixing['mean_up'][-1] == pytest.approx(
        0.5 * 9.81 * 0.05 ** 2, rel=1e-3)
    # The paddle waits for 1 s: no power before it moves.
    assert np.abs(res['curves']['stirrer']['power']).max() == 0.0
    for name in ('mixing.png', 'mixing.gif', 'bodies.npz', 'stirrer.npz'):
        assert os.path.exists(os.path.join(app.output_dir, name)), name
    # Only the snapshot asked for (the default would add the start's).
    assert sorted(n for n in os.listdir(app.output_dir)
                  if n.startswith('snapshot')) == ['snapshot_0.05s.png']


def test_jittered_moves_each_point_within_its_ball_reproducibly():
    """Each point moves by at most the amplitude, the same seed moves them
    alike and another seed otherwise; uniform in the disk, the mean squared
    displacement is a^2 / 2 (2D) and 3 a^2 / 5 (3D, a sphere), a^2 / (dim
    + 2) along each axis, and the mean displacement is zero."""
    from sph_dem.geometry import jittered
    n, a = 12000, 0.01
    for dim, mean_sq in ((2, 0.5), (3, 0.6)):
        points = np.zeros((n, dim))
        moved = jittered(points, a, seed=7)
        step = np.linalg.norm(moved, axis=1)
        assert step.max() <= a and step.min() > 0
        assert np.mean(step ** 2) / a ** 2 == pytest.approx(mean_sq,
                                                            rel=0.03)
        np.testing.assert_allclose(np.mean(moved ** 2, axis=0) / a ** 2,
                                   1.0 / (dim + 2), rtol=0.04)
        np.testing.assert_allclose(moved.mean(axis=0), 0.0,
                                   atol=4 * a / np.sqrt(n))
        points = np.arange(dim * 100.0).reshape(-1, dim)
        moved = jittered(points, a, seed=7)
        np.testing.assert_array_equal(jittered(points, a, seed=7), moved)
        assert np.all(jittered(points, a, seed=8) != moved)
        np.testing.assert_array_equal(jittered(points, 0.0, seed=7), points)


@pytest.mark.parametrize('example, cls, bodies, centres_of', [
    ('stirred_tank_mixing', 'StirredTankMixing', 'disks', 'disk_centres'),
    ('stirred_tank_3d', 'StirredTank3D', 'spheres', 'sphere_centres')])
def test_stirred_tank_disk_jitter_moves_each_body_rigidly(
        tmp_path, example, cls, bodies, centres_of):
    """``--disk-jitter 0.05 D --seed 3`` (the largest allowed): each disk
    (3D: sphere), its members and its mass centre move by the same
    displacement of at most 0.05 D. In 2D the fluid does not move (the
    disks start above it). In 3D the spheres start in the water and the
    fluid left out of them follows: with the safeguard off (which also
    leaves out fluid near the spheres' members), no fluid lies within a
    radius of a moved centre, and some lies within a radius of where a
    centre was."""
    from conftest import example_scene, load_example
    from scipy.spatial import cKDTree
    module = load_example(example)
    jitter = 0.05 * module.D
    scenes = []
    for extra in ([], ['--disk-jitter', str(jitter), '--seed', '3']):
        app = getattr(module, cls)()
        arrays = example_scene(app, ['-q', '-d', str(tmp_path), '--tf',
                                     '0.001', '--repulsion', '0'] + extra)
        centres = getattr(app, centres_of)()[0]
        scenes.append((centres, arrays))
    (c0, a0), (c1, a1) = scenes
    shift = c1 - c0
    dim = shift.shape[1]
    assert 0 < np.linalg.norm(shift, axis=1).min() and \
        np.linalg.norm(shift, axis=1).max() <= jitter
    body = a0[bodies].body_id.astype(int)
    np.testing.assert_array_equal(a1[bodies].body_id, body)
    axes = 'xyz'[:dim]
    for name, shifts in ((bodies, shift[body]), (bodies[:-1] + '_bodies',
                                                 shift)):
        moved = np.c_[tuple(getattr(a1[name], k) - getattr(a0[name], k)
                            for k in axes)]
        np.testing.assert_allclose(moved, shifts, atol=1e-12)
    fluid = np.c_[tuple(getattr(a1['fluid'], k) for k in axes)]
    if dim == 2:
        np.testing.assert_array_equal(
            fluid, np.c_[tuple(getattr(a0['fluid'], k) for k in axes)])
    else:
        r = 0.5 * module.D
        assert cKDTree(c1).query(fluid)[0].min() > r
        assert cKDTree(c0).query(fluid)[0].min() < r


@pytest.mark.slow
def test_stirred_tank_lid_closes_the_tank_for_fluid_and_disks(tmp_path):
    """``--lid``: wall layers above the wall top across the whole width
    (corners included), a fourth contact plane facing down at the wall top
    for the disks, and the watchdog's fluid bound at the lid."""
    from conftest import load_example
    module = load_example('stirred_tank_mixing')
    heights = {}
    for lid in (False, True):
        app = module.StirredTankMixing()
        app.setup(['-q', '-d', str(tmp_path / str(lid)), '--tf', '0.001']
                  + (['--lid'] if lid else []))
        wall = [pa for pa in app.particles if pa.name == 'wall'][0]
        planes = app.bodies.contact.planes
        heights[lid] = (wall.y.max(), len(planes), app.watchdog.bounds[
            'fluid'][1][1])
        if lid:
            above = wall.y > module.WALL_HEIGHT
            assert wall.x[above].min() < 0 < module.WIDTH < \
                wall.x[above].max()
            np.testing.assert_allclose(planes[-1].normal, [0, -1, 0])
            assert planes[-1].point[1] == pytest.approx(module.WALL_HEIGHT)
    assert heights[False][0] < module.WALL_HEIGHT < heights[True][0]
    assert (heights[False][1], heights[True][1]) == (3, 4)
    assert heights[True][2] == pytest.approx(
        module.WALL_HEIGHT + 0.5 * app.dx)
    assert heights[False][2] > 5 * module.WALL_HEIGHT


@pytest.mark.slow
def test_stirred_tank_surface_guard_gives_disks_and_paddle_their_surface(
        tmp_path):
    """``--body-guard surface`` (the example's default, given): the outer
    members of each disk carry the distance to their own circle, R - |r|,
    and its outward normal; the paddle's carry the distance to its nearest
    face; and the fluid gets the surface safeguard at both bodies."""
    from conftest import equation_rows, load_example
    module = load_example('stirred_tank_mixing')
    app = module.StirredTankMixing()
    app.setup(['-q', '-d', str(tmp_path), '--tf', '0.001', '--body-guard',
               'surface'])
    arrays = {pa.name: pa for pa in app.particles}
    disks, paddle = arrays['disks'], arrays['stirrer']
    body = disks.body_id.astype(int)
    centres, pop = app.disk_centres()
    radius = np.where(pop == 0, *app.radii())[body]
    r = np.c_[disks.x, disks.y] - centres[body]
    distance = np.linalg.norm(r, axis=1)
    outer = disks.depth > 0
    assert np.bincount(body[outer]).min() >= 8     # a ring each
    # Directions every 5 degrees: the nearest point of a circle to within
    # 1e-5 m (5e-4 dx).
    np.testing.assert_allclose(disks.depth[outer],
                               (radius - distance)[outer], atol=1e-5)
    normal = np.c_[disks.nx, disks.ny][outer]
    assert np.all(np.sum(normal * r[outer], axis=1) / distance[outer] >
                  np.cos(np.radians(2.6)))
    lo, hi = app.stirrer_shape()[3][0]
    xy = np.c_[paddle.x, paddle.y]
    to_face = np.minimum(xy - lo, hi - xy).min(axis=1)
    edge = paddle.depth > 0
    # The paddle is 5 x 34 members at D/dx = 5: the outer ring holds
    # 2 (5 + 34) - 4 = 74, each half a spacing inside its nearest face.
    assert edge.sum() == 74
    np.testing.assert_allclose(paddle.depth[edge], to_face[edge], atol=1e-9)
    np.testing.assert_allclose(paddle.depth[edge], 0.5 * app.dx, rtol=1e-9)
    assert ('SurfaceRepulsion', 'fluid', ('disks', 'stirrer')) in \
        equation_rows(app.scheme)


@pytest.mark.slow
def test_stirred_tank_3d_surface_guard_gives_spheres_and_impeller_a_surface(
        tmp_path):
    """``stirred_tank_3d.py --body-guard surface``: the outer members of
    each sphere carry the distance to their own sphere, R - |r|, and its
    outward normal (426 directions: within 7 degrees); the impeller's
    members carry their depth; and the fluid gets the surface safeguard at
    both bodies, which take its reaction, and the proximity one at the
    walls only."""
    from conftest import equation_rows, example_scene, load_example
    module = load_example('stirred_tank_3d')
    app = module.StirredTank3D()
    arrays = example_scene(app, ['-q', '-d', str(tmp_path), '--tf', '0.001',
                                 '--body-guard', 'surface'])
    spheres, impeller = arrays['spheres'], arrays['impeller']
    body = spheres.body_id.astype(int)
    centres, _ = app.sphere_centres()
    r = np.c_[spheres.x, spheres.y, spheres.z] - centres[body]
    distance = np.linalg.norm(r, axis=1)
    outer = spheres.depth > 0
    assert outer.all()           # D/dx = 4: every member is an outer one
    np.testing.assert_allclose(spheres.depth[outer],
                               (0.5 * module.D - distance)[outer], atol=1e-5)
    normal = np.c_[spheres.nx, spheres.ny, spheres.nz][outer]
    assert np.all(np.sum(normal * r[outer], axis=1) / distance[outer] >
                  np.cos(np.radians(7.0)))
    # Blades two spacings thick: every member is half a spacing from a
    # face, but for the eight at the hub, whose nearest surface is one of
    # the four re-entrant edges where the blades cross.
    depth = np.round(impeller.depth / app.dx, 6)
    assert np.count_nonzero(depth == 0.5) == impeller.depth.size - 8
    assert np.count_nonzero(depth == np.round(0.5 ** 0.5, 6)) == 8
    inside = app.impeller_shape()[0]
    xyz = np.c_[impeller.x, impeller.y, impeller.z]
    n = np.c_[impeller.nx, impeller.ny, impeller.nz]
    for past, expected in ((-1e-6, True), (1e-6, False)):
        ends = xyz + (impeller.depth + past)[:, None] * n
        assert np.all(inside(*ends.T) == expected)
    rows = equation_rows(app.scheme)
    assert ('SurfaceRepulsion', 'fluid', ('spheres', 'impeller')) in rows
    assert ('BoundaryRepulsion', 'fluid', ('wall',)) in rows
    for body_name in ('spheres', 'impeller'):
        assert ('SurfaceRepulsionReaction', body_name, ('fluid',)) in rows


@pytest.mark.slow
def test_stirred_tank_3d_scene_has_wendland_c2_at_h_1_3_dx(tmp_path):
    """The 3D tank's kernel: Wendland C2 at h = 1.3 dx (support 2.6 dx, so
    three wall layers: the walls' outermost particles 2.5 dx outside the
    fluid's box), with the no-penetration safeguard's range at the 0.75 dx
    of the quintic spline at h = 1.2 dx, at the walls and at the bodies,
    and still 0.75 dx at another ``--hdx`` (the surface form at the
    bodies, the proximity form at the walls). No fluid starts within that
    range of a sphere's dummy particles, also when ``--repulsion`` sets
    it (0.8 h = 1.04 dx)."""
    from scipy.spatial import cKDTree
    from conftest import example_scene, load_example, scheme_equations
    module = load_example('stirred_tank_3d')
    for hdx, repulsion, layers, r0_dx in ((None, None, 3, 0.75),
                                          (1.5, None, 3, 0.75),
                                          (None, 0.8, 3, 1.04)):
        app = module.StirredTank3D()
        arrays = example_scene(
            app, ['-q', '-d', str(tmp_path), '--tf', '0.001']
            + (['--hdx', str(hdx)] if hdx else [])
            + (['--repulsion', str(repulsion)] if repulsion else []))
        dx = app.dx
        assert app.scheme.kernel == 'WendlandQuintic'
        assert app.scheme.get_kernel().radius_scale == 2.0
        np.testing.assert_allclose(arrays['fluid'].h, (hdx or 1.3) * dx)
        wall = arrays['wall']
        assert wall.x.min() == pytest.approx(-(layers - 0.5) * dx)
        assert wall.y.min() == pytest.approx(-(layers - 0.5) * dx)
        eqs = scheme_equations(app.scheme)
        guards = [(eq.sources, eq.r0) for eq in eqs if type(eq).__name__
                  in ('BoundaryRepulsion', 'SurfaceRepulsion')]
        assert set().union(*(src for src, _ in guards)) == {
            'wall', 'spheres', 'impeller'}
        for _, r0 in guards:
            assert r0 == pytest.approx(r0_dx * dx)
        # The surface form: the bodies take no proximity reaction.
        assert [eq.r0 for eq in eqs
                if type(eq).__name__ == 'FluidForceOnBody'] == [0.0, 0.0]
        fluid, spheres = arrays['fluid'], arrays['spheres']
        near, _ = cKDTree(np.c_[spheres.x, spheres.y, spheres.z]).query(
            np.c_[fluid.x, fluid.y, fluid.z])
        assert near.min() >= r0_dx * dx


def test_a_given_timestep_keeps_the_contact_sub_steps_within_the_contact_step(
        tmp_path):
    """PySPH sets ``--timestep`` after the bodies are made; their contact
    sub-steps are fitted to it: twice the scene's step, twice the sub-steps
    (the sub-step within the contact step), and a tenth of it, one."""
    from conftest import load_example
    module = load_example('stirred_tank_mixing')

    def bodies(*extra):
        app = module.StirredTankMixing()
        app.setup(['-q', '-d', str(tmp_path), '--tf', '0.01'] + list(extra))
        return app.solver.dt, app.bodies
    dt, own = bodies()
    assert own.substeps >= 2 and dt / own.substeps <= own.contact_step
    dt2, twice = bodies('--timestep', repr(float(2 * dt)))
    assert dt2 == 2 * dt and twice.substeps == 2 * own.substeps
    assert dt2 / twice.substeps <= twice.contact_step
    assert bodies('--timestep', repr(float(0.1 * dt)))[1].substeps == 1
