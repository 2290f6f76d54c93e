"""Study records (``automate.record_or_results``): the results of a case
that completed or stopped on a check are kept, thinned, in ``docs/records``
and read back when the run's outputs are gone (another session, another
machine)."""

import json
import os

import pytest

from conftest import ROOT


def test_completed_case_is_recorded_and_read_back(tmp_path, monkeypatch,
                                                  automate):
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    case_dir = tmp_path / 'study' / 'paddle_rho_1050_v1'
    case_dir.mkdir(parents=True)
    res = {'status': 'completed', 'code_version': 'abc1234',
           'errors': {'final_lacey_index': 0.9},
           'curves': {'mixing': {'t': list(range(25))},
                      'stirrer': {'t': list(range(25)),
                                  'power': [2.0 * k for k in range(25)]}}}
    (case_dir / 'results.json').write_text(json.dumps(res))

    class Case:
        def input_path(self, *args):
            return str(case_dir.joinpath(*args))

    got, source = automate.record_or_results('study', 'paddle_rho_1050_v1',
                                             Case())
    assert (got, source) == (res, 'run')
    record = tmp_path / 'records' / 'study' / 'paddle_rho_1050_v1.json'
    kept = json.loads(record.read_text())
    assert kept['curves']['mixing']['t'] == [0, 10, 20]
    assert kept['curves']['stirrer']['t'] == [0, 10, 20]
    assert kept['curves']['stirrer']['power'] == [0.0, 20.0, 40.0]

    (case_dir / 'results.json').unlink()
    got, source = automate.record_or_results('study', 'paddle_rho_1050_v1',
                                             Case())
    assert source == 'record' and got == kept
    assert automate.record_or_results('study', 'paddle_rho_1500_v1',
                                      Case()) == (None, None)


def test_results_with_other_options_are_neither_kept_nor_used(tmp_path,
                                                              monkeypatch,
                                                              automate):
    """The study's design changed (here: a lid added): a run or a record
    made with the old options does not count for the case."""
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    opts = dict(stirrer='paddle', speed=3, lid=None)
    old = {'status': 'completed', 'curves': {},
           'parameters': {'stirrer': 'paddle', 'speed': 3.0, 'lid': False}}
    (tmp_path / 'results.json').write_text(json.dumps(old))

    class Case:
        def input_path(self, *args):
            return str(tmp_path.joinpath(*args))

    assert automate.record_or_results('study', 'x', Case(), opts=opts)[1] \
        == 'outdated run'
    assert not (tmp_path / 'records').exists()
    automate.record_or_results('study', 'x', Case())      # kept
    (tmp_path / 'results.json').unlink()
    assert automate.record_or_results('study', 'x', Case(), opts=opts)[1] \
        == 'outdated record'
    new = dict(old, parameters=dict(old['parameters'], lid=True))
    (tmp_path / 'results.json').write_text(json.dumps(new))
    assert automate.record_or_results('study', 'x', Case(), opts=opts) == \
        (new, 'run')


def test_an_option_left_out_counts_as_what_the_scheme_ran_with(automate):
    """A run without ``--body-guard`` ran the proximity form (its results'
    ``scheme``, or, where they name none, ``UNNAMED_SETTINGS``): it counts
    for a case that names the proximity form or leaves it out, not for one
    that names the surface form."""
    res = {'parameters': {'speed': 5.0, 'c0': 100.0, 'body_guard': None},
           'scheme': {'body_guard': 'proximity', 'c0': 100.0}}
    assert automate.same_options(res, dict(speed=5, c0=100))
    assert automate.same_options(res, dict(speed=5, body_guard='proximity'))
    assert not automate.same_options(res, dict(speed=5, body_guard='surface'))
    # Results that name no form at all (made before --body-guard, or
    # before results named the scheme's settings) ran the proximity form.
    # A value given on the command line is the run's, whatever the scheme
    # says.
    given = {'parameters': {'c0': 50.0}, 'scheme': {'c0': 100.0}}
    assert automate.same_options(given, dict(c0=50))
    assert not automate.same_options(given, dict(c0=100))
    # automan's tf is PySPH's final_time.
    assert automate.same_options({'parameters': {'final_time': 2.0}},
                                 dict(tf=2.0))
    old = {'parameters': {'speed': 5.0}}
    assert automate.same_options(old, dict(speed=5, body_guard='proximity'))
    assert not automate.same_options(old, dict(speed=5, body_guard='surface'))


def test_results_of_code_before_a_model_change_are_not_used(tmp_path,
                                                           monkeypatch,
                                                           automate):
    """A run made by a commit that lacks ``since`` (the model changed after
    it) does not count; one made by ``since`` itself, or with unknown code,
    is judged by that."""
    import subprocess
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    monkeypatch.chdir(tmp_path)     # automate finds its own checkout
    head = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=ROOT,
                          capture_output=True, text=True).stdout.strip()
    parent = subprocess.run(['git', 'rev-parse', 'HEAD~1'], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()

    class Case:
        def input_path(self, *args):
            return str(tmp_path.joinpath(*args))

    def source(version):
        (tmp_path / 'results.json').write_text(json.dumps(
            {'status': 'unstable', 'curves': {}, 'code_version': version}))
        return automate.record_or_results('study', 'x', Case(), since=head)[1]

    assert source(head + '+changes') == 'run'
    assert source(parent or 'not-a-commit') == 'outdated run'
    assert source('unknown') == 'outdated run'
    assert source(None) == 'outdated run'


def test_a_checkout_without_the_model_change_commit_says_so(automate):
    """A shallow clone lacks the commits the records are checked against:
    it stops with the fix rather than treating every record as outdated
    (which would run every case again)."""
    with pytest.raises(RuntimeError, match='git fetch --unshallow'):
        automate.made_since('unknown', 'f' * 40)


def test_a_case_stopped_on_a_check_is_recorded_and_not_run_again(
        tmp_path, monkeypatch, automate):
    """The same code and options stop the same way: a case that stopped on
    a check is recorded, and on a machine without its outputs its record
    stands for it, in the tables and for automan. A case stopped with only
    a checkpoint (its session ended) has no results and no record."""
    from sph_dem.analysis import git_version
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    run = tmp_path / 'run'
    run.mkdir()
    opts = {'speed': 5.0, 'size_ratio': 1.2}
    stop = {'status': 'unstable', 'curves': {}, 'message': 'overlap at 3.1 s',
            'parameters': opts, 'code_version': git_version()}
    (run / 'results.json').write_text(json.dumps(stop))

    class Case:
        def __init__(self, path):
            self.path = path

        def input_path(self, *args):
            return str(self.path.joinpath(*args))

    got, source = automate.record_or_results('study', 'x', Case(run),
                                             opts=opts)
    assert source == 'run' and got['status'] == 'unstable'
    record = tmp_path / 'records' / 'study' / 'x.json'
    assert json.loads(record.read_text())['message'] == 'overlap at 3.1 s'
    elsewhere = tmp_path / 'elsewhere'
    elsewhere.mkdir()
    got, source = automate.record_or_results('study', 'x', Case(elsewhere),
                                             opts=opts)
    assert source == 'record' and got['status'] == 'unstable'
    task = automate.CaseTask('python x.py', str(elsewhere), {})
    task.options, task.record = opts, str(record)
    assert task._is_done()
    task.options = dict(opts, speed=3.0)
    assert not task._is_done()
    # A stop made by other code counts only where the problem names the
    # model change it must be newer than (``since``), as for a stopped run.
    record.write_text(json.dumps(dict(stop, code_version='abc1234')))
    task.options = opts
    assert not task._is_done()
    checkpoint_only = tmp_path / 'checkpoint_only'
    checkpoint_only.mkdir()
    (checkpoint_only / 'checkpoint.pkl').write_bytes(b'')
    assert automate.record_or_results('study', 'y', Case(checkpoint_only)) \
        == (None, None)


def test_results_name_the_code_that_made_them(tmp_path):
    import subprocess

    from sph_dem.analysis import git_version, write_results
    head = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=ROOT,
                          capture_output=True, text=True).stdout.strip()
    assert len(head) == 40 and git_version().startswith(head)
    path = write_results(str(tmp_path), 'case', {}, {}, {}, {})
    with open(path) as f:
        assert json.load(f)['code_version'] == git_version()
    path = write_results(str(tmp_path), 'case', {}, {}, {}, {},
                         code_version='abc')
    with open(path) as f:
        assert json.load(f)['code_version'] == 'abc'


