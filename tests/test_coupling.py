"""Fluid-body coupling: the force on dummy particles against a hand sum,
equal and opposite to what the fluid feels; prescribed motion; a body in
still water (buoyancy, no drift, no spin); the scheme's lean assembly."""

import json
import os

import numpy as np
import pytest
from pysph.base.kernels import QuinticSpline
from pysph.base.utils import get_particle_array
from pysph.sph.equation import Group
from pysph.tools.sph_evaluator import SPHEvaluator

from conftest import equation_rows, load_example
from sph_dem.analysis import read_results
from sph_dem.coupling import FluidForceOnBody, SurfaceRepulsionReaction
from sph_dem.fluid import (LaminarViscosityGhost, MonaghanArtificialViscosity,
                           PressureGradient, VISCOUS_ETA)
from sph_dem.geometry import (add_surface_layer, body_members, particle_array,
                              round_body, solid_body)
from sph_dem.integrator import KickDriftKickIntegrator, RigidBodyKDKIntegrator
from sph_dem.walls import BoundaryRepulsion, SurfaceRepulsion
from sph_dem.rigid_body import MassProperties, RigidBodies
from sph_dem.scheme import (FLUID_PROPS, GUARD_FLUID_PROPS, IMMERSED_PROPS,
                            MEMBER_PROPS, SPHDEMScheme)

H, NU, ALPHA, C0 = 0.1, 1e-3, 0.2, 20.0
R0 = 0.5 * H        # one member-fluid pair is closer: the repulsion acts
KERNEL = QuinticSpline(dim=2)
FLUID = dict(x=[0.05, -0.04, 0.02], y=[0.03, 0.05, -0.07],
             u=[-0.3, 0.2, 0.0], v=[0.1, -0.1, 0.4],
             rho=[1002.0, 998.0, 1000.5], p=[800.0, -400.0, 200.0],
             m=[1.2, 0.9, 1.05])
MEMBER = dict(x=[0.01, -0.03], y=[-0.08, -0.09], u=[0.05, 0.05],
              v=[-0.2, -0.2], rho=[1000.0, 1001.0], m=[1.0, 1.0],
              ug=[-0.2, 0.1], vg=[0.3, -0.1], p=[50.0, 70.0],
              wij=[3.0, 2.5], body_id=[0, 0])


def _array(name, data, props):
    pa = get_particle_array(name=name, h=np.full(len(data['x']), H),
                            **{k: np.array(v, float) for k, v in
                               data.items() if k != 'body_id'})
    for prop in props:
        if isinstance(prop, str) and prop not in pa.properties:
            pa.add_property(prop)
    return pa


@pytest.fixture(scope='module')
def evaluated():
    fluid = _array('fluid', FLUID, FLUID_PROPS)
    member = _array('member', MEMBER, MEMBER_PROPS[:-1] + IMMERSED_PROPS)
    groups = [
        Group([PressureGradient('fluid', ['member']),
               MonaghanArtificialViscosity('fluid', ['member'], alpha=ALPHA,
                                           c0=C0),
               LaminarViscosityGhost('fluid', ['member'], nu=NU),
               BoundaryRepulsion('fluid', ['member'], c0=C0, r0=R0)]),
        Group([FluidForceOnBody('member', ['fluid'], nu=NU, alpha=ALPHA,
                                c0=C0, r0=R0)]),
    ]
    SPHEvaluator([fluid, member], groups, dim=2, kernel=KERNEL).evaluate()
    return fluid, member


def _pairs():
    for d in range(2):
        for f in range(3):
            xdf = np.array([MEMBER['x'][d] - FLUID['x'][f],
                            MEMBER['y'][d] - FLUID['y'][f], 0.0])
            r = np.linalg.norm(xdf)
            if r < KERNEL.radius_scale * H:
                grad = [0.0, 0.0, 0.0]
                KERNEL.gradient(list(xdf), r, H, grad)
                yield d, f, xdf, r, KERNEL.kernel(list(xdf), r, H), \
                    np.array(grad)


def test_fluid_force_on_body_is_equal_and_opposite(evaluated):
    fluid, member = evaluated
    assert len(list(_pairs())) >= 4
    on_fluid = (np.asarray(FLUID['m'])[:, None] *
                np.c_[fluid.au, fluid.av]).sum(axis=0)
    on_body = np.c_[member.fx, member.fy].sum(axis=0)
    assert np.abs(on_body).max() > 0.1
    np.testing.assert_allclose(on_body, -on_fluid, rtol=1e-10)


def test_fluid_force_on_body_by_hand(evaluated):
    _, member = evaluated
    assert sum(r < R0 for *_, r, _, _ in _pairs()) == 1
    force = np.zeros((2, 3))
    xbar, gp = np.zeros((2, 3)), np.zeros((2, 3))
    for d, f, xdf, r, w, dw in _pairs():
        md, mf = MEMBER['m'][d], FLUID['m'][f]
        rd, rf = MEMBER['rho'][d], FLUID['rho'][f]
        vdf = np.array([MEMBER['u'][d] - FLUID['u'][f],
                        MEMBER['v'][d] - FLUID['v'][f], 0.0])
        pi = 0.0
        if vdf @ xdf < 0:
            pi = -ALPHA * C0 * H * (vdf @ xdf) / (r * r + 0.01 * H * H) / (
                0.5 * (rd + rf))
        force[d] -= md * mf * (MEMBER['p'][d] / rd ** 2 +
                               FLUID['p'][f] / rf ** 2 + pi) * dw
        ghost = np.array([MEMBER['ug'][d], MEMBER['vg'][d], 0.0])
        vf = np.array([FLUID['u'][f], FLUID['v'][f], 0.0])
        force[d] -= (md * mf * 4 * NU * (xdf @ dw) / ((rd + rf) * (
            r * r + VISCOUS_ETA * H * H))) * (vf - ghost)
        if r < R0:
            force[d] += mf * C0 ** 2 * (1 - r / R0) ** 2 / R0 * xdf / r
        xbar[d] += rf * xdf * w / MEMBER['wij'][d]
        gp[d] -= md * mf * dw / rd ** 2
    np.testing.assert_allclose(np.c_[member.fx, member.fy], force[:, :2],
                               rtol=1e-10)
    np.testing.assert_allclose(np.c_[member.xbar_x, member.xbar_y],
                               xbar[:, :2], rtol=1e-10)
    np.testing.assert_allclose(np.c_[member.gp_x, member.gp_y], gp[:, :2],
                               rtol=1e-10)


