"""Checkpoints: continue a run from its last output.

PySPH's own ``--restart-file`` reloads the particle arrays of an output
file in place of ``create_particles`` (pysph 1.0b2 marks it "not tested,
probably does not work"). That is not enough here, for two reasons:

- a scene keeps part of its state in Python objects that refer to the
  arrays made by ``create_particles``: the rigid bodies' centres,
  orientations, momenta and forces (:class:`sph_dem.rigid_body.
  RigidBodies`), the tangential spring of every body contact
  (:class:`sph_dem.body_contact.BodyContact`), the run's records and
  checks;
- an output file holds only the output properties, not the accelerations
  of the last force evaluation. Re-evaluating them at the start would use
  the full-step velocities where the kick-drift-kick step used the
  half-step ones, and the resumed run would drift from the continuous one.

A checkpoint keeps all of it: every property and constant of every
particle array, the solver's time, step and count, and, for each object
given, the attributes named in its ``checkpoint_state``. The scene is built
again from the same options (so that every object exists and refers to the
right arrays), then the checkpoint is copied into it; a resumed run is then
bit-identical to the continuous one (``tests/test_checkpoint.py``). A
periodic scene is not supported: its arrays hold ghost copies between
steps, which a new scene does not have yet; a checkpoint of one is refused
when it is written.

A long run also claims its output directory (:func:`claim_output_dir`):
a second run started in it, by hand or by ``automate.py`` while the first
is still going, would remove the first one's newer outputs and both would
write the same checkpoint.
"""

import os
import pickle


def object_state(obj):
    """The attributes of ``obj`` named in its ``checkpoint_state``."""
    return {name: getattr(obj, name) for name in obj.checkpoint_state}


def restore_object_state(obj, state):
    """Set the saved attributes of ``obj``; refuse a checkpoint that does not
    hold exactly its ``checkpoint_state`` (written by another version)."""
    if set(state) != set(obj.checkpoint_state):
        raise ValueError(
            'checkpoint: it holds %s of %s, this version keeps %s; start the '
            'run again without --resume.' % (sorted(state), type(obj).__name__,
                                             sorted(obj.checkpoint_state)))
    for name, value in state.items():
        setattr(obj, name, value)


def array_state(pa):
    """Copies of all properties and constants of a particle array, which
    must hold no ghost copies (a periodic scene)."""
    if pa.num_real_particles != pa.get_number_of_particles():
        raise ValueError(
            'checkpoint: array %r holds %d ghost copies (a periodic scene), '
            'which checkpoints do not support; run it without --resume.'
            % (pa.name, pa.get_number_of_particles() - pa.num_real_particles))
    return {'n': pa.get_number_of_particles(),
            'properties': {k: pa.get(k).copy() for k in pa.properties},
            'constants': {k: pa.get(k).copy() for k in pa.constants}}


def restore_array_state(pa, state):
    """Copy a saved array state into ``pa``, which must have the same
    particles and properties (the scene built from the same options)."""
    n = pa.get_number_of_particles()
    if state['n'] != n:
        raise ValueError(
            'checkpoint: array %r has %d particles in the checkpoint and %d '
            'in the scene; resume with the options the run was started with.'
            % (pa.name, state['n'], n))
    for kind in ('properties', 'constants'):
        for name, values in state[kind].items():
            target = pa.get(name)
            if target.shape != values.shape:
                raise ValueError(
                    'checkpoint: %r of array %r has shape %s in the '
                    'checkpoint and %s in the scene; resume with the '
                    'options the run was started with, or start it again '
                    'without --resume.'
                    % (name, pa.name, values.shape, target.shape))
            target[:] = values


def write_checkpoint(path, solver, particles, objects, **extra):
    """Write the checkpoint of the run now (between two steps) to ``path``,
    atomically: a run killed while writing keeps its previous checkpoint.
    ``objects``: ``{name: object}``, each with a ``checkpoint_state``."""
    data = {'solver': {'t': solver.t, 'dt': solver.dt, 'count': solver.count,
                       'prev_dt': solver._prev_dt,
                       'damping_factor': solver._damping_factor},
            'arrays': {pa.name: array_state(pa) for pa in particles},
            'objects': {k: object_state(o) for k, o in objects.items()},
            **extra}
    tmp = path + '.tmp'
    with open(tmp, 'wb') as f:
        pickle.dump(data, f, protocol=pickle.HIGHEST_PROTOCOL)
        f.flush()
        os.fsync(f.fileno())    # on disk before it replaces the last one
    os.replace(tmp, path)