def test_impeller_records_from_before_the_raised_shaft_are_not_used(
        tmp_path, monkeypatch, automate):
    """The study's impeller cases take results only from code with the
    shaft at 6 D (``impeller_since``, ab0f119), the paddle cases from the
    older ``since``: a record made by 2e59f8a (shaft at 5 D, after
    ``since``) is outdated for the impeller and counts for the paddle, and
    one made by ab0f119 counts for both."""
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))

    class Case:     # a case that has not run here: its record is read
        def input_path(self, *args):
            return str(tmp_path.joinpath('runs', *args))

    study = automate.StirredTankStudy(str(tmp_path), str(tmp_path / 'fig'))
    runs = dict(study._runs())
    folder = tmp_path / 'records' / study.get_name()
    folder.mkdir(parents=True)

    def source(name, version):
        (folder / (name + '.json')).write_text(json.dumps(
            {'status': 'completed', 'curves': {}, 'code_version': version,
             'parameters': dict(runs[name], lid=True if 'paddle' in name
                                else False)}))
        return automate.record_or_results(
            study.get_name(), name, Case(), opts=runs[name],
            since=study.since_for(runs[name]))[1]

    assert source('impeller_rho_1050_v3', '2e59f8a') == 'outdated record'
    assert source('paddle_rho_1050_v3', '2e59f8a') == 'record'
    assert source('impeller_rho_1050_v3', 'ab0f119') == 'record'
    assert source('paddle_rho_1050_v3', 'ab0f119') == 'record'


def synthetic_paddle_run(path, n, guard=None):
    """A made-up completed run of the resolution study's case at D/dx = n:
    mean height 1 + 0.5 (dx/D)^2, paddle power 1000 + 2000 dx/D W/m while
    the paddle moves (1-2 s), Lacey index 0.5 and layering 0.25 + 0.1 n."""
    import os
    import subprocess
    head = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=ROOT,
                          capture_output=True, text=True).stdout.strip()
    t = [0.1 * k for k in range(21)]
    h = 1.0 / n
    power = [1000 + 2000 * h if 1.0 <= s <= 2.0 else 0.0 for s in t]
    res = {'status': 'completed', 'code_version': head,
           'n_particles': 100 * n, 'n_steps': 10 * n, 'run_time_s': n,
           'parameters': dict(stirrer='paddle', speed=3.0, density=1050.0,
                              lid=True, final_time=2.0, d_dx=float(n),
                              body_guard=guard),
           'errors': {'largest_overlap_over_R': 0.0,
                      'fluid_volume_change_rel': 0.001},
           'curves': {
               'mixing': {'t': t, 'mean_up': [1 + 0.5 * h ** 2] * 21,
                          'lacey': [0.5] * 21,
                          'layering': [0.25 + 0.1 * n] * 21},
               'stirrer': {'t': t, 'power': power,
                           'F_fluid': [[-p, 0, 0] for p in power],
                           'T_fluid': [[0, 0, 0]] * 21,
                           'v': [[1, 0, 0]] * 21,
                           'omega': [[0, 0, 0]] * 21}}}
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, 'results.json'), 'w') as f:
        json.dump(res, f)


def test_resolution_study_finds_the_order_of_synthetic_runs(tmp_path,
                                                            monkeypatch,
                                                            automate):
    """``StirredTankResolution`` from made-up runs (synthetic_paddle_run):
    order 2 and limit 1 m for the heights, order 1 and limit 1000 W/m for
    the power."""
    problem = set_up(automate, automate.StirredTankResolution, tmp_path,
                     monkeypatch)
    for n, case in zip(problem.resolutions, problem.cases):
        synthetic_paddle_run(case.input_path(), n)
    problem.run()
    rows = (tmp_path / 'figures' / 'stirred_tank_resolution' /
            'table.md').read_text().splitlines()
    order = rows[-2].split(' | ')
    limit = rows[-1].split(' | ')
    assert order[0] == '| order p' and limit[0] == '| extrapolated'
    assert order[5:12] == ['2'] * 5 + ['1', '1']
    assert limit[5:10] == ['1.0000'] * 5 and limit[10:12] == ['1000'] * 2
    assert rows[3].split(' | ')[12:14] == ['0.50', '0.75']
    assert (tmp_path / 'records' / 'stirred_tank_resolution' /
            'd_dx_6.json').exists()


def test_safeguard_comparison_reads_the_study_run_and_its_own(tmp_path,
                                                             monkeypatch,
                                                             automate):
    """``StirredTankSafeguard`` puts the resolution study's D/dx = 5 run
    (proximity) beside its own surface run, and leaves out a surface run
    made without ``--body-guard surface`` or at another resolution."""
    import os
    problem = set_up(automate, automate.StirredTankSafeguard, tmp_path,
                     monkeypatch)
    assert problem.resolutions[0] == 5
    synthetic_paddle_run(str(tmp_path / 'outputs' / 'stirred_tank_resolution'
                             / 'd_dx_5'), 5)
    surface = problem.cases[0].input_path()
    synthetic_paddle_run(surface, 10, guard='surface')
    problem.run()
    table = tmp_path / 'figures' / 'stirred_tank_safeguard' / 'table.md'

    def rows():
        return [r.split(' | ') for r in table.read_text().splitlines()[2:]]
    assert rows()[0][0] == '| proximity, D/dx = 5'
    assert rows()[0][5] == '1.0200' and rows()[0][12:14] == ['0.50', '0.75']
    assert rows()[1][1].startswith('outdated run')
    assert [r[1] for r in rows()[2:]] == ['not run'] * 2
    synthetic_paddle_run(surface, 5, guard='surface')
    problem.run()
    assert rows()[1][:3] == ['| surface, D/dx = 5', 'run (%s)' % (
        automate.short_version(json.load(open(os.path.join(
            surface, 'results.json')))['code_version'])), '500']
    assert (tmp_path / 'figures' / 'stirred_tank_safeguard' /
            'safeguard.png').exists()
    synthetic_paddle_run(surface, 5)
    problem.run()
    assert rows()[1][1].startswith('outdated run')


def whole_run_rows(table, name, own):
    """The rows of ``whole_run.md`` for case ``name`` beside its run
    labelled ``own``: that run's, the study's and, when both completed,
    their difference."""
    lines = [r.split(' | ') for r in table.read_text().splitlines()[2:]]
    start = [r[0] for r in lines].index('| %s, %s' % (name, own))
    theirs = ("| %s, surface (the study's)" % name,
              '| %s, surface − %s' % (name, own))
    return lines[start:start + 1] + [r for r in lines[start + 1:start + 3]
                                     if r[0] in theirs]


