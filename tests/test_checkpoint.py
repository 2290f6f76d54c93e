"""Checkpoints (:mod:`sph_dem.checkpoint`): a run stopped and resumed from
its checkpoint ends bit-identical to the run that went straight through."""

import os
import pickle

import numpy as np
import pytest
from pysph.base.utils import get_particle_array

from sph_dem.checkpoint import (array_state, check_same_options,
                                object_state, restore_array_state,
                                restore_checkpoint, restore_object_state)
from sph_dem.rigid_body import RigidBodies

R, DT = 0.05, 1e-4


def _sliding_disk():
    """A disk body sliding at 1 m/s on a floor with friction 0.3: it slips
    for about 0.11 s, with its tangential spring at the Coulomb bound."""
    from sph_dem.body_contact import BodyContact
    from sph_dem.materials import Material
    from sph_dem.scheme import PlaneWall
    members = get_particle_array(name='disk', x=[0.0], y=[R], u=[1.0],
                                 m=[1.0])
    members.add_property('body_id', type='int')
    for p in ('fx', 'fy', 'fz'):
        members.add_property(p)
    bodies = RigidBodies(members, gravity=(0.0, -9.81, 0.0), inertia=[
        R * R * np.diag([0.25, 0.25, 0.5])])
    rubber = Material(1e7, 0.3, 1000.0)
    bodies.contact = BodyContact(rubber, radius=[R], restitution=0.5,
                                 wall_restitution=0.5, wall_friction=0.3,
                                 planes=[PlaneWall((0, 0, 0), (0, 1, 0))],
                                 wall_material=rubber)
    bodies.sum_forces(0.0)
    return bodies


def _advance(bodies, step0, steps):
    for k in range(step0, step0 + steps):
        bodies.kick(0.5 * DT)
        bodies.drift(DT)
        bodies.sum_forces((k + 1) * DT)
        bodies.kick(0.5 * DT)


def _checkpoint(bodies, with_contact=True):
    state = {'bodies': object_state(bodies),
             'members': array_state(bodies.members)}
    if with_contact:
        state['contact'] = object_state(bodies.contact)
    return pickle.dumps(state)


def _resume(saved):
    bodies = _sliding_disk()
    state = pickle.loads(saved)
    restore_object_state(bodies, state['bodies'])
    restore_array_state(bodies.members, state['members'])
    if 'contact' in state:
        restore_object_state(bodies.contact, state['contact'])
    return bodies


def test_resumed_bodies_and_contact_history_continue_exactly():
    """Once it rolls (0.12 s), the disk is checkpointed, and a new disk made
    from the same inputs continues from the checkpoint to 0.15 s: every
    number equals the straight run's. Without the contact's tangential
    spring in the checkpoint it does not. (While the disk slips the spring
    sits at the Coulomb bound, and forgetting it changes nothing.)"""
    straight = _sliding_disk()
    _advance(straight, 0, 1500)
    first = _sliding_disk()
    _advance(first, 0, 1200)
    assert first.contact.history, 'the disk rolls on a tangential spring'
    for with_contact, same in ((True, True), (False, False)):
        resumed = _resume(_checkpoint(first, with_contact))
        _advance(resumed, 1200, 300)
        for name in ('x', 'v', 'L', 'R', 'F', 'T'):
            assert np.array_equal(getattr(resumed, name),
                                  getattr(straight, name)) == same, name
    assert straight.v[0, 0] == pytest.approx(2.0 / 3.0, rel=1e-3)  # rolls


def test_array_state_refuses_another_scene():
    saved = array_state(get_particle_array(name='fluid', x=[0.0, 1.0]))
    with pytest.raises(ValueError, match="'fluid' has 2 particles"):
        restore_array_state(get_particle_array(name='fluid', x=[0.0]), saved)
    again = get_particle_array(name='fluid', x=[0.0, 1.0])
    again.add_property('f', stride=3)
    saved = array_state(again)
    again.remove_property('f')
    again.add_property('f', stride=2)
    with pytest.raises(ValueError, match="'f' of array 'fluid' has shape "
                       r"\(6,\) in the checkpoint and \(4,\) in the scene; "
                       'resume with the options'):
        restore_array_state(again, saved)
    with pytest.raises(ValueError, match=r"arrays \['fluid', 'wall'\], the "
                       "scene has \\['fluid'\\]; resume with the options the "
                       'run was started with, or start it again without'):
        restore_checkpoint({'arrays': {'fluid': saved, 'wall': saved},
                            'objects': {}}, None, [again], {})


