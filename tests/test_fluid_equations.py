"""Each fluid and wall equation against a value computed by hand with numpy.

All equations are evaluated by one SPHEvaluator (one compilation): every
equation writes to its own destination array, a copy of the same particles,
so the terms are tested separately.
"""

import numpy as np
import pytest
from pysph.base.kernels import QuinticSpline
from pysph.base.utils import get_particle_array
from pysph.sph.equation import Group
from pysph.tools.sph_evaluator import SPHEvaluator

from sph_dem.fluid import (BodyForce, ContinuityEquation, LaminarViscosity,
                           LaminarViscosityGhost, LinearEOS,
                           MonaghanArtificialViscosity, PressureGradient,
                           VISCOUS_ETA)
from sph_dem.scheme import FLUID_PROPS, WALL_PROPS
from sph_dem.walls import AdamiWallState

H = 0.1
RHO0, C0, NU, ALPHA = 1000.0, 20.0, 1e-3, 0.2
G = (0.3, -9.81, 0.0)
KERNEL = QuinticSpline(dim=2)

# Two destination particles, three fluid sources, two wall particles.
DEST = dict(x=[0.0, 0.06], y=[0.0, 0.01], u=[0.1, -0.2], v=[0.05, 0.3],
            rho=[1001.0, 999.0], p=[400.0, -100.0], m=[1.0, 1.1])
SRC = dict(x=[0.05, -0.04, 0.02], y=[0.03, 0.05, -0.07],
           u=[-0.3, 0.2, 0.0], v=[0.1, -0.1, 0.4],
           rho=[1002.0, 998.0, 1000.5], p=[800.0, -400.0, 200.0],
           m=[1.2, 0.9, 1.05])
WALL = dict(x=[0.01, -0.03], y=[-0.08, -0.09], u=[0.05, 0.05], v=[0.0, 0.0],
            au=[0.5, 0.5], av=[-1.0, -1.0], rho=[1000.0, 1000.0],
            m=[1.0, 1.0], ug=[-0.2, 0.1], vg=[0.3, -0.1], p=[50.0, 70.0])

TERMS = ['eos', 'continuity', 'pressure', 'visc', 'visc_ghost', 'av',
         'pressure_gravity']


def _array(name, data, props):
    arrays = {k: np.array(v, float) for k, v in data.items()}
    # Every property must be a full array: PySPH does not broadcast scalars.
    pa = get_particle_array(name=name, h=np.full(len(data['x']), H),
                            **arrays)
    for prop in props:
        if prop not in pa.properties:
            pa.add_property(prop)
    return pa


@pytest.fixture(scope='module')
def evaluated():
    arrays = [_array(t, DEST, FLUID_PROPS) for t in TERMS]
    arrays += [_array('src', SRC, FLUID_PROPS),
               _array('wall', WALL, WALL_PROPS),
               _array('wall_state', WALL, WALL_PROPS)]
    groups = [
        Group([LinearEOS('eos', None, rho0=RHO0, c0=C0)]),
        Group([ContinuityEquation('continuity', ['src'])]),
        Group([PressureGradient('pressure', ['src'])]),
        Group([LaminarViscosity('visc', ['src'], nu=NU, eta=VISCOUS_ETA)]),
        Group([LaminarViscosityGhost('visc_ghost', ['wall'], nu=NU)]),
        Group([MonaghanArtificialViscosity('av', ['src'], alpha=ALPHA,
                                           c0=C0)]),
        Group([PressureGradient('pressure_gravity', ['src']),
               BodyForce('pressure_gravity', None, *G)]),
        Group([AdamiWallState('wall_state', ['src'], rho0=RHO0, c0=C0,
                              gx=G[0], gy=G[1], gz=G[2])]),
    ]
    # Stale rates from an earlier step where an equation must reset them:
    # the pressure gradient its accelerations, the continuity equation the
    # density rate.
    for pa in arrays:
        if pa.name in ('pressure', 'pressure_gravity'):
            pa.au[:], pa.av[:], pa.aw[:] = 123.0, 123.0, 123.0
        if pa.name == 'continuity':
            pa.arho[:] = 123.0
    ev = SPHEvaluator(arrays, groups, dim=2, kernel=KERNEL)
    ev.evaluate()
    return {pa.name: pa for pa in arrays}


def _pairs(dst, src):
    """Yield (i, j, xij, rij, w, dwij) for all pairs within the support."""
    for i in range(len(dst['x'])):
        for j in range(len(src['x'])):
            xij = np.array([dst['x'][i] - src['x'][j],
                            dst['y'][i] - src['y'][j], 0.0])
            rij = np.linalg.norm(xij)
            if rij >= KERNEL.radius_scale * H:
                continue
            grad = [0.0, 0.0, 0.0]
            KERNEL.gradient(list(xij), rij, H, grad)
            yield i, j, xij, rij, KERNEL.kernel(list(xij), rij, H), \
                np.array(grad)


def _accel(name, evaluated):
    pa = evaluated[name]
    return np.c_[pa.au, pa.av]


def _vel(d, i):
    return np.array([d['u'][i], d['v'][i], 0.0])