def synthetic_study_run(path, lacey, speed=3, density=1050, guard=None,
                        scheme_guard=None, relabelled_sd=None, n_frames=None,
                        mean_up=1.0, d_dx=5, densities=None):
    """A made-up completed run of a paddle case of the study to 11 s: Lacey
    index ``lacey`` +- 0.1, alternately every 0.5 s, mean height
    ``mean_up``, layering 0.2, none at rest, 0.9 off the floor; ``guard``
    the ``--body-guard`` given, ``scheme_guard`` the form the scheme ran,
    ``relabelled_sd`` the Lacey index's relabelling s.d. (none by
    default, as in the older runs), ``n_frames`` the ``--n-frames`` given
    (none by default), at resolution ``d_dx``; ``densities`` the
    ``--densities`` of a mixed population."""
    import os
    import subprocess
    head = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=ROOT,
                          capture_output=True, text=True).stdout.strip()
    # Samples every 0.05 s, as every tenth (a record's) every 0.5 s.
    t = [0.05 * k for k in range(221)]
    fast = dict(c0=100.0, alpha=0.0416) if speed == 5 else {}
    res = {'status': 'completed', 'code_version': head, 'run_time_s': 4000,
           't_final': 11.0, 'n_particles': 100 * d_dx ** 2,
           'n_steps': 15000 * d_dx,
           'parameters': dict(stirrer='paddle', speed=float(speed),
                              density=float(density), lid=True,
                              body_guard=guard, n_frames=n_frames,
                              d_dx=float(d_dx), densities=densities,
                              **fast),
           'scheme': {'body_guard': scheme_guard or guard or 'proximity'},
           'errors': {'final_lacey_index': lacey,
                      'mean_lacey_last_quarter': lacey,
                      'mean_segregation_last_quarter': 0.1,
                      'mean_layering_last_quarter': 0.2,
                      'mean_resting_last_quarter': 0.0,
                      'final_suspended_fraction': 0.9,
                      'mean_power_W': 13000.0, 'largest_overlap_over_R': 0.0,
                      'fluid_volume_change_rel': 0.004},
           'curves': {'mixing': {
               't': t, 'lacey': [lacey + 0.1 * (-1) ** (k // 10)
                                 for k in range(221)],
               'layering': [0.2] * 221, 'segregation': [0.1] * 221,
               'mean_up': [mean_up] * 221, 'suspended': [0.9] * 221,
               'resting': [0.0] * 221},
               'stirrer': {'t': t}}}
    if relabelled_sd is not None:
        res['errors']['mean_lacey_relabelled_sd_last_quarter'] = \
            relabelled_sd
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, 'results.json'), 'w') as f:
        json.dump(res, f)


def test_safeguard_whole_run_sets_study_cases_beside_the_proximity_form(
        tmp_path, monkeypatch, automate):
    """``StirredTankSafeguard``'s whole-run table: each study case at 1 and
    3 m/s and ``paddle_rho_2500_v5``, run with the proximity form (this
    problem's runs), beside the study's run (the surface form), each with
    its last-quarter Lacey index, spread and standard error, and the pair's
    difference; a run of the wrong form in either place is left out."""
    problem = set_up(automate, automate.StirredTankSafeguard, tmp_path,
                     monkeypatch)
    names = [w[0] for w in problem.whole if w[4] == 'proximity']
    assert len(names) == 13 and names[:2] == ['paddle_rho_1050_v1',
                                              'paddle_rho_1050_v3']
    assert 'paddle_rho_2500_v5' in names and 'paddle_rho_1050_v5' not in names
    own = {w[0]: case for w, case in zip(
        problem.whole, problem.cases[len(problem.resolutions):])
        if w[4] == 'proximity'}
    assert all('--body-guard=proximity' in c.command for c in own.values())
    assert all(w[1]['body_guard'] == 'surface' for w in problem.whole)
    study = tmp_path / 'outputs' / 'stirred_tank_study'
    # The proximity run of the 3 m/s case, made without --body-guard.
    synthetic_study_run(own['paddle_rho_1050_v3'].input_path(), 1.1)
    synthetic_study_run(str(study / 'paddle_rho_1050_v3'), 0.9)
    table = tmp_path / 'figures' / 'stirred_tank_safeguard' / 'whole_run.md'

    def rows(name):
        problem.run()
        return whole_run_rows(table, name, 'proximity')
    got = rows('paddle_rho_1050_v3')
    assert got[0][0] == '| paddle_rho_1050_v3, proximity'
    assert got[1][1].startswith('outdated run') and len(got) == 2
    synthetic_study_run(str(study / 'paddle_rho_1050_v3'), 0.9,
                        guard='surface', relabelled_sd=0.15)
    synthetic_study_run(str(study / 'paddle_rho_2500_v5'), 0.8, speed=5,
                        density=2500, guard='surface')
    synthetic_study_run(own['paddle_rho_2500_v5'].input_path(), 0.7,
                        speed=5, density=2500, guard='proximity')
    got = rows('paddle_rho_1050_v3')
    # Six samples of the thinned series in the last quarter, alternating
    # (the run's are thinned as its record's): the standard error of their
    # mean is their s.d. / sqrt(6); the pair's difference, -0.2, is
    # sqrt(3) 0.2 / 0.1 = 3.5 of them, and 0.2 / 0.15 = 1.33 of the
    # relabelling s.d. the surface run gives (the proximity run none).
    assert got[0][3:7] == ['1.10 ± 0.10 (0.04)', '–', '0.20 ± 0.00 (0.00)',
                           '1.00 ± 0.00 (0.00)']
    assert got[1][0] == "| paddle_rho_1050_v3, surface (the study's)"
    assert got[1][3:5] == ['0.90 ± 0.10 (0.04)', '0.150']
    assert got[1][9] == '13000'
    assert got[2][0] == '| paddle_rho_1050_v3, surface − proximity'
    assert got[2][3:5] == ['-0.20 (-3.5 s.e., -1.3 chance s.d.)', '']
    # Equal layerings that do not move: no standard error, 0 of the
    # layering's chance s.d.; the mean heights have neither.
    assert got[2][5] == '+0.00 (+0.0 chance s.d.)'
    assert got[2][6] == '+0.00'
    assert [r[3] for r in rows('paddle_rho_2500_v5')] == [
        '0.70 ± 0.10 (0.04)', '0.80 ± 0.10 (0.04)', '+0.10 (+1.7 s.e.)']
    assert [r[1] for r in rows('paddle_rho_1500_v1')] == ['not run'] * 2
    # The proximity runs' summary: theirs only, by population and speed.
    points = problem.proximity_points
    assert sorted(points) == ['paddle_rho_1050', 'paddle_rho_2500']
    for name, speed, lacey in (('paddle_rho_1050', 3, 1.1),
                               ('paddle_rho_2500', 5, 0.7)):
        assert points[name][0][0] == speed
        assert points[name][0][1] == pytest.approx((lacey, 0.1), abs=1e-3)
    for fig in ('whole_run.png', 'proximity_vs_speed.png'):
        assert (tmp_path / 'figures' / 'stirred_tank_safeguard' /
                fig).exists()
    synthetic_study_run(own['paddle_rho_2500_v5'].input_path(), 0.7,
                        speed=5, density=2500, guard='surface')
    assert rows('paddle_rho_2500_v5')[0][1].startswith('outdated run')


def test_safeguard_control_sets_the_study_run_beside_a_run_of_its_own_form(
        tmp_path, monkeypatch, automate):
    """The control of ``StirredTankSafeguard``: the study's
    ``paddle_rho_1050_v3`` run again with the surface form and 44 outputs
    instead of 40, beside the study's run with the pair's difference; a
    run with the study's 40 outputs does not count as the control, and the
    control is not a proximity point."""
    problem = set_up(automate, automate.StirredTankSafeguard, tmp_path,
                     monkeypatch)
    (name, opts, own_name, own_opts, label), = [
        w for w in problem.whole if w[4] != 'proximity']
    assert (name, own_name, label) == (
        'paddle_rho_1050_v3', 'paddle_rho_1050_v3_control',
        'control (surface, 44 outputs)')
    assert own_opts == dict(opts, n_frames=44)
    control = problem.cases[-1]
    assert control.command.endswith('--body-guard=surface --n-frames=44')
    study = tmp_path / 'outputs' / 'stirred_tank_study'
    synthetic_study_run(str(study / 'paddle_rho_1050_v3'), 0.9,
                        guard='surface', relabelled_sd=0.15)
    synthetic_study_run(control.input_path(), 1.0, guard='surface')
    table = tmp_path / 'figures' / 'stirred_tank_safeguard' / 'whole_run.md'
    problem.run()
    got = whole_run_rows(table, name, label)
    assert len(got) == 2 and got[0][1].startswith('outdated run')
    assert got[1][1].startswith('run (')
    synthetic_study_run(control.input_path(), 1.0, guard='surface',
                        n_frames=44)
    problem.run()
    got = whole_run_rows(table, name, label)
    assert got[0][3] == '1.00 ± 0.10 (0.04)'
    assert got[2][0] == '| paddle_rho_1050_v3, surface − control ' \
        '(surface, 44 outputs)'
    # -0.1 = sqrt(3) 0.1 / 0.1 = 1.7 standard errors, 0.1 / 0.15 = 0.67 of
    # the study run's relabelling s.d.
    assert got[2][3] == '-0.10 (-1.7 s.e., -0.7 chance s.d.)'
    assert problem.proximity_points == {}


