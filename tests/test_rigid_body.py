"""Rigid bodies: inertia, force and torque sums, free rotation, gravity."""

import os

import numpy as np
import pytest
from pysph.base.utils import get_particle_array

from sph_dem.analysis import read_results
from sph_dem.rigid_body import (RigidBodies, cross_rows, orthonormalise,
                                rotation)
from sph_dem.scheme import MEMBER_PROPS, SPHDEMScheme

from test_scheme import names


def two_bodies():
    """A 2-particle dumbbell (body 0) and a 3-particle triangle (body 1)."""
    pa = get_particle_array(
        name='members', x=np.array([0.0, 1.0, 5.0, 6.0, 5.0]),
        y=np.array([0.0, 0.0, 0.0, 0.0, 2.0]), z=np.zeros(5),
        m=np.array([1.0, 3.0, 1.0, 1.0, 2.0]), h=np.ones(5))
    SPHDEMScheme(dim=3, rigid_bodies=['members'])._ensure_properties(
        pa, MEMBER_PROPS, clean=False)
    pa.body_id[:] = [0, 0, 1, 1, 1]
    return pa


def test_mass_centre_and_inertia_from_the_members():
    b = RigidBodies(two_bodies())
    np.testing.assert_allclose(b.M, [4.0, 4.0])
    np.testing.assert_allclose(b.x[0], [0.75, 0, 0])
    np.testing.assert_allclose(b.x[1], [5.25, 1.0, 0])
    # Dumbbell: I_yy = I_zz = 1 * 0.75^2 + 3 * 0.25^2, I_xx = 0.
    np.testing.assert_allclose(np.diag(b.I_body[0])[1:], [0.75, 0.75])
    # Triangle: I_zz = sum m (x^2 + y^2) about its centre.
    r = np.array([[-0.25, -1], [0.75, -1], [-0.25, 1]])
    izz = np.sum(np.array([1, 1, 2]) * np.sum(r ** 2, axis=1))
    assert b.I_body[1][2, 2] == pytest.approx(izz)
    assert b.I_body[1][0, 1] == pytest.approx(-np.sum(
        np.array([1, 1, 2]) * r[:, 0] * r[:, 1]))


def test_force_and_torque_sums():
    pa = two_bodies()
    b = RigidBodies(pa)
    pa.fx[:] = [0, 0, 1, 0, 0]
    pa.fy[:] = [1, 2, 0, 0, 3]
    b.sum_forces()
    np.testing.assert_allclose(b.F, [[0, 3, 0], [1, 3, 0]])
    # Body 0: torque_z = sum (x - 0.75) fy = -0.75 + 0.25 * 2
    # Body 1: r x f for (1, 0) at (-0.25, -1) and (0, 3) at (-0.25, 1)
    np.testing.assert_allclose(b.T[:, 2], [-0.25, 1.0 - 0.75])


def test_rotation_is_orthonormal_and_exact():
    w = np.array([[0.0, 0.0, 2.0], [1.0, -2.0, 0.5]])
    R = rotation(w, 0.3)
    np.testing.assert_allclose(R @ np.transpose(R, (0, 2, 1)),
                               np.tile(np.eye(3), (2, 1, 1)), atol=1e-15)
    np.testing.assert_allclose(R[0][:2, :2], [[np.cos(0.6), -np.sin(0.6)],
                                              [np.sin(0.6), np.cos(0.6)]])
    # Body 1 by hand (Rodrigues): R = 1 + sin(a) K + (1 - cos(a)) K^2 about
    # the unit axis k of w, a = |w| dt; it leaves its axis where it is.
    a = 0.3 * np.sqrt(1 + 4 + 0.25)
    k = w[1] / np.linalg.norm(w[1])
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    np.testing.assert_allclose(R[1], np.eye(3) + np.sin(a) * K +
                               (1 - np.cos(a)) * K @ K, atol=1e-15)
    np.testing.assert_allclose(R[1] @ w[1], w[1], atol=1e-15)
    assert np.linalg.det(R[1]) == pytest.approx(1.0, abs=1e-15)
    # Re-orthonormalising a slightly skewed rotation gives the rotation
    # back (to the skew), not just any orthonormal matrix.
    skewed = R + 1e-6 * np.random.default_rng(0).normal(size=R.shape)
    Q = orthonormalise(skewed)
    np.testing.assert_allclose(Q @ np.transpose(Q, (0, 2, 1)),
                               np.tile(np.eye(3), (2, 1, 1)), atol=1e-14)
    np.testing.assert_allclose(Q, R, atol=5e-6)