def test_boundary_repulsion_barrier_between_two_wall_particles():
    # Fluid particles on the normal through the midpoint of two wall
    # particles dx apart; BoundaryRepulsion only reads the wall, so each
    # feels it alone. The work of the push from outside its range to the
    # wall particles' line is the barrier of the docstring.
    dx, r0 = 0.1, 0.075
    depth = np.linspace(0.0, r0, 2001)
    wall = _array('wall', dict(x=[-0.5 * dx, 0.5 * dx], y=[0.0, 0.0],
                               m=[1.0, 1.0]), ())
    fluid = _array('fluid', dict(x=np.zeros_like(depth), y=depth,
                                 m=np.ones(depth.size)), ())
    SPHEvaluator([fluid, wall], [Group([BoundaryRepulsion(
        'fluid', ['wall'], c0=C0, r0=r0)])], dim=2,
        kernel=KERNEL).evaluate()
    np.testing.assert_allclose(fluid.au, 0.0, atol=1e-9)
    work = np.trapezoid(fluid.av, depth)
    barrier = 2 * C0 ** 2 / 3 * (1 - 0.5 * dx / r0) ** 3
    assert barrier == pytest.approx(0.0247 * C0 ** 2, rel=1e-3)
    assert work == pytest.approx(barrier, rel=1e-5)


def test_surface_repulsion_pushes_only_fluid_inside_the_surface_by_hand():
    # Two outer members with their surface normals and depths, and one
    # deeper member without them, which never pushes. The body moves down.
    member = get_particle_array(
        name='member', x=[0.0, 0.1, 0.0], y=[0.0, 0.0, -0.1],
        v=[-0.5, -0.5, -0.5], nx=[0.0, 0.6, 0.0], ny=[1.0, 0.8, 0.0],
        depth=[0.05, 0.04, 0.0], key=[7.0, 8.0, 9.0], h=np.full(3, H),
        m=np.ones(3))
    for prop in ('nz', 'nx2', 'ny2', 'nz2', 'nx3', 'ny3', 'nz3', 'fx', 'fy',
                 'fz'):
        member.add_property(prop)
    # Member 7 sits at a corner: its +x face is as near as its top.
    member.nx2[0] = 1.0
    fluid = get_particle_array(
        name='fluid', x=[0.01, 0.13, -0.01, 0.0, 0.1],
        y=[0.03, 0.02, -0.06, 0.07, 0.03], u=[0.1, 0.3, 0.0, 0.0, 3.0],
        v=[-2.0, -0.1, 0.0, 0.0, 3.5], m=[1.2, 0.9, 1.05, 1.0, 1.1],
        h=np.full(5, H))
    for prop in FLUID_PROPS + GUARD_FLUID_PROPS:
        if prop not in fluid.properties:
            fluid.add_property(prop)
    SPHEvaluator([fluid, member], [
        Group([SurfaceRepulsion('fluid', ['member'], c0=C0, r0=R0)]),
        Group([SurfaceRepulsionReaction('member', ['fluid'])]),
    ], dim=2, kernel=KERNEL).evaluate()
    k = C0 ** 2 / R0 ** 2
    # Heights above the nearest outer member's planes, the largest of
    # member 7's two: 0.02 below its top (0.04 inside its side); (0.03,
    # 0.02) from member 8 along (0.6, 0.8), less its depth 0.04. The third
    # is nearest the deep member; it lies 0.06 inside member 7's side face
    # but 0.061 from member 7, beyond r0 = 0.05, and is not pushed. The
    # fourth is 0.02 above the top. The last is 0.016 inside member 8's
    # plane but leaves it fast enough that the damping cancels the spring.
    s = np.array([0.03 - 0.05, 0.6 * 0.03 + 0.8 * 0.02 - 0.04,
                  -0.01 - 0.05, 0.07 - 0.05, 0.8 * 0.03 - 0.04])
    # Normal speeds relative to the body: in at 1.5 m/s, out at 0.5 m/s
    # and at 5 m/s.
    vn = np.array([-2.0 + 0.5, 0.6 * 0.3 + 0.8 * (-0.1 + 0.5), 0.0, 0.0,
                   0.6 * 3.0 + 0.8 * (3.5 + 0.5)])
    np.testing.assert_allclose(vn[[0, 1, 4]], [-1.5, 0.5, 5.0])
    within_r0 = np.array([1.0, 1.0, 0.0, 1.0, 1.0])
    pushed = within_r0 * (s < 0.0)
    normal = np.array([[0.0, 1.0], [0.6, 0.8], [1.0, 0.0], [0.0, 1.0],
                       [0.6, 0.8]])
    magnitude = pushed * np.maximum(0.0, -k * s - 2.0 * np.sqrt(k) * vn)
    push = magnitude[:, None] * normal
    # Spring plus damping, spring less damping, and none at all.
    assert magnitude[0] > -k * s[0] > 0.0
    assert 0.0 < magnitude[1] < -k * s[1]
    assert magnitude[4] == 0.0 and s[4] < 0.0
    np.testing.assert_allclose(fluid.guard_s, s, atol=1e-12)
    np.testing.assert_allclose(np.c_[fluid.au, fluid.av], push, rtol=1e-12,
                               atol=1e-9)
    np.testing.assert_allclose(fluid.guard_key, [7.0, 8.0, 7.0, 7.0, 8.0])
    mf = np.array([1.2, 0.9, 1.05, 1.0, 1.1])[:, None]
    reaction = np.array([-(mf * push)[[0, 2, 3]].sum(axis=0),
                         -(mf * push)[[1, 4]].sum(axis=0), [0.0, 0.0]])
    np.testing.assert_allclose(np.c_[member.fx, member.fy], reaction,
                               rtol=1e-12, atol=1e-9)