def test_study_summary_reads_surface_runs_and_leaves_out_proximity_ones(
        tmp_path, monkeypatch, automate):
    """``StirredTankStudy``'s table and summary figure: a completed run
    with the surface form is a row with its last-quarter Lacey index; one
    made without ``--body-guard`` (the proximity form) is outdated."""
    study = set_up(automate, automate.StirredTankStudy, tmp_path,
                   monkeypatch)
    runs = tmp_path / 'outputs' / 'stirred_tank_study'
    synthetic_study_run(str(runs / 'paddle_rho_1050_v3'), 0.9,
                        guard='surface')
    synthetic_study_run(str(runs / 'paddle_rho_1050_v1'), 1.0)
    study.run()
    rows = {r.split(' | ')[0][2:]: r.split(' | ') for r in (
        tmp_path / 'figures' / 'stirred_tank_study' /
        'table.md').read_text().splitlines()[2:]}
    assert rows['paddle_rho_1050_v3'][1] == 'completed'
    assert rows['paddle_rho_1050_v3'][4:7] == ['364', '0.900', '0.900']
    assert rows['paddle_rho_1050_v1'][1:3] == ['not run', 'outdated run']
    assert (tmp_path / 'figures' / 'stirred_tank_study' /
            'lacey_vs_speed.png').exists()


def test_study_population_sizes_are_the_examples(tmp_path, automate):
    """``StirredTankStudy.population_sizes``, from which its summary figure
    draws the random-relabelling references, are the disks of the example's
    lower and upper blocks in every case of the study."""
    import numpy as np
    from conftest import load_example
    module = load_example('stirred_tank_mixing')
    study = automate.StirredTankStudy(str(tmp_path), str(tmp_path / 'fig'))
    for name, opts in study._runs():
        app = module.StirredTankMixing()
        app.set_args(['-q', '-d', str(tmp_path / name)] + [
            '--' + k.replace('_', '-') + ('' if v is None else '=%s' % v)
            for k, v in opts.items()])
        app._parse_command_line(force=True)
        app._process_command_line()
        _, pop = app.disk_centres()
        assert tuple(np.bincount(pop)) == study.population_sizes, name


def test_study_runs_the_5_m_s_cases_on_both_cores(tmp_path, automate):
    """``StirredTankStudy``: a 5 m/s case runs with ``--openmp`` on two
    threads of two cores, a slower case on one thread of one core; the
    threads are not among the options its results must match, so a record
    made on one thread still counts."""
    study = automate.StirredTankStudy(str(tmp_path), str(tmp_path / 'fig'))
    study.setup()
    speeds = dict((name, opts['speed']) for name, opts in study._runs())
    assert sorted(set(speeds.values())) == [1, 3, 5]
    for case in study.cases:
        fast = speeds[case.name] == 5
        assert case.job_info == (dict(n_core=2, n_thread=2) if fast
                                 else dict(n_core=1, n_thread=1)), case.name
        assert (' --openmp' in case.command) == fast, case.name
    with open(os.path.join(ROOT, 'docs', 'records', 'stirred_tank_study',
                           'paddle_rho_1050_v5.json')) as f:
        one_thread = json.load(f)
    assert one_thread['parameters']['openmp'] is False
    assert automate.same_options(one_thread,
                                 dict(study._runs())['paddle_rho_1050_v5'])


def test_the_3d_tank_is_tabulated_from_its_record_once_its_outputs_go(
        tmp_path, monkeypatch, automate):
    """The 3D run outlasts a session: its problem keeps the run's results
    as a record and tabulates the record where the outputs are gone; a case
    with neither is listed as not run."""
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    problem = automate.StirredTank3D(str(tmp_path / 'sims'),
                                     str(tmp_path / 'out'))
    problem.setup()
    run = tmp_path / 'sims' / 'stirred_tank_3d' / 'impeller_d_dx_4'
    table = tmp_path / 'out' / 'stirred_tank_3d' / 'table.md'
    problem.run()
    assert '| impeller_d_dx_4 | not run | ? |' in table.read_text()
    assert '| impeller_d_dx_4_surface | not run | ? |' in table.read_text()
    assert [c.command.endswith('--body-guard=%s' % form) for c, form in zip(
        problem.cases, ('proximity', 'surface'))] == [True, True]
    run.mkdir(parents=True)
    res = {'status': 'completed', 'code_version': 'abc1234', 'n_steps': 40,
           'n_particles': 7, 'run_time_s': 12.0,
           'errors': {'final_lacey_index': 0.25},
           'curves': {'mixing': {'t': list(range(40))}}}
    (run / 'results.json').write_text(json.dumps(res))
    problem.run()
    record = tmp_path / 'records' / 'stirred_tank_3d' / 'impeller_d_dx_4.json'
    assert json.loads(record.read_text())['curves']['mixing']['t'] == \
        [0, 10, 20, 30]
    (run / 'results.json').unlink()
    table.unlink()
    problem.run()
    assert table.read_text().splitlines()[2] == \
        '| impeller_d_dx_4 | completed | abc1234 | 7 | 40 | 12 | 0.25 |'


def test_safeguard_range_check_sets_each_case_beside_its_wider_range(
        tmp_path, automate):
    """``WallSafeguardRange``: each validation case with the default range
    of the safeguard and with 4/3 of it, its named errors side by side."""
    problem = automate.WallSafeguardRange(str(tmp_path / 'sims'),
                                          str(tmp_path / 'out'))
    problem.setup()
    assert len(problem.cases) == 2 * len(problem.cases_run)
    assert all('--repulsion=0.833' in wide.command and
               '--repulsion' not in base.command
               for base, wide in zip(problem.cases[::2], problem.cases[1::2]))
    for k, case in enumerate(problem.cases):
        os.makedirs(case.input_path())
        with open(case.input_path('results.json'), 'w') as f:
            json.dump({'errors': {'linf': 0.5 + k % 2, 'label': 'x'},
                       'run_time_s': 10.0 + k % 2}, f)
    problem.run()
    rows = (tmp_path / 'out' / 'wall_safeguard_range' /
            'table.md').read_text().splitlines()
    assert rows[2] == '| poiseuille_dx_60 | linf | 0.5 | 1.5 | +1 |'
    assert rows[3] == '| poiseuille_dx_60 | run time [s] | 10 | 11 |  |'
    assert len(rows) == 2 + 2 * len(problem.cases_run)


def set_up(automate, problem_cls, tmp_path, monkeypatch):
    """A problem of ``automate`` set up with its simulations, figures and
    records under ``tmp_path`` ('outputs', 'figures', 'records')."""
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    problem = problem_cls(str(tmp_path / 'outputs'),
                          str(tmp_path / 'figures'))
    problem.setup()
    return problem


def variant_changes(problem):
    """Each run of a set-up ``StudyVariants`` problem as (name, the options
    it changes from the study's run of its case)."""
    study = dict(problem.study._runs())
    return [(own, {k: v for k, v in opts.items()
                   if study[name].get(k, 'unset') != v})
            for own, opts, name in problem.runs]