def test_setup_has_neighbours():
    assert len(list(_pairs(DEST, SRC))) >= 4
    assert len(list(_pairs(DEST, WALL))) >= 2
    assert len(list(_pairs(WALL, SRC))) >= 3


def test_linear_eos(evaluated):
    expect = RHO0 * C0 ** 2 * (np.array(DEST['rho']) / RHO0 - 1.0)
    np.testing.assert_allclose(evaluated['eos'].p, expect, rtol=1e-12)


def test_continuity(evaluated):
    expect = np.zeros(2)
    for i, j, xij, rij, w, dw in _pairs(DEST, SRC):
        vij = _vel(DEST, i) - _vel(SRC, j)
        expect[i] += DEST['rho'][i] * SRC['m'][j] / SRC['rho'][j] * vij @ dw
    np.testing.assert_allclose(evaluated['continuity'].arho, expect,
                               rtol=1e-10)


def _pressure_gradient():
    expect = np.zeros((2, 3))
    for i, j, xij, rij, w, dw in _pairs(DEST, SRC):
        pab = (DEST['p'][i] / DEST['rho'][i] ** 2 +
               SRC['p'][j] / SRC['rho'][j] ** 2)
        expect[i] -= SRC['m'][j] * pab * dw
    return expect


def test_pressure_gradient(evaluated):
    np.testing.assert_allclose(_accel('pressure', evaluated),
                               _pressure_gradient()[:, :2], rtol=1e-10)


def test_body_force_is_added_after_pressure_gradient_zeroes(evaluated):
    expect = _pressure_gradient()[:, :2] + np.array(G[:2])
    np.testing.assert_allclose(_accel('pressure_gravity', evaluated), expect,
                               rtol=1e-10)


def test_laminar_viscosity_fluid(evaluated):
    expect = np.zeros((2, 3))
    for i, j, xij, rij, w, dw in _pairs(DEST, SRC):
        rhoi, rhoj = DEST['rho'][i], SRC['rho'][j]
        coeff = (4 * NU * SRC['m'][j] / (rhoi + rhoj) * (xij @ dw) /
                 (rij ** 2 + VISCOUS_ETA * H ** 2))
        expect[i] += coeff * (_vel(DEST, i) - _vel(SRC, j))
    np.testing.assert_allclose(_accel('visc', evaluated), expect[:, :2],
                               rtol=1e-10)


def test_laminar_viscosity_uses_ghost_velocity(evaluated):
    expect = np.zeros((2, 3))
    for i, j, xij, rij, w, dw in _pairs(DEST, WALL):
        rhoi, rhoj = DEST['rho'][i], WALL['rho'][j]
        ghost = np.array([WALL['ug'][j], WALL['vg'][j], 0.0])
        coeff = (4 * NU * WALL['m'][j] / (rhoi + rhoj) * (xij @ dw) /
                 (rij ** 2 + VISCOUS_ETA * H ** 2))
        expect[i] += coeff * (_vel(DEST, i) - ghost)
    got = _accel('visc_ghost', evaluated)
    assert np.abs(expect).max() > 0
    np.testing.assert_allclose(got, expect[:, :2], rtol=1e-10)


def test_monaghan_artificial_viscosity(evaluated):
    expect = np.zeros((2, 3))
    approaching = 0
    for i, j, xij, rij, w, dw in _pairs(DEST, SRC):
        vij = _vel(DEST, i) - _vel(SRC, j)
        if vij @ xij < 0:
            approaching += 1
            mu = H * (vij @ xij) / (rij ** 2 + 0.01 * H ** 2)
            rho_mean = 0.5 * (DEST['rho'][i] + SRC['rho'][j])
            expect[i] -= SRC['m'][j] * (-ALPHA * C0 * mu / rho_mean) * dw
    assert approaching >= 1
    np.testing.assert_allclose(_accel('av', evaluated), expect[:, :2],
                               rtol=1e-10)


def test_adami_wall_state(evaluated):
    wall = evaluated['wall_state']
    n = len(WALL['x'])
    p_sum, v_sum, w_sum = np.zeros(n), np.zeros((n, 3)), np.zeros(n)
    for i, j, xij, rij, w, dw in _pairs(WALL, SRC):
        acc = np.array([WALL['au'][i], WALL['av'][i], 0.0])
        p_sum[i] += (SRC['p'][j] + SRC['rho'][j] *
                     (np.array(G) - acc) @ xij) * w
        v_sum[i] += _vel(SRC, j) * w
        w_sum[i] += w
    p_wall = p_sum / w_sum
    ghost = 2 * np.c_[WALL['u'], WALL['v'], np.zeros(n)] - v_sum / w_sum[:, None]
    np.testing.assert_allclose(wall.p, p_wall, rtol=1e-10)
    np.testing.assert_allclose(wall.rho, RHO0 * (p_wall / (RHO0 * C0 ** 2) + 1),
                               rtol=1e-12)
    np.testing.assert_allclose(np.c_[wall.ug, wall.vg], ghost[:, :2],
                               rtol=1e-10)