def test_solid_body_keeps_the_layers_the_kernel_sees():
    dx = 0.01
    xy, mass = solid_body(lambda x, y: (np.abs(x) < 0.1) & (np.abs(y) < 0.05),
                          (-0.1, -0.05), (0.1, 0.05), dx, 3, 2000.0,
                          origin=(0.0, 0.0))
    # A 20 x 10 block less its 14 x 4 core.
    assert xy[0].size == 200 - 56
    assert mass.mass == pytest.approx(2000.0 * 0.2 * 0.1)
    assert mass.inertia[2, 2] == pytest.approx(
        mass.mass * (0.2 ** 2 + 0.1 ** 2) / 12.0)
    assert np.allclose(mass.centre, 0.0, atol=1e-15)


def test_surface_layer_finds_the_nearest_point_of_the_surface():
    dx = 0.01

    def block(x, y):
        return (np.abs(x) < 0.03) & (np.abs(y) < 0.02)

    def disk(x, y):
        return np.hypot(x, y) < 0.1
    xy, _ = solid_body(block, (-0.03, -0.02), (0.03, 0.02), dx, 3, 1000.0,
                       origin=(0.0, 0.0))
    members = body_members('block', xy, dx, 1000.0, 1.2, block)
    assert members.get_number_of_particles() == 24
    np.testing.assert_array_equal(members.body_id, 0)
    np.testing.assert_allclose(members.m, 1000.0 * dx ** 2)
    i, j = np.round(xy[0] / dx - 0.5), np.round(xy[1] / dx - 0.5)
    normal = np.c_[members.nx, members.ny, members.nz]
    # A 6 x 4 block of cells: its 16 outer members lie half a spacing below
    # the nearest face, along that face's normal.
    outer = (i == -3) | (i == 2) | (j == -2) | (j == 1)
    np.testing.assert_allclose(members.depth, np.where(outer, 0.005, 0.0),
                               atol=1e-9)
    np.testing.assert_allclose(normal[~outer], 0.0)
    top = (j == 1) & (np.abs(i + 0.5) < 2)
    np.testing.assert_allclose(normal[top], [[0.0, 1.0, 0.0]] * 4,
                               atol=1e-12)
    # A corner member has both faces' normals; the others have one.
    corner = (i == 2) & (j == 1)
    second = np.c_[members.nx2, members.ny2, members.nz2]
    both = np.sort(np.r_[normal[corner], second[corner]], axis=0)
    np.testing.assert_allclose(both, [[0, 0, 0], [1, 1, 0]], atol=1e-12)
    assert np.count_nonzero(np.abs(second).sum(axis=1) > 0.5) == 4
    np.testing.assert_allclose(members.nx3, 0.0)
    # On a disk of 20 spacings, the normals are radial within the 5 degree
    # search, and the depth is the distance to the circle.
    xy, _ = solid_body(disk, (-0.1, -0.1), (0.1, 0.1), dx, 3, 1000.0,
                       origin=(0.0, 0.0))
    members = particle_array('disk', xy, dx, 1000.0, 1.2)
    add_surface_layer(members, disk, xy, dx)
    on = members.depth > 0.0
    r = np.hypot(xy[0], xy[1])[on]
    radial = np.c_[xy[0][on], xy[1][on]] / r[:, None]
    cos = np.sum(radial * np.c_[members.nx, members.ny][on], axis=1)
    assert np.degrees(np.arccos(np.clip(cos, -1, 1))).max() <= 2.5 + 1e-9
    np.testing.assert_allclose(members.depth[on], 0.1 - r, atol=1e-4)


def test_surface_layer_of_bodies_close_together_takes_one_inside_each():
    """Two disks of D/dx = 5 one spacing apart (the stirred tank's start
    them 1.5 apart): with their union as ``inside``, searches from the
    members facing the neighbour end inside it, two spacings out, and miss
    the nearest point; with one ``inside`` per body (by ``body_id``) every
    outer member's depth is its distance to its own circle."""
    dx, radius = 0.022, 0.055
    centres = [(0.0, 0.0), (2 * radius + dx, 0.0)]
    parts = [round_body(c, radius, dx, 3, 1050.0)[0] for c in centres]
    xy = [np.concatenate([p[k] for p in parts]) for k in range(2)]
    body = np.repeat([0, 1], [p[0].size for p in parts])

    def in_disk(c):
        return lambda x, y: (x - c[0]) ** 2 + (y - c[1]) ** 2 < radius ** 2
    each = [in_disk(c) for c in centres]
    centre = np.take(centres, body, 0)
    to_circle = radius - np.hypot(xy[0] - centre[:, 0], xy[1] - centre[:, 1])
    for inside, exact in (([each[0], each[1]], True),
                          (lambda x, y: each[0](x, y) | each[1](x, y),
                           False)):
        members = particle_array('disks', xy, dx, 1000.0, 1.2,
                                 body_id=body)
        add_surface_layer(members, inside, xy, dx)
        on = members.depth > 0.0
        error = np.abs(members.depth[on] - to_circle[on]).max()
        assert (error < 1e-5) == exact, error