def test_paddle_turn_trials_change_only_the_turn_and_the_barrier(
        tmp_path, monkeypatch, automate):
    """``PaddleTurn``: each trial is the study's size-ratio case with the
    paddle turning 3.3 D from the walls, at 3 m/s also with a raised
    barrier (the wider range, or c0 = 100 m/s on two cores as at 5 m/s);
    its table puts the study's run of the case once, above its trials, and
    a trial that stopped shows where."""
    monkeypatch.setattr(automate, 'RECORD_DIR', str(tmp_path / 'records'))
    problem = automate.PaddleTurn(str(tmp_path / 'sims'),
                                  str(tmp_path / 'out'))
    problem.setup()
    assert dict(variant_changes(problem)) == {
        'size_ratio_1.2_v3_turn_3.3_repulsion_0.833':
            dict(paddle_turn=3.3, repulsion=0.833),
        'size_ratio_1.2_v3_turn_3.3_c0_100':
            dict(paddle_turn=3.3, c0=100, alpha=0.0416),
        'size_ratio_1.2_v5_turn_3.3': dict(paddle_turn=3.3),
        'size_ratio_1.2_v1_turn_3.3': dict(paddle_turn=3.3)}
    two_cores = [case.name for case in problem.cases
                 if case.job_info == dict(n_core=2, n_thread=2)]
    since = problem.since
    assert two_cores == ['size_ratio_1.2_v3_turn_3.3_c0_100',
                         'size_ratio_1.2_v5_turn_3.3']
    for (name, opts, _), case in zip(problem.runs, problem.cases):
        os.makedirs(case.input_path())
        stopped = name.endswith('_v5_turn_3.3')
        res = {'status': 'unstable' if stopped else 'completed',
               'message': 'overlap at t = 4 s', 'code_version': since,
               'run_time_s': 100.0, 't_final': 4.0 if stopped else 11.0,
               'parameters': dict(opts, lid=True),
               'errors': {} if stopped else {
                   'mean_lacey_last_quarter': 0.9,
                   'mean_lacey_relabelled_sd_last_quarter': 0.17,
                   'mean_layering_last_quarter': 0.5,
                   'final_suspended_fraction': 0.94,
                   'mean_resting_last_quarter': 0.01,
                   'mean_power_W': 12600.0, 'largest_overlap_over_R': 0.0,
                   'fluid_volume_change_rel': 0.0064},
               'curves': {'mixing': {k: [0.0, 1.0] for k in (
                   't', 'lacey', 'layering', 'mean_up', 'suspended')}}}
        with open(case.input_path('results.json'), 'w') as f:
            json.dump(res, f)
    problem.run()
    rows = [row.split(' | ') for row in (
        tmp_path / 'out' / 'paddle_turn' / 'table.md').read_text()
        .splitlines()[2:]]
    assert [row[0].lstrip('| ') for row in rows] == [
        "paddle_size_ratio_1.2_v3, the study's (3 D turn)",
        'size_ratio_1.2_v3_turn_3.3_repulsion_0.833',
        'size_ratio_1.2_v3_turn_3.3_c0_100',
        "paddle_size_ratio_1.2_v5, the study's (3 D turn)",
        'size_ratio_1.2_v5_turn_3.3',
        "paddle_size_ratio_1.2_v1, the study's (3 D turn)",
        'size_ratio_1.2_v1_turn_3.3']
    assert rows[0][1] == 'not run'
    assert rows[1][1:13] == ['run (%s)' % since[:7], 'completed', '100', '11',
                             '0.90', '0.170', '0.50', '0.94', '0.010',
                             '12600', '0', '0.0064']
    assert rows[4][2:5] == ['unstable', '100', '4']
    assert rows[4][-1] == 'overlap at t = 4 s |'
    assert (tmp_path / 'records' / 'paddle_turn' /
            'size_ratio_1.2_v5_turn_3.3.json').exists()