def test_row_cross_product_has_the_bits_of_numpy_cross():
    """The bodies' own row-wise cross product must not change a run: bit
    for bit ``np.cross`` on rows of mixed magnitudes, also with one side a
    single 3-vector, and the right-handed unit triple."""
    rng = np.random.default_rng(7)
    a = rng.normal(size=(500, 3)) * 10.0 ** rng.integers(-6, 6, (500, 3))
    b = rng.normal(size=(500, 3)) * 10.0 ** rng.integers(-6, 6, (500, 3))
    assert np.array_equal(cross_rows(a, b), np.cross(a, b))
    assert np.array_equal(cross_rows(a[3], b), np.cross(a[3], b))
    assert np.array_equal(cross_rows(a, b[4]), np.cross(a, b[4]))
    assert np.array_equal(cross_rows(a[3], b[4]), np.cross(a[3], b[4]))
    # Its result is a transposed (Fortran-ordered) array: as an argument too.
    assert np.array_equal(cross_rows(a, cross_rows(a, b)),
                          np.cross(a, np.cross(a, b)))
    assert np.array_equal(cross_rows(np.eye(3), np.roll(np.eye(3), -1, 0)),
                          np.roll(np.eye(3), -2, 0))


def test_rigid_body_only_scene_is_lean():
    s = SPHDEMScheme(dim=3, rigid_bodies=['brick'])
    assert names(s) == {'DEMBodyForce'}
    s.configure_solver(tf=1.0)
    assert type(s.solver.integrator).__name__ == 'RigidBodyKDKIntegrator'


def test_rigid_body_only_step_turns_the_fastest_body_by_max_angle():
    """Bodies alone: the step turns the fastest body by ``max_angle``
    (0.02 rad at 4 rad/s: 5 ms); bodies that do not spin keep the step
    given to the solver, not an infinite one."""
    for omega, dt in (([[0.0, 0.0, 4.0], [0.0, 1.0, 0.0]], 0.005),
                      (None, 1e-3)):
        s = SPHDEMScheme(dim=3, rigid_bodies=['members'])
        s.configure_solver(tf=1.0, dt=1e-3)
        s.make_rigid_bodies(two_bodies(), omega=omega)
        assert s.solver.dt == pytest.approx(dt)


@pytest.mark.slow
def test_free_brick_conserves_momentum_and_energy_over_100_turns(
        run_example):
    app = run_example('rigid_body_free_rotation', 'FreeRotation')
    err = read_results(app.output_dir)['errors']
    assert err['angular_momentum_rel'] < 1e-12
    assert err['kinetic_energy_rel'] < 3e-5      # measured 1.19e-5
    assert err['orthonormality'] < 1e-13         # measured 1.3e-15


@pytest.mark.slow
def test_thrown_brick_follows_the_parabola_without_spurious_warnings(
        tmp_path):
    """Run from the command line as a user runs it: the parabola, and
    neither PySPH's warning that the bodies' array has h = 0 (it holds one
    particle per body, in no kernel sum) nor h5py's deprecation of the empty
    datasets PySPH writes at each output."""
    import subprocess
    import sys

    from conftest import ROOT
    out = str(tmp_path / 'brick')
    proc = subprocess.run(
        [sys.executable, os.path.join(ROOT, 'examples',
                                      'rigid_body_free_rotation.py'),
         '-q', '-d', out, '--gravity', '--rotations', '2'],
        capture_output=True, text=True, check=True)
    assert read_results(out)['errors']['trajectory_rel'] < 1e-12  # 1.8e-14
    assert "'h' for particle array" not in proc.stderr
    assert 'without passing data or dtype' not in proc.stderr