def test_round_body_has_the_mass_of_the_fill_the_fluid_sees():
    dx, rho = 0.02, 1050.0
    # D/dx = 5: the lattice through the centre holds 21 points (1.07 of
    # pi R^2), the one half a spacing off 16 (0.81): the first is nearer.
    xy, mass = round_body((0.3, 0.4), 0.05, dx, 3, rho)
    assert xy[0].size == 21
    assert mass.mass == pytest.approx(rho * 21 * dx ** 2)
    assert np.allclose(mass.centre, (0.3, 0.4, 0.0), atol=1e-12)
    # R = 3 dx: through the centre, four points lie on the surface (25
    # inside, 0.88); half a spacing off in y, 26 (0.92), centred.
    xy, mass = round_body((0.3, 0.4), 0.06, dx, 3, rho)
    assert mass.mass == pytest.approx(rho * 26 * dx ** 2)
    assert np.allclose(mass.centre, (0.3, 0.4, 0.0), atol=1e-12)
    # A sphere of R = 2.5 dx: 60 points (0.92) rather than 81 (1.24), on a
    # lattice shifted in one axis; its inertia is made that of a sphere.
    xyz, mass = round_body((0.3, 0.4, 0.5), 0.05, dx, 3, rho)
    assert mass.mass == pytest.approx(rho * 60 * dx ** 3)
    assert np.allclose(mass.centre, (0.3, 0.4, 0.5), atol=1e-12)
    assert np.allclose(mass.inertia, mass.inertia[0, 0] * np.eye(3))
    # R = 10 dx: 3 layers of dummy particles, the core left out, mirror-
    # symmetric; the mass is still the whole fill's.
    xy, mass = round_body((0.0, 0.0), 0.2, dx, 3, rho)
    r = np.hypot(*xy)
    fill = mass.mass / (rho * dx ** 2)
    assert xy[0].size < fill
    assert r.min() > 0.2 - 3 * dx - dx and r.max() < 0.2
    assert abs(xy[0].sum()) < 1e-12 and abs(xy[1].sum()) < 1e-12
    assert fill == pytest.approx(np.pi * 0.2 ** 2 / dx ** 2, rel=0.01)
    # On a given lattice (the fluid's) instead of the nearest fill.
    xy, mass = round_body((0.3, 0.4), 0.05, dx, 3, rho, origin=(0.3, 0.4))
    assert xy[0].size == 16
    assert np.allclose(np.unique(np.round(xy[0] / dx, 9)),
                       [13.5, 14.5, 15.5, 16.5])


def _members(name, body_id=None, **arrays):
    """A member array for RigidBodies without a scheme: the given full
    arrays, forces and body ids (all 0 unless given)."""
    n = len(arrays['x'])
    arrays = {k: np.asarray(v, float) for k, v in arrays.items()}
    pa = get_particle_array(name=name, h=np.ones(n), **arrays)
    for prop in ('fx', 'fy', 'fz'):
        pa.add_property(prop)
    pa.add_property('body_id', type='int')
    if body_id is not None:
        pa.body_id[:] = body_id
    return pa


def test_prescribed_motion_is_followed_and_its_force_recorded():
    members = _members('b', x=[-0.1, 0.1], y=np.zeros(2), m=np.ones(2))
    bodies = RigidBodies(members, gravity=(0.0, -9.81, 0.0),
                         inertia=[np.diag([0.0, 0.02, 0.02])])
    bodies.prescribe(0, lambda t: ((2.0 * t, 0.0, 0.0), (0.0, 0.0, 3.0)))
    members.fx[:] = 5.0
    dt = 1e-3
    for n in range(100):
        t = n * dt
        bodies.kick(0.5 * dt, t + 0.5 * dt)
        bodies.drift(dt)
        bodies.sum_forces(t + dt)
        bodies.kick(0.5 * dt, t + dt)
    assert bodies.x[0, 0] == pytest.approx(0.1 ** 2, rel=1e-6)
    assert bodies.omega[0, 2] == pytest.approx(3.0, rel=1e-12)
    np.testing.assert_allclose(bodies.F_members[0], [10.0, 0.0, 0.0])
    # Force that makes the motion: 2 m/s^2 on 2 kg, against gravity too.
    np.testing.assert_allclose(bodies.F[0], [4.0, 0.0, 0.0], atol=1e-6)


def test_prescribed_spin_up_torque_has_its_gyroscopic_part():
    """T = I alpha + omega x L for a prescribed spin-up about z of a body
    whose inertia couples z to x and y: omega = (0, 0, 3), alpha = (0, 0, 2),
    I = [[1, 0, 0.1], [0, 1, 0.2], [0.1, 0.2, 2]] kg m^2 give L = (0.3, 0.6,
    6), I alpha = (0.2, 0.4, 4) and omega x L = (-1.8, 0.9, 0) at t = 0."""
    members = _members('b', x=[-0.1, 0.1], y=np.zeros(2), m=np.ones(2))
    inertia = np.array([[1.0, 0.0, 0.1], [0.0, 1.0, 0.2], [0.1, 0.2, 2.0]])
    bodies = RigidBodies(members, gravity=(0.0, 0.0, 0.0), inertia=[inertia])
    bodies.prescribe(0, lambda t: ((0.0, 0.0, 0.0), (0.0, 0.0, 3.0 + 2 * t)))
    bodies.kick(0.0, 0.0)
    bodies.sum_forces(0.0)
    np.testing.assert_allclose(bodies.L[0], [0.3, 0.6, 6.0], rtol=1e-12)
    np.testing.assert_allclose(bodies.T[0], [-1.6, 1.3, 4.0], rtol=1e-6)
    np.testing.assert_allclose(bodies.F[0], 0.0, atol=1e-9)


@pytest.mark.parametrize('example, cls', [
    ('floating_body', 'FloatingBody'),
    ('body_in_still_water', 'BodyInStillWater'),
    ('cube_water_entry_3d', 'CubeWaterEntry3D'),
])
def test_coupled_examples_name_a_bad_hdx(run_example, example, cls):
    with pytest.raises(ValueError, match='--hdx must be a positive number'):
        run_example(example, cls, '--hdx', '0')