def test_study_resolution_sets_other_resolutions_beside_the_study(
        tmp_path, monkeypatch, automate):
    """``StudyResolution``: the study's 1 and 3 m/s cases of densities
    1050 and 2500 at D/dx = 4 and 6 and its 5 m/s ones at D/dx = 4, the
    mixed population at 1 m/s at D/dx = 4 and 6 and at 3 and 5 m/s at
    D/dx = 4, the size ratio at 1 m/s at D/dx = 4 and 6, density 1500 at 1,
    3 and 5 m/s at D/dx = 4 and the impeller at 1 and 3 m/s at D/dx = 4 and
    6, the study's options otherwise; its table sets each beside the
    study's run (D/dx = 5) with their difference, and gives the density's
    effect at each speed and resolution that has both runs of a pair."""
    problem = set_up(automate, automate.StudyResolution, tmp_path,
                     monkeypatch)
    assert variant_changes(problem) == [
        ('paddle_rho_1050_v1_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_1050_v1_d_dx_6', dict(d_dx=6)),
        ('paddle_rho_2500_v1_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_2500_v1_d_dx_6', dict(d_dx=6)),
        ('paddle_rho_1050_v3_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_1050_v3_d_dx_6', dict(d_dx=6)),
        ('paddle_rho_2500_v3_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_2500_v3_d_dx_6', dict(d_dx=6)),
        ('paddle_rho_1050_v5_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_2500_v5_d_dx_4', dict(d_dx=4)),
        ('paddle_mixed_1050_2500_v1_d_dx_4', dict(d_dx=4)),
        ('paddle_mixed_1050_2500_v1_d_dx_6', dict(d_dx=6)),
        ('paddle_mixed_1050_2500_v3_d_dx_4', dict(d_dx=4)),
        ('paddle_mixed_1050_2500_v5_d_dx_4', dict(d_dx=4)),
        ('paddle_size_ratio_1.2_v1_d_dx_4', dict(d_dx=4)),
        ('paddle_size_ratio_1.2_v1_d_dx_6', dict(d_dx=6)),
        ('paddle_rho_1500_v1_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_1500_v3_d_dx_4', dict(d_dx=4)),
        ('paddle_rho_1500_v5_d_dx_4', dict(d_dx=4)),
        ('impeller_rho_1050_v1_d_dx_4', dict(d_dx=4)),
        ('impeller_rho_1050_v1_d_dx_6', dict(d_dx=6)),
        ('impeller_rho_1050_v3_d_dx_4', dict(d_dx=4)),
        ('impeller_rho_1050_v3_d_dx_6', dict(d_dx=6))]
    # The 5 m/s cases, at c0 = 100 m/s, on both cores as in the study.
    assert all(c.job_info == (dict(n_core=2, n_thread=2) if k in (8, 9, 13, 18)
                              else automate.JOB) and
               c.command.endswith('--body-guard=surface --d-dx=%d' % n)
               for k, (c, n) in enumerate(zip(
                   problem.cases,
                   (4, 6) * 4 + (4, 4) + (4, 6, 4, 4) + (4, 6) + (4,) * 3 +
                   (4, 6) * 2)))
    assert ['--openmp' in c.command for c in problem.cases] == \
        [False] * 8 + [True] * 2 + [False] * 3 + [True] + [False] * 4 + \
        [True] + [False] * 4
    sims = tmp_path / 'outputs' / 'stirred_tank_study'
    for density, mean_up in ((1050, 0.8), (2500, 0.2)):
        for speed in (1, 3, 5):
            synthetic_study_run(str(sims / ('paddle_rho_%d_v%d' % (
                density, speed))), 0.9, speed=speed, density=density,
                guard='surface', relabelled_sd=0.15, mean_up=mean_up)
    synthetic_study_run(str(sims / 'paddle_mixed_1050_2500_v1'), 0.7,
                        speed=1, densities='1050,2500', guard='surface',
                        relabelled_sd=0.15, mean_up=0.5)
    # The mixed population's finer run at 1 m/s, 0.2 m higher.
    synthetic_study_run(problem.cases[11].input_path(), 0.7, speed=1,
                        densities='1050,2500', guard='surface',
                        relabelled_sd=0.15, mean_up=0.7, d_dx=6)
    # At 3 m/s only the 1050 run at D/dx = 4, 0.2 m lower.
    synthetic_study_run(problem.cases[4].input_path(), 0.9, guard='surface',
                        relabelled_sd=0.15, mean_up=0.6, d_dx=4)
    # At 5 m/s only the 2500 run, 0.1 m higher.
    synthetic_study_run(problem.cases[9].input_path(), 0.9, speed=5,
                        density=2500, guard='surface', relabelled_sd=0.15,
                        mean_up=0.3, d_dx=4)
    # The finer 1050 run: Lacey 1.1, 0.1 m higher; the finer 2500 run 0.3
    # m higher. A run at D/dx = 5 in the place of the coarser 2500 run
    # does not count.
    synthetic_study_run(problem.cases[1].input_path(), 1.1, speed=1,
                        guard='surface', relabelled_sd=0.15, mean_up=0.9,
                        d_dx=6)
    synthetic_study_run(problem.cases[2].input_path(), 1.1, speed=1,
                        density=2500, guard='surface', relabelled_sd=0.15)
    synthetic_study_run(problem.cases[3].input_path(), 0.9, speed=1,
                        density=2500, guard='surface', relabelled_sd=0.15,
                        mean_up=0.5, d_dx=6)
    problem.run()
    rows = [r.split(' | ') for r in (
        tmp_path / 'figures' / 'study_resolution' / 'table.md').read_text()
        .splitlines()[2:]]
    assert [r[0].lstrip('| ') for r in rows] == [
        "paddle_rho_1050_v1, the study's", 'paddle_rho_1050_v1_d_dx_4',
        'paddle_rho_1050_v1_d_dx_6', 'paddle_rho_1050_v1: D/dx = 6 − 5',
        "paddle_rho_2500_v1, the study's", 'paddle_rho_2500_v1_d_dx_4',
        'paddle_rho_2500_v1_d_dx_6', 'paddle_rho_2500_v1: D/dx = 6 − 5',
        'D/dx = 5: paddle_rho_2500_v1 − paddle_rho_1050_v1',
        'D/dx = 6: paddle_rho_2500_v1 − paddle_rho_1050_v1',
        "paddle_rho_1050_v3, the study's", 'paddle_rho_1050_v3_d_dx_4',
        'paddle_rho_1050_v3_d_dx_6', 'paddle_rho_1050_v3: D/dx = 4 − 5',
        "paddle_rho_2500_v3, the study's", 'paddle_rho_2500_v3_d_dx_4',
        'paddle_rho_2500_v3_d_dx_6',
        'D/dx = 5: paddle_rho_2500_v3 − paddle_rho_1050_v3',
        "paddle_rho_1050_v5, the study's", 'paddle_rho_1050_v5_d_dx_4',
        "paddle_rho_2500_v5, the study's", 'paddle_rho_2500_v5_d_dx_4',
        'paddle_rho_2500_v5: D/dx = 4 − 5',
        'D/dx = 5: paddle_rho_2500_v5 − paddle_rho_1050_v5',
        # One case, whose densities separate within the run: no density
        # rows.
        "paddle_mixed_1050_2500_v1, the study's",
        'paddle_mixed_1050_2500_v1_d_dx_4', 'paddle_mixed_1050_2500_v1_d_dx_6',
        'paddle_mixed_1050_2500_v1: D/dx = 6 − 5',
        "paddle_mixed_1050_2500_v3, the study's",
        'paddle_mixed_1050_2500_v3_d_dx_4',
        "paddle_mixed_1050_2500_v5, the study's",
        'paddle_mixed_1050_2500_v5_d_dx_4',
        "paddle_size_ratio_1.2_v1, the study's",
        'paddle_size_ratio_1.2_v1_d_dx_4', 'paddle_size_ratio_1.2_v1_d_dx_6',
        "paddle_rho_1500_v1, the study's", 'paddle_rho_1500_v1_d_dx_4',
        "paddle_rho_1500_v3, the study's", 'paddle_rho_1500_v3_d_dx_4',
        "paddle_rho_1500_v5, the study's", 'paddle_rho_1500_v5_d_dx_4',
        "impeller_rho_1050_v1, the study's", 'impeller_rho_1050_v1_d_dx_4',
        'impeller_rho_1050_v1_d_dx_6',
        "impeller_rho_1050_v3, the study's", 'impeller_rho_1050_v3_d_dx_4',
        'impeller_rho_1050_v3_d_dx_6']
    assert rows[0][1:7] == ['run (%s)' % rows[0][1][5:12], '5', '2500',
                            '75000', '4000', '0.90 ± 0.10 (0.04)']
    assert rows[1][1:3] == ['not run', '4']
    assert rows[2][2:5] == ['6', '3600', '90000']
    assert rows[2][6] == '1.10 ± 0.10 (0.04)'
    assert rows[5][1].startswith('outdated run')
    # +0.2 = sqrt(3) 0.2 / 0.1 = 3.5 standard errors, 0.2 / 0.15 = 1.3
    # relabelling s.d.; the heights do not move, so they have no standard
    # error.
    assert rows[3][6] == '+0.20 (+3.5 s.e., +1.3 chance s.d.)'
    assert rows[3][9] == '+0.10'
    assert rows[7][9] == '+0.30'
    assert rows[8][9] == '-0.60' and rows[9][9] == '-0.40'
    assert rows[9][6] == '-0.20 (-3.5 s.e., -1.3 chance s.d.)'
    assert rows[11][2] == '4' and rows[12][1:3] == ['not run', '6']
    assert rows[13][9] == '-0.20'
    assert rows[15][1:3] == ['not run', '4'] and rows[17][9] == '-0.60'
    assert rows[19][1:3] == ['not run', '4'] and rows[21][2] == '4'
    assert rows[22][9] == '+0.10' and rows[23][9] == '-0.60'
    assert rows[25][1:3] == ['not run', '4'] and rows[26][2] == '6'
    assert rows[27][9] == '+0.20'
    assert [r[1] for r in rows[28:]] == ['not run'] * 19
    assert (tmp_path / 'records' / 'study_resolution' /
            'paddle_rho_1050_v1_d_dx_6.json').exists()
    assert all((tmp_path / 'figures' / 'study_resolution' /
                ('mixing_vs_time_%s.png' % v)).exists()
               for v in ('v1', 'v3', 'v5', 'mixed_1050_2500_v1',
                         'mixed_1050_2500_v3', 'mixed_1050_2500_v5',
                         'size_ratio_1.2_v1',
                         'rho_1500_v1', 'rho_1500_v3', 'rho_1500_v5',
                         'impeller_rho_1050_v1', 'impeller_rho_1050_v3'))