def test_unreadable_or_other_version_checkpoints_are_refused(tmp_path):
    from sph_dem.checkpoint import read_checkpoint
    path = tmp_path / 'checkpoint.pkl'
    path.write_bytes(b'')       # e.g. the machine went down while writing
    with pytest.raises(ValueError, match='cannot be read'):
        read_checkpoint(str(path))
    bodies = _sliding_disk()
    state = object_state(bodies)
    del state['L']
    with pytest.raises(ValueError, match='this version keeps'):
        restore_object_state(bodies, state)


def test_resume_with_other_options_is_refused_by_name():
    check_same_options({'speed': 3.0, 'quiet': False},
                       {'speed': 3.0, 'quiet': True}, free=('quiet',))
    with pytest.raises(ValueError, match=r'speed=3\.0 \(now 5\.0\)'):
        check_same_options({'speed': 3.0}, {'speed': 5.0})
    # An option the example gained after the run started counts as its
    # default: resuming with the default goes on, with another value not.
    defaults = {'speed': 1.0, 'paddle_turn': 3.0}
    check_same_options({'speed': 3.0}, {'speed': 3.0, 'paddle_turn': 3.0},
                       defaults=defaults)
    with pytest.raises(ValueError, match=r'paddle_turn=3\.0 \(now 3\.3\)'):
        check_same_options({'speed': 3.0}, {'speed': 3.0, 'paddle_turn': 3.3},
                           defaults=defaults)


@pytest.mark.slow
def test_stirred_tank_resumed_run_is_bit_identical(tmp_path):
    """The 2D stirred tank to 0.03 s (outputs every 0.01 s) straight, and
    stopped at step 100 (``--max-steps``), then resumed with ``--resume``
    from its checkpoint at the 0.01 s output: the same particles at the end,
    the same mixing and stirrer records; the output the stopped part wrote
    after its checkpoint is removed, as are those of an earlier run in the
    same directory, with its records, and the resume is recorded with the
    code of each part."""
    from conftest import load_example

    from sph_dem.analysis import (git_version, load_output, output_files,
                                  read_results)
    module = load_example('stirred_tank_mixing')
    args = ['-q', '--tf', '0.03', '--n-frames', '3', '--snapshots', '0.03']

    def run(name, *extra):
        app = module.StirredTankMixing()
        app.run(args + ['-d', str(tmp_path / name)] + list(extra))
        return app

    straight = run('straight')
    # An earlier run in the same directory (stopped at step 60, between
    # outputs): a fresh start removes its outputs.
    run('split', '--max-steps', '60')
    split_dir = str(tmp_path / 'split')
    stale = os.path.join(split_dir, 'history.npz')  # not a stirred tank's
    open(stale, 'w').close()
    run('split', '--max-steps', '100')
    assert not os.path.exists(stale)
    assert os.path.exists(os.path.join(split_dir, 'checkpoint.pkl'))
    # Options other than those it started with are refused, by name, and
    # so is a scheme other than the checkpoint's (here another kernel
    # written into it), even where the options agree.
    with pytest.raises(ValueError, match='speed'):
        run('split', '--resume', '--speed', '2')
    checkpoint = os.path.join(split_dir, 'checkpoint.pkl')
    with open(checkpoint, 'rb') as f:
        data = pickle.load(f)
    assert data['scheme']['kernel'] == 'QuinticSpline'
    assert data['code_versions'] == [git_version()]
    with open(checkpoint, 'wb') as f:
        pickle.dump(dict(data, scheme=dict(data['scheme'],
                                           kernel='WendlandQuintic')), f)
    with pytest.raises(ValueError, match="kernel='WendlandQuintic'"):
        run('split', '--resume')
    with open(checkpoint, 'wb') as f:
        pickle.dump(data, f)
    resumed = run('split', '--resume')
    files = [output_files(a.output_dir, a.fname) for a in (straight, resumed)]
    assert [os.path.basename(f) for f in files[0]] == \
        [os.path.basename(f) for f in files[1]]
    end = [load_output(f[-1])[0] for f in files]
    for array, props in (('fluid', ('x', 'y', 'u', 'v', 'rho')),
                         ('disk_bodies', ('x', 'y', 'u', 'v', 'R')),
                         ('stirrer_body', ('x', 'u'))):
        for p in props:
            assert np.array_equal(end[0][array].get(p), end[1][array].get(p)
                                  ), (array, p)
    res = [read_results(a.output_dir) for a in (straight, resumed)]
    assert res[1]['scheme'] == res[0]['scheme']
    assert res[0]['scheme']['kernel'] == 'QuinticSpline'
    assert res[0]['scheme']['h0'] == pytest.approx(1.2 * 0.11 / 5)
    assert res[1]['resumed_at'] == [pytest.approx(0.01)]
    assert res[0]['resumed_at'] == []
    assert res[1]['code_versions'] == [git_version()] * 2
    assert res[0]['code_versions'] == [git_version()]
    for curve in ('mixing', 'stirrer'):
        for key, values in res[0]['curves'][curve].items():
            assert np.array_equal(values, res[1]['curves'][curve][key]), key
    assert res[1]['n_steps'] == res[0]['n_steps']
    assert res[1]['run_time_s'] > 0.0