@pytest.mark.slow
def test_neutral_body_in_still_water(run_example):
    """Buoyancy within 0.1 %, drift after release at most 0.01 D in 1 s, and
    a symmetric body that does not turn. At D/dx = 5, the resolution of the
    study's disks, cheaper than the example's default D/dx = 8 (the table
    in docs/validation.md); measured 4.8e-5, 0.0054 D and 1.25e-13 rad."""
    app = run_example('body_in_still_water', 'BodyInStillWater', '--dx',
                      '0.02')
    e = read_results(app.output_dir)['errors']
    assert e['buoyancy_rel'] < 2e-4
    assert e['drift_over_D'] <= 0.01
    assert e['max_angle_rad'] < 1e-11


@pytest.mark.slow
def test_heavy_body_resting_on_the_bottom_feels_its_buoyancy(run_example):
    """A square of twice the water density resting on the tank bottom
    (through DEM contact) stays there and the fluid pushes it up with
    rho_f g V, within 2 %."""
    app = run_example('body_in_still_water', 'BodyInStillWater', '--ratio',
                      '2', '--on-bottom', '--settle', '0', '--tf', '0.5')
    e = read_results(app.output_dir)['errors']
    assert e['buoyancy_rel'] < 0.02
    assert e['drift_over_D'] < 0.01
    assert e['fluid_inside_body'] == 0


@pytest.mark.slow
def test_light_disk_sinks_at_the_study_resolution(run_example):
    """A disk of density 1050 at D/dx = 5, held 0.5 s, then free: it sinks
    (0.034 m/s at 1 s; with the exact disk mass instead of its fill's it
    rose at 0.01 m/s), and the fluid's force is the weight it balances."""
    app = run_example('body_in_still_water', 'BodyInStillWater', '--shape',
                      'disk', '--ratio', '1.05', '--dx', '0.02', '--settle',
                      '0.5', '--tf', '1.0')
    e = read_results(app.output_dir)['errors']
    assert e['final_vertical_velocity'] == pytest.approx(-0.034, abs=0.004)
    assert e['fluid_inside_body'] == 0
    # Nearly at its terminal speed, the disk's weight is 1.05 buoyancies.
    assert 0.03 < e['buoyancy_rel'] < 0.06
    # Post-processing alone gives the same numbers and keeps the version of
    # the code that ran (here marked), naming its own besides.
    path = os.path.join(app.output_dir, 'results.json')
    with open(path) as f:
        res = json.load(f)
    res['code_version'] = 'run-version'
    with open(path, 'w') as f:
        json.dump(res, f)
    again = load_example('body_in_still_water').BodyInStillWater()
    with pytest.raises(SystemExit):
        again.run(['-q', '--post-process', app.info_filename])
    res = read_results(app.output_dir)
    assert res['errors'] == e
    assert res['code_version'] == 'run-version'
    assert res['post_processed_with']


# ----------------------------------------------------------------------------
# Lean assembly
FLUID_SCENE = dict(dim=2, fluids=['fluid'], walls=['wall'], rho0=1000.0,
                   c0=20.0, h0=0.01, nu=1e-6, gravity=(0.0, -9.81, 0.0))


def test_immersed_body_is_a_boundary_of_the_fluid():
    rows = equation_rows(SPHDEMScheme(rigid_bodies=['body'], **FLUID_SCENE))
    assert ('ContinuityEquation', 'fluid', ('fluid', 'wall', 'body')) in rows
    assert ('PressureGradient', 'fluid', ('fluid', 'wall', 'body')) in rows
    assert ('LaminarViscosityGhost', 'fluid', ('wall', 'body')) in rows
    assert ('AdamiWallState', 'body', ('fluid',)) in rows
    assert ('FluidForceOnBody', 'body', ('fluid',)) in rows
    # The safeguard: the walls' by proximity, the body's at its surface.
    assert ('BoundaryRepulsion', 'fluid', ('wall',)) in rows
    assert ('SurfaceRepulsion', 'fluid', ('body',)) in rows
    assert ('SurfaceRepulsionReaction', 'body', ('fluid',)) in rows
    by_proximity = equation_rows(SPHDEMScheme(
        rigid_bodies=['body'], body_guard='proximity', **FLUID_SCENE))
    assert ('BoundaryRepulsion', 'fluid', ('wall', 'body')) in by_proximity
    assert not {'SurfaceRepulsion', 'SurfaceRepulsionReaction'} & \
        {r[0] for r in by_proximity}
    # No DEM sphere contact or sphere-surface reaction without spheres.
    assert not {'HertzSphereContact', 'HertzSurfaceReaction'} & \
        {r[0] for r in rows}


def test_surface_safeguard_keys_are_unique_over_the_bodies():
    scheme = SPHDEMScheme(rigid_bodies=['disks', 'plate'], **FLUID_SCENE)
    dx = 0.01
    made = []
    for name, inside, lo, hi in (
            ('disks', lambda x, y: np.hypot(x, y) < 0.03, (-0.03, -0.03),
             (0.03, 0.03)),
            ('plate', lambda x, y: (np.abs(x) < 0.05) & (np.abs(y - 0.1) <
                                                         0.01),
             (-0.05, 0.09), (0.05, 0.11))):
        xy, mass = solid_body(inside, lo, hi, dx, 3, 1200.0,
                              origin=(0.0, 0.0))
        members = particle_array(name, xy, dx, 1000.0, 1.2,
                                 body_id=np.zeros(xy[0].size, int))
        add_surface_layer(members, inside, xy, dx)
        scheme.setup_properties([members])
        scheme.make_rigid_bodies(members, name=name + '_bodies',
                                 mass_properties=[mass])
        made.append(members)
    keys = np.concatenate([m.key for m in made])
    np.testing.assert_array_equal(keys, np.arange(keys.size))
    bare = particle_array('disks', [np.zeros(1), np.zeros(1)], dx, 1000.0,
                          1.2, body_id=np.zeros(1, int))
    scheme.setup_properties([bare])
    with pytest.raises(ValueError, match='add_surface_layer'):
        scheme.make_rigid_bodies(bare, mass_properties=[mass])