def synthetic_impeller_run(path, d_dx, alpha_delta, fluid_power,
                           speed=3, t_final=11.0, caught=None, lacey=0.5,
                           touching=None, **options):
    """A made-up completed impeller run of density 1050 to ``t_final``,
    sampled every 0.05 s (every tenth, a record's, every 0.5 s), with scheme
    alpha = delta = ``alpha_delta``: the fluid's torque on the impeller
    takes ``fluid_power`` W/m before t = 2 s and twice it from then, the
    disks' 10 W/m throughout (with ``touching`` (a, b), for a <= t < b
    only, and none otherwise). With ``caught`` (a, b), it has the impeller
    series, output every 0.5 s: the fluid turning at 0.9 of the impeller's
    rate inside the blades' circle and a disk 0.37 m from the shaft for a
    <= t < b (0.6 m otherwise), when the blades' stretch 0.3-0.4 m takes
    +2 N m/m instead of -10. Its Lacey index is ``lacey`` throughout, with
    a chance spread (s.d. of random relabellings) of 0.1. Other
    ``options`` are added to its parameters."""
    import subprocess
    head = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=ROOT,
                          capture_output=True, text=True).stdout.strip()
    n = int(round(t_final / 0.05)) + 1
    t = [0.05 * k for k in range(n)]
    rate = 2.0 * speed
    fluid = [fluid_power * (1 if k < 40 else 2) for k in range(n)]
    res = {'status': 'completed', 'code_version': head, 'run_time_s': 7000,
           't_final': t_final, 'n_particles': 20567, 'n_steps': 91440,
           'parameters': dict(stirrer='impeller', speed=float(speed),
                              density=1050.0, body_guard='surface',
                              d_dx=float(d_dx), alpha=None, delta=None,
                              final_time=t_final, **options),
           'scheme': {'body_guard': 'surface', 'alpha': alpha_delta,
                      'delta': alpha_delta},
           'errors': {'mean_lacey_last_quarter': 0.9,
                      'mean_layering_last_quarter': 0.2,
                      'mean_resting_last_quarter': 0.0,
                      'final_suspended_fraction': 0.9,
                      'mean_power_W': 170.0, 'largest_overlap_over_R': 0.0,
                      'fluid_volume_change_rel': 0.001},
           'curves': {'mixing': {'t': t, 'lacey': [lacey] * n,
                                 'lacey_relabelled_sd': [0.1] * n,
                                 **{k: [0.5] * n for k in (
                                     'layering', 'mean_up', 'suspended',
                                     'resting')}},
               'stirrer': {'t': t, 'v': [[0.0, 0.0, 0.0]] * n,
                           'omega': [[0.0, 0.0, rate]] * n,
                           'F_fluid': [[0.0, 0.0, 0.0]] * n,
                           'F_particles': [[0.0, 0.0, 0.0]] * n,
                           'T_fluid': [[0.0, 0.0, -p / rate]
                                       for p in fluid],
                           'T_particles': [
                               [0.0, 0.0, -10.0 / rate if touching is None
                                or touching[0] <= s < touching[1] else 0.0]
                               for s in t]}}}
    if caught is not None:
        out = [0.5 * k for k in range(int(round(t_final / 0.5)) + 1)]
        inside = [caught[0] <= s < caught[1] for s in out]
        res['curves']['impeller'] = {
            't': out, 'omega': [rate] * len(out),
            'fluid_rate_inside': [0.9 * rate] * len(out),
            'fluid_L': [200.0] * len(out),
            'nearest_disk_r': [0.37 if i else 0.6 for i in inside],
            'T_fluid_0-0.3m': [-1.0] * len(out),
            'T_fluid_0.3-0.4m': [2.0 if i else -10.0 for i in inside],
            'T_fluid_0.4-0.5m': [-20.0] * len(out)}
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, 'results.json'), 'w') as f:
        json.dump(res, f)


def test_impeller_dissipation_runs_d_dx_6_with_the_study_s_terms(
        tmp_path, monkeypatch, automate):
    """``ImpellerDissipation``: the study's impeller at 1 and 3 m/s at
    D/dx = 6 with alpha = delta = 0.12; its table sets each beside the
    study's run and StudyResolution's at D/dx = 6 with the power into the
    fluid before and after t = 2 s, from every tenth sample."""
    problem = set_up(automate, automate.ImpellerDissipation, tmp_path,
                     monkeypatch)
    assert variant_changes(problem) == [
        ('impeller_rho_1050_v%d_d_dx_6_alpha_delta_0.12' % v,
         dict(d_dx=6, alpha=0.12, delta=0.12)) for v in (1, 3)]
    assert all(c.job_info == automate.JOB for c in problem.cases)
    sims = tmp_path / 'outputs'
    synthetic_impeller_run(str(sims / 'stirred_tank_study' /
                               'impeller_rho_1050_v3'), 5, 0.1, 100.0)
    synthetic_impeller_run(str(sims / 'study_resolution' /
                               'impeller_rho_1050_v3_d_dx_6'), 6, 0.1, 50.0)
    synthetic_impeller_run(problem.cases[1].input_path(), 6, 0.12, 90.0)
    # A run made with alpha = delta = 0.1 in the place of the 1 m/s run
    # does not count.
    synthetic_impeller_run(problem.cases[0].input_path(), 6, 0.1, 90.0,
                           speed=1)
    problem.run()
    rows = [r.split(' | ') for r in (
        tmp_path / 'figures' / 'impeller_dissipation' / 'table.md')
        .read_text().splitlines()[2:]]
    assert [r[0].lstrip('| ') for r in rows] == [
        "impeller_rho_1050_v1, the study's (D/dx = 5)",
        'impeller_rho_1050_v1_d_dx_6, alpha = delta = 0.1',
        'impeller_rho_1050_v1_d_dx_6_alpha_delta_0.12',
        "impeller_rho_1050_v3, the study's (D/dx = 5)",
        'impeller_rho_1050_v3_d_dx_6, alpha = delta = 0.1',
        'impeller_rho_1050_v3_d_dx_6_alpha_delta_0.12']
    assert rows[0][1] == 'not run'
    assert rows[2][1] == 'outdated run, completed'
    # Every tenth sample, t = 0, 0.5, ..., 11 s: 0-2 s has four samples of
    # the first power and one of twice it, 2-11 s nineteen of twice it.
    assert [r[2:5] + r[12:16] for r in rows[3:]] == [
        ['5', '0.1', '0.1', '170', '120', '200', '183'],
        ['6', '0.1', '0.1', '170', '60', '100', '91'],
        ['6', '0.12', '0.12', '170', '108', '180', '164']]
    assert (tmp_path / 'figures' / 'impeller_dissipation' /
            'power_vs_time.png').exists()


def test_impeller_caught_disk_tables_the_flow_at_the_blades_by_window(
        tmp_path, monkeypatch, automate):
    """``ImpellerCaughtDisk``: the study's 1 m/s impeller again to 7 s, at
    D/dx = 6 with alpha = delta = 0.1 to 4 s, and at D/dx = 7 with alpha =
    delta = 0.14 to 6 s, beside ImpellerDissipation's D/dx = 6 run; its table
    gives each run's window means of the power into the fluid and of the
    impeller series."""
    problem = set_up(automate, automate.ImpellerCaughtDisk, tmp_path,
                     monkeypatch)
    assert variant_changes(problem) == [
        ('impeller_rho_1050_v1_tf_7', dict(tf=7)),
        ('impeller_rho_1050_v1_d_dx_6_tf_4', dict(d_dx=6, tf=4)),
        ('impeller_rho_1050_v1_d_dx_7_alpha_delta_0.14_tf_6',
         dict(d_dx=7, alpha=0.14, delta=0.14, tf=6))]
    assert all(c.job_info == automate.JOB for c in problem.cases)
    at_6 = problem.compared_runs()[2][3].input_path()
    synthetic_impeller_run(problem.cases[0].input_path(), 5, 0.1, 100.0,
                           speed=1, t_final=7.0, caught=(9, 9))
    synthetic_impeller_run(at_6, 6, 0.12, 50.0, speed=1, caught=(3, 5))
    synthetic_impeller_run(problem.cases[2].input_path(), 7, 0.14, 60.0,
                           speed=1, t_final=6.0, caught=(3, 5.5))
    problem.run()
    rows = [r.split(' | ') for r in (
        tmp_path / 'figures' / 'impeller_caught_disk' / 'table.md')
        .read_text().splitlines()[2:]]
    assert [r[0].lstrip('| ') for r in rows] == 4 * [
        'impeller_rho_1050_v1_tf_7'] + [
        'impeller_rho_1050_v1_d_dx_6_tf_4'] + 6 * [
        'impeller_rho_1050_v1_d_dx_6_alpha_delta_0.12'] + 4 * [
        'impeller_rho_1050_v1_d_dx_7_alpha_delta_0.14_tf_6']
    assert rows[4][1].rstrip(' |') == 'not run'
    assert [r[2] for r in rows[:4]] == ['1-2 s', '2-3 s', '3-5 s', '5-7 s']
    # The last window ends with the run, at 6 s: outputs at 5, 5.5 and 6 s,
    # the disk caught at 5 s only.
    assert rows[-1][2:] == ['5-6 s', '120', '0.900', '-1.0', '-6.0',
                            '-20.0', '0.523', '1/3 |']
    # 3-5 s at D/dx = 6: every tenth sample, 3, 3.5, ..., 5 s, has twice
    # 50 W/m; of the outputs at 3, 3.5, 4, 4.5 and 5 s the first four have
    # the disk at 0.37 m and +2 N m/m on 0.3-0.4 m, the last 0.6 m and -10.
    assert rows[7][2:] == ['3-5 s', '100', '0.900', '-1.0', '-0.4', '-20.0',
                           '0.416', '4/5 |']
    assert rows[2][2:] == ['3-5 s', '200', '0.900', '-1.0', '-10.0', '-20.0',
                           '0.600', '0/5 |']
    assert (tmp_path / 'figures' / 'impeller_caught_disk' /
            'caught_disk.png').exists()


