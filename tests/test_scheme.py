"""The scheme assembles only the terms a scene needs; bad input is caught
before anything is compiled."""

import pytest

from sph_dem.scheme import ContactModel, SPHDEMScheme

FULL = dict(rho0=1000.0, c0=20.0, h0=0.01, nu=1e-6, alpha=0.1, delta=0.1,
            gravity=(0.0, -9.81, 0.0))


def equations(scheme):
    """[(stage, group, class name, dest, sources)] of the scheme."""
    rows = []
    eqs = scheme.get_equations()
    stages = eqs.groups if hasattr(eqs, 'groups') else [eqs]
    for stage, groups in enumerate(stages):
        for g, group in enumerate(groups):
            for eq in group.equations:
                rows.append((stage, g, type(eq).__name__, eq.dest,
                             tuple(eq.sources or ())))
    return rows


def names(scheme):
    return {row[2] for row in equations(scheme)}


def make(walls=('wall',), **kw):
    params = {**FULL, 'dim': 2, **kw}
    return SPHDEMScheme(fluids=['fluid'], walls=list(walls), **params)


def test_full_scene_has_every_term_in_its_stage():
    rows = equations(make())
    stages = {}
    for stage, g, name, dest, sources in rows:
        stages.setdefault(name, set()).add(stage)
    assert stages == {
        'ContinuityEquation': {0}, 'DensityDiffusion': {0},
        'LinearEOS': {1}, 'AdamiWallState': {1}, 'PressureGradient': {1},
        'MonaghanArtificialViscosity': {1}, 'LaminarViscosity': {1},
        'LaminarViscosityGhost': {1}, 'BoundaryRepulsion': {1},
        'BodyForce': {1}}
    walls = [r for r in rows if r[2] == 'AdamiWallState']
    assert walls == [(1, 1, 'AdamiWallState', 'wall', ('fluid',))]


def test_pressure_gradient_opens_the_momentum_group():
    rows = [r for r in equations(make()) if r[0] == 1 and r[1] == 2]
    assert rows[0][2] == 'PressureGradient'
    assert rows[0][4] == ('fluid', 'wall')


def test_inviscid_scene_has_no_viscous_terms():
    assert not {'LaminarViscosity', 'LaminarViscosityGhost'} & \
        names(make(nu=0.0))


def test_no_artificial_viscosity_when_alpha_is_zero():
    assert 'MonaghanArtificialViscosity' not in names(make(alpha=0.0))


def test_no_density_diffusion_when_delta_is_zero():
    assert 'DensityDiffusion' not in names(make(delta=0.0))


def test_no_safeguard_when_repulsion_is_zero_from_the_command_line():
    import argparse
    scheme = make()
    parser = argparse.ArgumentParser()
    scheme.add_user_options(parser)
    scheme.consume_user_options(parser.parse_args(['--repulsion', '0']))
    assert scheme.repulsion == 0.0
    assert 'BoundaryRepulsion' not in names(scheme)
    assert 'BoundaryRepulsion' in names(make(repulsion=0.5))


def test_no_body_force_without_gravity():
    assert 'BodyForce' not in names(make(gravity=(0.0, 0.0, 0.0)))


def test_scene_without_walls_has_no_wall_terms():
    rows = equations(make(walls=()))
    found = {r[2] for r in rows}
    assert not {'AdamiWallState', 'LaminarViscosityGhost'} & found
    assert all('wall' not in r[4] for r in rows)
    assert len(make(walls=()).get_equations().groups[1]) == 2


@pytest.mark.parametrize('param, value', [
    ('nu', -1e-6), ('alpha', -0.1), ('delta', -1.0), ('rho0', 0.0),
    ('c0', -3.0), ('h0', 0.0), ('kernel', 'Gauss'), ('dim', 4)])
def test_bad_parameters_name_themselves(param, value):
    # The name as a word: 'nu' would also match 'number'.
    with pytest.raises(ValueError, match=r'\b%s\b' % param):
        make(**{param: value})


def test_time_step_limits_are_dimensionally_correct():
    s = make(nu=1e-2, gravity=(0.0, -4.0, 0.0), u_max=2.0)
    limits = s.time_step_limits()
    assert limits['cfl'] == pytest.approx(0.25 * 0.01 / 22.0)
    assert limits['viscous'] == pytest.approx(0.125 * 1e-4 / 1e-2)
    assert limits['body_force'] == pytest.approx(0.25 * (0.01 / 4.0) ** 0.5)
    assert s.time_step() == pytest.approx(min(limits.values()))
    assert make(nu=0.0, gravity=(0, 0, 0)).time_step() == \
        pytest.approx(0.25 * 0.01 / 22.0)


def test_a_scheme_built_again_names_its_groups_alike():
    """The same scheme built twice in one process, with other groups made
    in between (PySPH numbers unnamed groups with a global counter), has
    the same group names, so its generated code is the same text and
    PySPH's cache is hit instead of compiling again."""
    from pysph.sph.equation import Group

    def group_names(scheme):
        equations = scheme.get_equations()
        stages = getattr(equations, 'groups', [equations])
        return [g.name for stage in stages for g in stage]
    first = group_names(make())
    Group(equations=[])
    assert group_names(make()) == first
    assert first == ['continuity_0', 'forces_0', 'forces_1', 'forces_2']
    dem = SPHDEMScheme(dim=3, spheres=['s'], contact=ContactModel())
    assert group_names(dem) == ['forces_0']