def test_fixed_bodies_are_walls_without_rigid_body_integration():
    scheme = SPHDEMScheme(**{**FLUID_SCENE, 'walls': ['wall', 'obstacle']})
    scheme.configure_solver(tf=1.0)
    integrator = scheme.solver.integrator
    assert type(integrator) is KickDriftKickIntegrator
    assert 'FluidForceOnBody' not in {r[0] for r in equation_rows(scheme)}
    moving = SPHDEMScheme(rigid_bodies=['body'], **FLUID_SCENE)
    moving.configure_solver(tf=1.0)
    assert isinstance(moving.solver.integrator, RigidBodyKDKIntegrator)


def _disk_bodies(centres, velocities, mass=2.0):
    (x, y), (u, v) = zip(*centres), zip(*velocities)
    members = _members('disks', body_id=[0, 1], x=x, y=y, u=u, v=v,
                       m=np.full(2, mass))
    return RigidBodies(members, inertia=[np.eye(3)] * 2)


def test_body_contact_is_hertz_with_damping():
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material, hertz_damping_coefficient
    from sph_dem.scheme import PlaneWall
    glass = Material(5e9, 0.25, 2500.0)
    bodies = _disk_bodies([(0.0, 0.2), (0.0195, 0.2)], [(0.1, 0), (-0.1, 0)])
    contact = BodyContact(glass, radius=[0.01, 0.01], restitution=0.6,
                          planes=[PlaneWall((0, 0.0, 0), (0, 1, 0))],
                          wall_material=glass)
    F, T = contact.forces(bodies)
    e_star = 1.0 / (2 * (1 - 0.25 ** 2) / 5e9)
    kn = 4.0 / 3.0 * e_star * np.sqrt(0.005)
    delta = 0.0005
    gamma = hertz_damping_coefficient(0.6) * np.sqrt(1.0 * kn)
    fn = kn * delta ** 1.5 + gamma * delta ** 0.25 * 0.2
    np.testing.assert_allclose(F[1], [fn, 0, 0], rtol=1e-12)
    np.testing.assert_allclose(F[0], -F[1], rtol=1e-12)
    assert np.all(T == 0.0)
    assert contact.max_overlap == pytest.approx(0.05)
    # Far from the floor: no wall force.
    assert F[0, 1] == 0.0


def test_contact_cross_product_has_the_bits_of_numpy_cross():
    """The contact loops' own cross product must not change a run: bit for
    bit the result of ``np.cross``, on vectors of mixed magnitudes (a
    different formula, e.g. with a fused or reordered product, would round
    differently on some of them)."""
    from sph_dem.body_contact import cross
    rng = np.random.default_rng(5)
    for _ in range(200):
        a, b = rng.normal(size=3) * 10.0 ** rng.integers(-6, 6, 3), \
            rng.normal(size=3) * 10.0 ** rng.integers(-6, 6, 3)
        assert np.array_equal(cross(a, b), np.cross(a, b))
    assert np.array_equal(cross(np.array([1.0, 0, 0]), np.array([0, 1.0, 0])),
                          [0.0, 0.0, 1.0])


def test_bodies_starting_inside_the_contact_gap_are_refused():
    """Disks placed 0.5 mm apart with a 1 mm contact gap would be thrown
    apart by the Hertz force of the whole 0.5 mm in the first step."""
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material
    glass = Material(5e9, 0.25, 2500.0)
    bodies = _disk_bodies([(0.0, 0.2), (0.0205, 0.2)], [(0, 0), (0, 0)])
    members = bodies.members

    def contact():
        return BodyContact(glass, radius=[0.01, 0.01], gap=1e-3)
    with pytest.raises(ValueError, match='contact gap'):
        RigidBodies(members, inertia=[np.eye(3)] * 2, contact=contact())
    members.x[1] = 0.0211          # 0.1 mm beyond the gap: accepted
    ok = RigidBodies(members, inertia=[np.eye(3)] * 2, contact=contact())
    assert ok.contact.largest_overlap == 0.0


@pytest.mark.slow
def test_forced_wedge_slamming_force_lies_between_the_theories(run_example):
    """A wedge driven into water at 5.05 m/s: over 2-10 ms the slamming
    force lies between von Karman's (no pile-up) and Wagner's, as the
    similarity solution of Zhao & Faltinsen does; at this coarse dx
    (20 mm) measured 0.746 of Wagner's (0.661 at 10 mm, docs/
    validation.md)."""
    app = run_example('wedge_entry', 'WedgeEntry', '--mode', 'forced',
                      '--dx', '0.02', '--tf', '0.01')
    e = read_results(app.output_dir)['errors']
    assert 1.0 < e['force_over_von_karman']
    assert e['force_over_wagner'] < 1.0
    assert e['force_over_wagner'] == pytest.approx(0.746, abs=0.02)


def _collide(substeps, dt, e=0.7, released=False):
    """Two 20 g disk bodies meeting head-on at 1 m/s under gravity across
    their line of centres; 3 ms. ``released``: each body has a prescribed
    motion that has ended (a body held still for no time)."""
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material
    bodies = _disk_bodies([(0.0, 0.2), (0.0205, 0.2)], [(0.5, 0), (-0.5, 0)],
                          mass=0.01)
    bodies.gravity = np.array([-9.81, 0.0, 0.0])
    bodies.contact = BodyContact(Material(1e8, 0.3, 2500.0),
                                 radius=[0.01, 0.01], restitution=e)
    bodies.substeps = substeps
    if released:
        for b in range(2):
            bodies.prescribe(b, lambda t: None)
    return _step_for(bodies, dt, 3e-3)