def test_impeller_repeats_count_the_runs_with_a_disk_between_the_blades(
        tmp_path, monkeypatch, automate):
    """``ImpellerRepeats``: the study's 1 m/s impeller to 5 s from starts
    moved by up to 1e-4 m, five at D/dx = 5 and four at D/dx = 6 with alpha
    = delta = 0.12, beside ImpellerCaughtDisk's runs; its table gives each
    run's means over 3-5 s and, for each resolution with more than one run
    to 5 s, the power's mean, spread and range and how many had a disk
    between the blades then; and the closest a disk came from 2 s."""
    problem = set_up(automate, automate.ImpellerRepeats, tmp_path,
                     monkeypatch)
    jitter = 'disk_jitter_0.0001_seed_%d_tf_5'
    assert variant_changes(problem) == [
        ('impeller_rho_1050_v1_' + jitter % seed,
         dict(disk_jitter=1e-4, seed=seed, tf=5))
        for seed in (1, 2, 3, 4, 5)] + [('impeller_rho_1050_v1_d_dx_6_alpha_delta_0.12_' + jitter % seed,
          dict(d_dx=6, alpha=0.12, delta=0.12, disk_jitter=1e-4, seed=seed,
               tf=5)) for seed in (1, 2, 3, 4)]
    assert all(c.job_info == automate.JOB for c in problem.cases)
    runs = problem.compared_runs()
    assert [r[2] for r in runs[:4]] == [
        'impeller_rho_1050_v1_tf_7', 'impeller_rho_1050_v1_d_dx_6_tf_4',
        'impeller_rho_1050_v1_d_dx_6_alpha_delta_0.12',
        'impeller_rho_1050_v1_d_dx_7_alpha_delta_0.14_tf_6']
    synthetic_impeller_run(runs[0][3].input_path(), 5, 0.1, 100.0, speed=1,
                           t_final=7.0, caught=(9, 9), touching=(9, 9))
    synthetic_impeller_run(runs[2][3].input_path(), 6, 0.12, 50.0, speed=1,
                           caught=(3, 5), touching=(3, 5))
    synthetic_impeller_run(runs[3][3].input_path(), 7, 0.14, 60.0, speed=1,
                           t_final=6.0, caught=(9, 9))
    # Seed 2's disk at D/dx = 5 rides between the blades over 3-4.6 s, at
    # more than half the window's outputs: caught; seed 4's over 2-3 s,
    # before the window; seed 3's at D/dx = 6 over 4-5 s, at two outputs of
    # five: a disk passing the tips, not caught. Each disk inside the
    # circle touches the blades then, but seed 2's, which rides with the
    # fluid between them. Seed 5 at D/dx = 5 has not run.
    for case, (d_dx, alpha), seed, power, caught, lacey in zip(
            problem.cases[:4] + problem.cases[5:],
            4 * [(5, 0.1)] + 4 * [(6, 0.12)],
            2 * (1, 2, 3, 4), (100.0, 110.0, 90.0, 100.0, 70.0, 80.0, 60.0,
                               90.0),
            ((9, 9), (3, 4.6), (9, 9), (2, 3), (9, 9), (9, 9), (4, 5),
             (9, 9)), (0.6, 0.7, 0.8, 0.9, 0.5, 0.5, 0.5, 0.5)):
        synthetic_impeller_run(case.input_path(), d_dx, alpha, power,
                               speed=1, t_final=5.0, caught=caught,
                               touching=(9, 9) if seed == 2 and d_dx == 5
                               else caught, lacey=lacey, disk_jitter=1e-4,
                               seed=seed)
    problem.run()
    lines = (tmp_path / 'figures' / 'impeller_repeats' / 'table.md'
             ).read_text().splitlines()
    header, rows = lines[0].split(' | '), [
        [c.strip(' |') for c in r.split(' | ')] for r in lines[2:]]
    assert all(len(r) == len(header) for r in rows if len(r) > 2)
    assert [r[0] for r in rows] == [r[0] for r in runs] + [
        'the 5 runs at D/dx = 5, alpha = 0.1, delta = 0.1',
        'the 5 runs at D/dx = 6, alpha = 0.12, delta = 0.12']
    assert rows[1][1] == rows[8][1] == 'not run'
    # Every tenth sample over 3-5 s: twice the power before 2 s. D/dx = 7
    # has one run: no summary.
    assert [r[6] for r in rows if len(r) > 2] == [
        '200', '100', '120', '200', '220', '180', '200', '140', '160',
        '120', '180', '200 +- 14 (180-220)', '140 +- 32 (100-180)']
    assert rows[0][2:5] == ['5', '0.1, 0.1', 'none']
    # Seed 2: outputs at 3 to 4.5 s of 3, 3.5, ..., 5 s with the disk.
    assert rows[5][2:6] == ['5', '0.1, 0.1', '0.0001 m, seed 2', '3-5 s']
    assert rows[5][-6:-4] == ['4/5', '0.370'] and \
        rows[4][-6:-4] == ['0/5', '0.600']
    # Seed 4's disk came in at 2 and 2.5 s: none in the window, but the
    # closest approach counts from 2 s.
    assert rows[7][-6:-4] == ['0/5', '0.370']
    assert rows[2][-6:-4] == ['4/5', '0.370'] and \
        rows[9][2:4] == ['6', '0.12, 0.12']
    # Seed 3 at D/dx = 6: outputs at 4 and 4.5 s with the disk.
    assert rows[11][-6:-4] == ['2/5', '0.370']
    # Caught: seed 2 at D/dx = 5; ImpellerDissipation's run (4/5) at 6.
    assert [r[-6] for r in rows[-2:]] == ['1 of 5 runs caught a disk'] * 2
    # A disk touching the blades at 3-4.5 s of 3, 3.5, ..., 5 s: 8 W/m into
    # the disks, riding a blade; seed 2's touches them at no sample.
    assert rows[2][-2:] == ['8', '4/5'] and rows[5][-2:] == ['0', '0/5']
    assert [r[-1] for r in rows[-2:]] == [
        '0 of 5 runs had a disk ride a blade',
        '1 of 5 runs had a disk ride a blade']
    # The Lacey index of each run and its chance spread; over the five at
    # D/dx = 5 (0.5, 0.6, ..., 0.9), 0.7 with s.d. 0.158.
    assert rows[4][-4:-2] == ['0.600', '0.100']
    assert [r[-4:-2] for r in rows[-2:]] == [
        ['0.700 +- 0.158 (0.500-0.900)', '0.100'],
        ['0.500 +- 0.000 (0.500-0.500)', '0.100']]
    assert (tmp_path / 'figures' / 'impeller_repeats' /
            'repeats.png').exists()
