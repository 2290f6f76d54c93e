"""Spheres against particle-made body surfaces: a smooth, Hertzian force."""

import numpy as np
import pytest
from pysph.base.kernels import CubicSpline
from pysph.base.utils import get_particle_array
from pysph.sph.equation import Group
from pysph.tools.sph_evaluator import SPHEvaluator

from sph_dem.contact import (DEMBodyForce, HertzSurfaceContact,
                             HertzSurfaceReaction)
from sph_dem.geometry import sphere_array
from sph_dem.materials import Material, effective_modulus
from sph_dem.scheme import (ContactModel, MEMBER_PROPS, SPHERE_PROPS,
                            SURFACE_PROPS, SPHDEMScheme)

from test_scheme import names

R, DX, DELTA = 0.01, 0.0025, 2e-5
BALL = Material(E=1e8, nu=0.3, rho=2000.0)
WALL = Material(E=5e9, nu=0.25)
N = 21          # sphere positions across one particle spacing


def _wall(name, dim):
    """A flat particle wall in the plane y = 0 (a line in 2D), normal +y."""
    ticks = np.arange(-12, 13) * DX
    if dim == 3:
        x, z = [a.ravel() for a in np.meshgrid(ticks, ticks, indexing='ij')]
    else:
        x, z = ticks, np.zeros_like(ticks)
    n = x.size
    pa = get_particle_array(name=name, x=x, y=np.zeros(n), z=z,
                            m=np.ones(n), h=np.full(n, DX))
    for prop in MEMBER_PROPS + SURFACE_PROPS:
        if isinstance(prop, str) and prop not in pa.properties:
            pa.add_property(prop)
    pa.ny[:] = 1.0
    pa.area[:] = DX ** (dim - 1)
    pa.E[:], pa.poisson[:] = WALL.E, WALL.nu
    return pa


def _balls(name, dim):
    """N spheres at rest, overlapping the wall by DELTA, shifted along x
    over one spacing (in 3D diagonally in z too); they need not be apart, as
    no sphere-sphere contact is evaluated."""
    s = np.linspace(0.0, DX, N)
    z = 0.37 * s if dim == 3 else 0.0 * s
    pa = sphere_array(name, [s, np.full(N, R - DELTA), z], R, BALL, 3)
    for prop in SPHERE_PROPS:
        if prop not in pa.properties:
            pa.add_property(prop)
    pa.h[:] = R
    return pa


@pytest.fixture(scope='module')
def forces():
    arrays = [_wall('wall3', 3), _wall('wall2', 2), _balls('ball3', 3),
              _balls('ball2', 2)]
    groups = [Group([DEMBodyForce('ball3', None),
                     HertzSurfaceContact('ball3', ['wall3'], alpha=0.0,
                                         dim=3),
                     DEMBodyForce('ball2', None),
                     HertzSurfaceContact('ball2', ['wall2'], alpha=0.0,
                                         dim=2)]),
              Group([DEMBodyForce('wall3', None),
                     HertzSurfaceReaction('wall3', ['ball3'], alpha=0.0,
                                          dim=3)])]
    SPHEvaluator(arrays, groups, dim=3, kernel=CubicSpline(dim=3)).evaluate()
    return {pa.name: pa for pa in arrays}


def test_normal_force_is_smooth_and_hertzian(forces):
    hertz = 4 / 3 * effective_modulus(BALL, WALL) * np.sqrt(R) * DELTA ** 1.5
    for name in ('ball3', 'ball2'):
        fy = forces[name].fy
        assert (fy.max() - fy.min()) / fy.mean() < 0.05, name
        assert fy.mean() == pytest.approx(hertz, rel=0.02), name
        assert np.abs(forces[name].fx).max() < 1e-9 * hertz


def test_reaction_is_equal_and_opposite(forces):
    # All N spheres push on the same wall: its total force is -sum of theirs.
    assert forces['wall3'].fy.sum() == pytest.approx(
        -forces['ball3'].fy.sum(), rel=1e-10)


def test_spheres_and_bodies_scene_has_surface_contact():
    s = SPHDEMScheme(dim=3, spheres=['balls'], rigid_bodies=['tank'],
                     contact=ContactModel())
    assert {'HertzSurfaceContact', 'HertzSurfaceReaction'} <= names(s)
    assert 'HertzSurfaceContact' not in names(SPHDEMScheme(
        dim=3, spheres=['balls'], contact=ContactModel()))


def test_patch_on_the_sphere_centres_normal_keeps_its_weight():
    """A centre on the patch particle's normal: r2 = xn^2, which rounding
    can put a hair below it (a negative tangential offset squared). The
    patch keeps its full weight instead of a NaN (compiled) or a math error
    (Python)."""
    import math

    from sph_dem.contact import patch_contact_force
    xn = 0.0300000001
    args = (0.01, 0.031, 1.0, 1e9, 0.0, 0.0, 3)
    exact = patch_contact_force(xn, xn * xn, *args)
    below = patch_contact_force(xn, math.nextafter(xn * xn, 0.0), *args)
    assert exact > 0.0 and below == exact


def test_a_surface_without_a_modulus_is_refused_by_name():
    """Surface patches with E = 0 would switch the spheres' contact with
    them off without a word."""
    scheme = SPHDEMScheme(dim=3, spheres=['ball3'], rigid_bodies=['wall3'],
                          contact=ContactModel())
    wall = _wall('wall3', 3)
    scheme.setup_properties([wall])
    scheme.make_rigid_bodies(wall)
    wall.E[3] = 0.0
    with pytest.raises(ValueError, match="'wall3' has surface patches.*E"):
        scheme.make_rigid_bodies(wall)