def _step_for(bodies, dt, duration, fluid_force=lambda: None):
    """Kick-drift-kick of the bodies alone for ``duration``;
    ``fluid_force`` sets the members' forces before each sum."""
    fluid_force()
    bodies.sum_forces()
    for _ in range(int(round(duration / dt))):
        bodies.kick(0.5 * dt)
        bodies.drift(dt)
        fluid_force()
        bodies.sum_forces()
        bodies.kick(0.5 * dt)
    return bodies


def test_contact_substeps_give_the_single_rate_result():
    """Head-on collision of two disk bodies (restitution 0.7, contact time
    about 1 ms) under a slow force (gravity along the line of centres):
    50 contact sub-steps in each 0.5 ms step give the rebound of 500
    single steps of 6 us, and the requested restitution."""
    fine = _collide(1, 6e-6)
    sub = _collide(50, 5e-4)
    for b in (fine, sub):       # measured 0.6998 and 0.7007
        assert b.v[0, 0] - b.v[1, 0] == pytest.approx(-0.7 * 1.0, rel=3e-3)
    np.testing.assert_allclose(sub.v, fine.v, atol=1e-3)   # 4.2e-4
    np.testing.assert_allclose(sub.x, fine.x, atol=2e-6)
    # The same 0.5 ms step without sub-steps does not resolve the contact:
    # the disks fly apart faster than they came.
    coarse = _collide(1, 5e-4)
    assert coarse.v[1, 0] - coarse.v[0, 0] > 2.0


def test_a_body_whose_prescribed_motion_has_ended_feels_its_contacts():
    """Once its prescription ends, a body is free in the contact sub-steps
    too. They had kept such a body out, so a disk held for no time at the
    bottom of a tank sank through the floor's contact
    (docs/stability.md)."""
    free = _collide(50, 5e-4)
    released = _collide(50, 5e-4, released=True)
    assert released.v[1, 0] - released.v[0, 0] > 0.3
    np.testing.assert_array_equal(released.v, free.v)
    np.testing.assert_array_equal(released.x, free.x)


def test_body_friction_turns_sliding_into_rolling():
    """A disk body sliding at 1 m/s along a floor with mu = 0.3 ends
    rolling at 2/3 of its speed (I = m R^2 / 2), with omega R = -u."""
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material
    from sph_dem.scheme import PlaneWall
    R, m = 0.05, 1.0
    members = _members('disk', x=[0.0], y=[R], u=[1.0], m=[m])
    bodies = RigidBodies(members, gravity=(0.0, -9.81, 0.0), inertia=[
        m * R * R * np.diag([0.25, 0.25, 0.5])])
    rubber = Material(1e7, 0.3, 1000.0)
    bodies.contact = BodyContact(rubber, radius=[R], restitution=0.5,
                                 wall_restitution=0.5, wall_friction=0.3,
                                 planes=[PlaneWall((0, 0, 0), (0, 1, 0))],
                                 wall_material=rubber)
    dt = bodies.contact.time_step(bodies)
    t = 0.0
    bodies.sum_forces(t)
    while t < 0.3:
        bodies.kick(0.5 * dt)
        bodies.drift(dt)
        t += dt
        bodies.sum_forces(t)
        bodies.kick(0.5 * dt)
    assert bodies.v[0, 0] == pytest.approx(2.0 / 3.0, rel=0.01)
    assert bodies.omega[0, 2] * R == pytest.approx(-bodies.v[0, 0], rel=0.01)
    # One history: the disk and the floor.
    assert list(bodies.contact.history) == [(0, 'plane', 0)]


def test_disk_comes_to_rest_on_an_obstacle_that_carries_its_weight():
    """A disk body dropped onto a plate made of particles (a prescribed,
    still body) settles on its surface, half a spacing above the outer
    particles, and the plate carries the disk's weight."""
    from sph_dem.body_contact import BodyContact, Obstacle
    from sph_dem.geometry import surface_normals
    from sph_dem.materials import Material
    dx, R, m = 0.01, 0.05, 2.0

    def slab(x, y):
        return (np.abs(x) < 0.2) & (np.abs(y + 0.03) < 0.03)
    xy, _ = solid_body(slab, (-0.2, -0.06), (0.2, 0.0), dx, 3, 1.0,
                       origin=(0.0, 0.0))
    plate_pa = _members('plate', x=xy[0], y=xy[1], m=np.ones(xy[0].size))
    disk_pa = _members('disk', x=[0.0], y=[R + 0.01], m=[m])
    plate = RigidBodies(plate_pa, inertia=[np.eye(3)])
    plate.prescribe(0, lambda t: ((0, 0, 0), (0, 0, 0)))
    steel = Material(2e9, 0.3, 7800.0)
    obstacle = Obstacle(plate, surface_normals(slab, xy, dx), steel, 0.5 * dx)
    disk = RigidBodies(disk_pa, gravity=(0, -9.81, 0), inertia=[
        m * R * R * np.diag([0.25, 0.25, 0.5])])
    disk.contact = BodyContact(steel, radius=[R], obstacles=[obstacle],
                               wall_restitution=0.3)
    dt, t = 4e-5, 0.0           # 50 steps per contact
    disk.sum_forces(t)
    while t < 0.15:
        disk.kick(0.5 * dt)
        disk.drift(dt)
        t += dt
        disk.sum_forces(t)
        disk.kick(0.5 * dt)
    # On the surface (y = 0), less the static Hertz overlap under its weight.
    kn = 4.0 / 3.0 * (2e9 / (2 * (1 - 0.09))) * np.sqrt(R)
    assert disk.x[0, 1] == pytest.approx(R - (m * 9.81 / kn) ** (2 / 3),
                                         abs=1e-7)
    np.testing.assert_allclose(obstacle.force[0], [0, -m * 9.81, 0],
                               rtol=1e-3, atol=1e-6)
    assert abs(disk.v[0, 1]) < 1e-3