def test_resume_without_a_checkpoint_is_a_clear_error(run_example):
    with pytest.raises(ValueError, match='no checkpoint'):
        run_example('stirred_tank_mixing', 'StirredTankMixing', '--resume',
                    '--tf', '0.01')


def test_automate_resumes_a_stopped_case_only(tmp_path, automate):
    """``python automate.py`` continues a study case that stopped with a
    checkpoint and no results (``--resume``), and starts the others, or one
    that stopped on a check (it has results.json), afresh."""
    study = tmp_path / 'stirred_tank_study'
    for name, files in (('paddle_rho_1050_v1', ['checkpoint.pkl']),
                        ('paddle_rho_1050_v3', ['checkpoint.pkl',
                                                'results.json'])):
        (study / name).mkdir(parents=True)
        for f in files:
            (study / name / f).write_text('')
    problem = automate.StirredTankStudy(str(tmp_path), str(tmp_path / 'fig'))
    problem.setup()
    resumed = [os.path.basename(c.root) for c in problem.cases
               if '--resume' in c.command]
    assert resumed == ['paddle_rho_1050_v1']


def _sleeper(tag):
    """A live process whose command line holds ``tag`` (once it has
    started: until then its command line is that of its parent)."""
    import subprocess
    import sys
    import time
    proc = subprocess.Popen([sys.executable, '-c',
                             'import time; time.sleep(60)', tag])
    for _ in range(1000):
        with open('/proc/%d/cmdline' % proc.pid, 'rb') as f:
            if tag.encode() in f.read():
                return proc
        time.sleep(0.01)
    proc.kill()
    raise RuntimeError('the test process did not start')


def test_a_running_case_holds_its_output_directory(tmp_path):
    """A second run in the directory of a live one is refused by name; a
    dead process, or a live one that started at another time or runs
    something else (a process id reused), does not hold it; the run gives
    it back."""
    from sph_dem.checkpoint import claim_output_dir, live_run, process_start
    out = str(tmp_path)
    release = claim_output_dir(out, 'stirred_tank_mixing')
    assert live_run(out) == os.getpid()
    claim_output_dir(out, 'stirred_tank_mixing')    # itself again: allowed
    release()
    assert live_run(out) is None
    other = _sleeper('stirred_tank_mixing')
    try:
        with open(os.path.join(out, 'run.pid'), 'w') as f:
            f.write('%d\nstirred_tank_mixing\n' % other.pid)
        with pytest.raises(ValueError, match='in use by a run .*%d'
                           % other.pid):
            claim_output_dir(out, 'stirred_tank_mixing')
        with open(os.path.join(out, 'run.pid'), 'w') as f:
            f.write('%d\nstirred_tank_3d\n' % other.pid)
        assert live_run(out) is None
        # As claim_output_dir writes it: with the start time.
        for started, held in ((process_start(other.pid), True),
                              (process_start(other.pid) - 1, False)):
            with open(os.path.join(out, 'run.pid'), 'w') as f:
                f.write('%d\nstirred_tank_mixing\n%d\n'
                        % (other.pid, started))
            assert (live_run(out) == other.pid) == held
    finally:
        other.kill()
        other.wait()
    with open(os.path.join(out, 'run.pid'), 'w') as f:
        f.write('%d\nstirred_tank_mixing\n' % other.pid)
    assert live_run(out) is None