def read_checkpoint(path):
    if not os.path.exists(path):
        raise ValueError(
            '--resume: there is no checkpoint %s; start the run without '
            '--resume.' % path)
    try:
        with open(path, 'rb') as f:
            return pickle.load(f)
    except (EOFError, pickle.UnpicklingError) as exc:
        raise ValueError(
            '--resume: the checkpoint %s cannot be read (%s); remove it and '
            'start the run without --resume.' % (path, exc)) from exc


def check_same_options(saved, now, free=(), defaults=None):
    """Refuse to resume with options (JSON-friendly ``{name: value}``) that
    differ from those the run started with, except those in ``free``. An
    option the run did not have (the example gained it since) counts as its
    value in ``defaults``, what a run without it computes."""
    saved = dict(defaults or {}, **saved)
    changed = sorted(k for k in set(saved) | set(now) if k not in free and
                     saved.get(k) != now.get(k))
    if changed:
        raise ValueError(
            '--resume: the run was started with other options: %s. Resume '
            'with the options it was started with.' % ', '.join(
                '%s=%r (now %r)' % (k, saved.get(k), now.get(k))
                for k in changed))


def restore_checkpoint(data, solver, particles, objects):
    """Copy a checkpoint into a scene built from the same options, and set
    the solver's time, step and count."""
    arrays = {pa.name: pa for pa in particles}
    if set(arrays) != set(data['arrays']):
        raise ValueError('checkpoint: arrays %s, the scene has %s; resume '
                         'with the options the run was started with, or '
                         'start it again without --resume.'
                         % (sorted(data['arrays']), sorted(arrays)))
    for name, state in data['arrays'].items():
        restore_array_state(arrays[name], state)
    if set(objects) != set(data['objects']):
        raise ValueError('checkpoint: objects %s, the scene has %s; resume '
                         'with the options the run was started with, or '
                         'start it again without --resume.'
                         % (sorted(data['objects']), sorted(objects)))
    for name, state in data['objects'].items():
        restore_object_state(objects[name], state)
    s = data['solver']
    solver.t, solver.dt, solver.count = s['t'], s['dt'], s['count']
    solver._prev_dt = s['prev_dt']
    solver._damping_factor = s['damping_factor']
    for pa in particles:
        pa.set_time(solver.t)


def output_count(path):
    """Step count in the name of a PySPH output file."""
    return int(os.path.splitext(path)[0].rsplit('_', 1)[1])


def remove_outputs_after(output_dir, fname, count):
    """Remove the output files written after step ``count``: by the part of
    the run that a resume repeats, or (``count`` = -1) by an earlier run in
    the same directory, which would otherwise be read with the new run's
    outputs and taken for checkpoint times. Returns their names."""
    from .analysis import output_files
    stale = [f for f in output_files(output_dir, fname)
             if output_count(f) > count]
    for f in stale:
        os.remove(f)
    return [os.path.basename(f) for f in stale]


RUN_PID = 'run.pid'


def process_start(pid):
    """When process ``pid`` started (clock ticks since boot, from Linux's
    ``/proc``), or None where that cannot be read."""
    try:
        with open('/proc/%d/stat' % pid) as f:
            stat = f.read()
    except OSError:
        return None
    # Fields after the command name, which may hold spaces: the 22nd field
    # of the line is the 20th of these.
    return int(stat[stat.rindex(')') + 2:].split()[19])


def live_run(output_dir):
    """The process id of a run that is going on in ``output_dir`` (its
    ``run.pid`` names a live process, started when that run started, of
    the same script), or None."""
    try:
        with open(os.path.join(output_dir, RUN_PID)) as f:
            pid, script, started = (f.read().split('\n') + [''])[:3]
        pid = int(pid)
    except (OSError, ValueError):
        return None
    if pid == os.getpid():
        return pid
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return None
    except PermissionError:     # alive, another user's
        pass
    # A process id can be reused, by any process once the machine has
    # started again: the start time tells them apart, else the script.
    now = process_start(pid)
    if started and now is not None:
        return pid if now == int(started) else None
    try:
        with open('/proc/%d/cmdline' % pid, 'rb') as f:
            if script.encode() not in f.read():
                return None
    except OSError:
        pass
    return pid


def claim_output_dir(output_dir, script):
    """Name this process (running ``script``) in ``output_dir``'s
    ``run.pid``, or refuse when another live run holds it. Returns a
    function that gives the directory back."""
    pid = live_run(output_dir)
    if pid is not None and pid != os.getpid():
        raise ValueError(
            'the output directory %s is in use by a run that is still going '
            '(process %d); wait for it, stop it, or give another -d.'
            % (output_dir, pid))
    path = os.path.join(output_dir, RUN_PID)
    started = process_start(os.getpid())
    with open(path, 'w') as f:
        f.write('%d\n%s\n%s\n' % (os.getpid(), script,
                                   '' if started is None else started))

    def release():
        if live_run(output_dir) == os.getpid():
            os.remove(path)
    return release