def test_disk_at_a_corner_of_an_obstacle_is_pushed_from_the_corner():
    """A disk below and beside the bottom corner of a paddle made of
    particles touches the corner point: the force is the Hertz force of the
    distance to the corner, along the line from the corner to the centre.
    (The plane of the nearest member's face reached past the corner.)"""
    from sph_dem.body_contact import BodyContact, Obstacle
    from sph_dem.geometry import surface_normals
    from sph_dem.materials import Material
    dx, R = 0.01, 0.05

    def paddle(x, y):
        return (np.abs(x) < 0.02) & (y > 0.0) & (y < 0.2)
    xy, _ = solid_body(paddle, (-0.02, 0.0), (0.02, 0.2), dx, 3, 1.0,
                       origin=(0.0, 0.0))
    plate = RigidBodies(_members('paddle', x=xy[0], y=xy[1],
                                 m=np.ones(xy[0].size)), inertia=[np.eye(3)])
    plate.prescribe(0, lambda t: ((0, 0, 0), (0, 0, 0)))
    steel = Material(2e9, 0.3, 7800.0)
    obstacle = Obstacle(plate, surface_normals(paddle, xy, dx), steel,
                        0.5 * dx)
    corner = np.array([0.02, 0.0])
    centre = corner + 0.03 * np.array([1.0, -1.0])
    disk = RigidBodies(_members('disk', x=[centre[0]], y=[centre[1]], m=[1.0]),
                       inertia=[np.eye(3)])
    contact = BodyContact(steel, radius=[R], obstacles=[obstacle])
    F, _ = contact.forces(disk)
    kn = 4.0 / 3.0 * (2e9 / (2 * (1 - 0.09))) * np.sqrt(R)
    fn = kn * (R - 0.03 * np.sqrt(2.0)) ** 1.5
    np.testing.assert_allclose(F[0], fn * np.array([1, -1, 0]) / np.sqrt(2),
                               rtol=1e-9)
    np.testing.assert_allclose(obstacle.force[0], -F[0], rtol=1e-12)


def _collide_immersed(substeps, dt, added_mass=0.01):
    """Two 10 g disk bodies meeting head-on at 1 m/s under gravity along
    their line of centres, each pushing a fluid that is pure added mass:
    the dummy particle at each centre feels F = -G (xbar . a) with
    G xbar^T = ``added_mass`` along x (the implicit solve's B); 3 ms."""
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material
    members = _members('disks', body_id=[0, 1], x=[0.0, 0.0205],
                       y=[0.2, 0.2], u=[0.5, -0.5], v=[0.0, 0.0],
                       m=np.full(2, 0.01))
    for prop in ('xbar_x', 'xbar_y', 'xbar_z', 'gp_x', 'gp_y', 'gp_z',
                 'au', 'av', 'aw'):
        members.add_property(prop)
    members.xbar_x[:] = 1.0
    members.gp_x[:] = added_mass
    bodies = RigidBodies(members, mass_properties=[
        MassProperties(0.01, (x, 0.2, 0.0), np.eye(3)) for x in (0, 0.0205)])
    bodies.gravity = np.array([-9.81, 0.0, 0.0])
    bodies.contact = BodyContact(Material(1e8, 0.3, 2500.0),
                                 radius=[0.01, 0.01], restitution=0.7)
    bodies.substeps = substeps

    def fluid_force():
        members.fx[:] = -members.gp_x * members.xbar_x * members.au

    return _step_for(bodies, dt, 3e-3, fluid_force)


def test_body_contact_input_errors_name_the_fix():
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material
    from sph_dem.scheme import box_planes
    pvc, floor = Material(3e9, 0.38, 1400.0), box_planes((0, 0), (1, 1),
                                                         ('-y',))
    with pytest.raises(ValueError, match='plane walls need wall_material'):
        BodyContact(pvc, planes=floor)
    with pytest.raises(ValueError, match='give radius .* or point_radius'):
        BodyContact(pvc, planes=floor, wall_material=pvc)
    with pytest.raises(ValueError, match='obstacles .* give radius'):
        BodyContact(pvc, point_radius=0.01, obstacles=[object()])


def test_contact_substeps_move_the_added_mass_of_an_immersed_body():
    """The same collision with bodies that carry as much added mass as
    their own: 50 contact sub-steps of each 0.5 ms step give the motion of
    500 single-rate steps of 6 us (contact and fluid in one implicit solve),
    and the fluid's force at the end is the added mass times the body's
    acceleration. Kicking the sub-stepped contact with the body's mass
    alone missed the fine run's velocities by 0.06 m/s (they agree to 2e-4)."""
    fine = _collide_immersed(1, 6e-6)
    sub = _collide_immersed(50, 5e-4)
    assert fine.v[1, 0] - fine.v[0, 0] > 0.3       # they have rebounded
    assert sub.x[1, 0] - sub.x[0, 0] > 0.02         # and are apart
    np.testing.assert_allclose(sub.v, fine.v, atol=5e-4)   # 2.2e-4
    np.testing.assert_allclose(sub.x, fine.x, atol=2e-6)
    # After the contact the bodies fall with g M / (M + B) = g / 2.
    np.testing.assert_allclose(sub.F_members[:, 0], -0.01 * (-9.81 / 2),
                               rtol=1e-6)


@pytest.mark.parametrize('e, tol', [(0.9, 0.005), (0.5, 0.005), (0.1, 0.02)])
def test_body_collision_gives_the_requested_restitution(e, tol):
    """The head-on collision above in 50 contact sub-steps of 10 us (80 in
    its 0.8 ms contact): the rebound speed over the approach speed is the
    requested restitution. The contact law takes the bodies' half-step
    velocity, which lags by half a sub-step: measured, -1.1 % at e = 0.1
    and +0.1 % at the study's 0.5 (at 40 a contact: -1.7 % and +0.3 %)."""
    b = _collide(50, 5e-4, e=e)
    assert b.v[1, 0] - b.v[0, 0] == pytest.approx(e, rel=tol)
