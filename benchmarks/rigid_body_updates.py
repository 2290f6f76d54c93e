"""The Python side of the rigid bodies in one stirred-tank step, with the
bodies' own row-wise cross product (``sph_dem.rigid_body.cross_rows``)
against ``np.cross`` in its place, in the same process.

Sets up ``examples/stirred_tank_mixing.py`` (the 2D study's scene: 54 disks
and the paddle, D/dx = 5), or resumes the checkpoint of one of its runs
(``--checkpoint DIR``, e.g. a settled bed), and repeats the bodies' work of
one fluid step as ``sph_dem.integrator.RigidBodyKDKIntegrator`` does it:
half kick, drift (with the contact sub-steps), the sum of the members'
forces, half kick. The members' fluid forces are those the scene starts
with (zero at t = 0); the compiled fluid loops are not run. Before each
repetition every body set is put back to the same state, so both variants
do the same work (the restoring is not timed), and the script checks that
they end bit-identical: the bodies' state, their contacts' and the members'
particle properties.

Prints milliseconds a step for each variant and their ratio.

    python benchmarks/rigid_body_updates.py [--steps 200] [--checkpoint \\
        outputs/stirred_tank_study/paddle_rho_2500_v3]
"""

import argparse
import copy
import os
import tempfile
import time

os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

import numpy as np  # noqa: E402

import sph_dem.rigid_body as rigid_body  # noqa: E402
from sph_dem.app import load_example  # noqa: E402
from sph_dem.checkpoint import (array_state, object_state,  # noqa: E402
                                restore_object_state)
from stirred_tank_profile import resumed_application  # noqa: E402


def saved_state(objects):
    """Copies of the checkpoint state of the bodies, their contacts (with
    the tangential history) and obstacles."""
    return {name: copy.deepcopy(object_state(obj))
            for name, obj in objects.items()}


def restore(objects, state):
    for name, obj in objects.items():
        restore_object_state(obj, copy.deepcopy(state[name]))


def bodies_step(body_sets, t, dt):
    """The bodies' part of one kick-drift-kick step."""
    for b in body_sets:
        b.kick(0.5 * dt, t + 0.5 * dt)
    for b in body_sets:
        b.drift(dt)
    for b in body_sets:
        b.sum_forces(t + dt)
    for b in body_sets:
        b.kick(0.5 * dt, t + dt)


def timed(objects, body_sets, state, t, dt, steps):
    """Mean time of the step from ``state`` (the restoring not timed), and
    the state and members it ends with."""
    total = 0.0
    for _ in range(steps):
        restore(objects, state)
        start = time.perf_counter()
        bodies_step(body_sets, t, dt)
        total += time.perf_counter() - start
    members = [array_state(b.members) for b in body_sets]
    return total / steps, (saved_state(objects), members)


def same_bits(a, b):
    """Whether two saved states hold the same bits, number by number."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same_bits(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(map(same_bits, a, b))
    if isinstance(a, (np.ndarray, float)):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and a.tobytes() == b.tobytes()
    return a == b


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--steps', type=int, default=200)
    parser.add_argument('--checkpoint', metavar='DIR', default=None)
    args = parser.parse_args()
    out = tempfile.mkdtemp(prefix='rigid_body_updates_')
    if args.checkpoint:
        app, argv = resumed_application(args.checkpoint, out, False)
    else:
        app = load_example('stirred_tank_mixing').StirredTankMixing()
        argv = ['-d', out, '--n-frames', '1']
    app.setup(argv)
    body_sets = app.scheme.bodies
    objects = {name: obj for name, obj in app.checkpointed().items()
               if name != 'application' and name != 'fluid_watch'}
    t, dt = app.solver.t, app.solver.dt
    state = saved_state(objects)
    ours = rigid_body.cross_rows
    timings = {}
    for label, cross in (('np.cross', np.cross), ('cross_rows', ours)) * 2:
        rigid_body.cross_rows = cross
        per_step, end = timed(objects, body_sets, state, t, dt, args.steps)
        timings.setdefault(label, []).append(per_step)
        timings[label + ' state'] = end
    rigid_body.cross_rows = ours
    same = same_bits(timings['np.cross state'], timings['cross_rows state'])
    n_members = sum(b.members.get_number_of_particles() for b in body_sets)
    print('rigid bodies of the stirred tank from t = %g s: %d body sets, '
          '%d members, %d sub-step(s), %d steps each, two alternating runs '
          'of each' % (t, len(body_sets), n_members,
                       max(b.substeps for b in body_sets), args.steps))
    for label in ('np.cross', 'cross_rows'):
        print('  %-10s %s ms a step' % (label, ', '.join(
            '%.2f' % (1e3 * s) for s in timings[label])))
    print('  np.cross / cross_rows: %.2f (best of each); end states '
          'bit-identical: %s' % (min(timings['np.cross']) /
                                 min(timings['cross_rows']), same))


if __name__ == '__main__':
    main()