def test_automate_leaves_running_cases_and_repeated_stops_alone(tmp_path,
                                                                 automate):
    """automan's task of a case counts as done while the case runs in
    another process, when it stopped on a check with the case's options and
    the code of now or code since the case's last model change (stopped
    with other code or options, it is run again), when its run completed
    though its post-processing failed, and when it has no results here but
    a committed record made with its options and model."""
    import json

    from sph_dem.analysis import git_version
    out = tmp_path / 'case'
    out.mkdir()
    task = automate.CaseTask('python x.py', str(out), {})
    assert not task._is_done()
    other = _sleeper('stirred_tank_mixing')
    try:
        (out / 'run.pid').write_text('%d\nstirred_tank_mixing\n' % other.pid)
        assert task._is_done()
    finally:
        other.kill()
        other.wait()
    assert not task._is_done()
    for version, done in ((git_version(), True), ('0' * 40, False)):
        (out / 'results.json').write_text(json.dumps(
            {'status': 'unstable', 'message': 'overlap', 'code_version':
             version}))
        assert task._is_done() == done
    # With the case's last model change (since), a stop made by code that
    # contains it counts too, and one made before it does not.
    task.since = 'c6a603a91f12a7d5d5d0bdfdca659dd2e956177c'
    for version, done in (('c6a603a91f12a7d5d5d0bdfdca659dd2e956177c', True),
                          ('4566e1a3e0da34f78d27ec1458435ded6ee4d430', False)):
        (out / 'results.json').write_text(json.dumps(
            {'status': 'unstable', 'message': 'overlap', 'code_version':
             version}))
        assert task._is_done() == done
    # A stop with other options (the proximity form, left out of the
    # command line) does not count for a case that now runs the surface
    # form.
    stop = {'status': 'unstable', 'message': 'inside', 'code_version':
            git_version(), 'parameters': {'speed': 5.0, 'body_guard': None},
            'scheme': {'body_guard': 'proximity'}}
    (out / 'results.json').write_text(json.dumps(stop))
    for options, done in (({'speed': 5}, True),
                          ({'speed': 5, 'body_guard': 'proximity'}, True),
                          ({'speed': 5, 'body_guard': 'surface'}, False)):
        task.options = options
        assert task._is_done() == done
    # A case with no results here and a committed record made with its
    # options and with code since its model's change counts as done.
    (out / 'results.json').unlink()
    record = tmp_path / 'record.json'
    task.record = str(record)
    task.options = {'speed': 5, 'tf': 2.0}
    for parameters, version, done in (
            ({'speed': 5.0, 'final_time': 2.0}, task.since, True),
            ({'speed': 3.0, 'final_time': 2.0}, task.since, False),
            ({'speed': 5.0, 'final_time': 2.0},
             '4566e1a3e0da34f78d27ec1458435ded6ee4d430', False)):
        record.write_text(json.dumps({'status': 'completed', 'parameters':
                                      parameters, 'code_version': version}))
        assert task._is_done() == done
    record.unlink()
    # The study gives each case its problem's since and its options.
    study = automate.StirredTankStudy(str(tmp_path / 'study'),
                                      str(tmp_path / 'fig'))
    study.setup()
    tasks = {name.split('.', 1)[1]: t for name, t in study.get_requires()}
    assert tasks['paddle_size_ratio_1.2_v5'].since == study.since
    assert tasks['impeller_rho_1050_v5'].since == study.impeller_since
    assert tasks['paddle_rho_1050_v5'].options == dict(
        stirrer='paddle', speed=5, density=1050, lid=None, c0=100,
        alpha=0.0416, body_guard='surface')
    assert tasks['paddle_rho_1050_v5'].record == os.path.join(
        automate.RECORD_DIR, 'stirred_tank_study', 'paddle_rho_1050_v5.json')
    # A completed run whose post-processing failed after its results
    # (automan's job status: error) is not run again from zero.
    (out / 'results.json').write_text(json.dumps({'status': 'completed'}))
    (out / 'job_info.json').write_text(json.dumps({'status': 'error'}))
    (out / 'x.info').write_text(json.dumps({'completed': False}))
    assert not task._is_done()
    (out / 'x.info').write_text(json.dumps({'completed': True}))
    assert task._is_done()


def test_tables_say_where_an_unfinished_case_stands(tmp_path, automate):
    """A case without results reads 'not run', or 'stopped' or 'running'
    with the time of its last checkpoint."""
    assert automate.not_run(str(tmp_path)) == 'not run'
    with open(tmp_path / 'checkpoint.pkl', 'wb') as f:
        pickle.dump({'solver': {'t': 1.925}}, f)
    assert automate.not_run(str(tmp_path)) == 'stopped at t = 1.925 s'
    other = _sleeper('stirred_tank_mixing')
    try:
        (tmp_path / 'run.pid').write_text('%d\nstirred_tank_mixing\n'
                                          % other.pid)
        assert automate.not_run(str(tmp_path)) == 'running at t = 1.925 s'
    finally:
        other.kill()
        other.wait()
