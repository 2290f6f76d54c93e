"""What PySPH's OpenMP threads buy a stirred-tank run.

Runs an example with ``--openmp`` for ``--steps`` steps from the start,
once for each thread count of ``--threads`` (``OMP_NUM_THREADS``; each run
is its own process, since the count is fixed when the OpenMP runtime
starts), one after the other, and prints the wall time of the time loop a
step (``run_time_s`` of its results.json, without set-up and compilation)
and the speed-up against the first count. ``--repeat`` alternates the
counts that many times and compares the best of each.

Only PySPH's compiled equation loops run in parallel; the rigid bodies'
Python side (contact, placing members, the implicit solve) and output do
not, so the speed-up is below the thread count. Run it with nothing else
on the machine: a second process on the same cores takes the threads'
time.

    python benchmarks/openmp_threads.py [--example stirred_tank_3d.py]
        [--steps 30] [--threads 1,2] [--repeat 1]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(os.path.dirname(HERE), 'examples')


def time_run(example, steps, threads):
    """Particles and wall time a step of ``steps`` steps on ``threads``."""
    out = tempfile.mkdtemp(prefix='openmp_threads_')
    env = dict(os.environ, OMP_NUM_THREADS=str(threads),
               OMP_WAIT_POLICY=os.environ.get('OMP_WAIT_POLICY', 'PASSIVE'))
    cmd = [sys.executable, os.path.join(EXAMPLES, example), '--openmp',
           '-q', '-d', out, '--max-steps', str(steps), '--n-frames', '1']
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, 'results.json')) as f:
        results = json.load(f)
    shutil.rmtree(out, ignore_errors=True)
    return results['n_particles'], results['run_time_s'] / results['n_steps']


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--example', default='stirred_tank_3d.py',
                        help='stirred_tank_3d.py or stirred_tank_mixing.py')
    parser.add_argument('--steps', type=int, default=30)
    parser.add_argument('--threads', default='1,2',
                        help='Comma-separated thread counts; the first is '
                        'the baseline.')
    parser.add_argument('--repeat', type=int, default=1)
    args = parser.parse_args()
    counts = [int(n) for n in args.threads.split(',')]
    if args.steps < 1 or min(counts) < 1 or args.repeat < 1:
        raise SystemExit('--steps, --repeat and every count of --threads '
                         'must be at least 1')
    best = {}
    for _ in range(args.repeat):
        for n in counts:
            particles, step = time_run(args.example, args.steps, n)
            best[n] = min(best.get(n, step), step)
    print('%s, %d particles, %d steps from the start, best of %d:'
          % (args.example, particles, args.steps, args.repeat))
    for n in counts:
        print('  %2d thread(s): %7.1f ms a step, speed-up %.2f'
              % (n, 1e3 * best[n], best[counts[0]] / best[n]))


if __name__ == '__main__':
    main()
