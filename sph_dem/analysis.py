"""Reading outputs, error norms, reference data and ``results.json``."""

import json
import os
import subprocess

import numpy as np
from pysph.solver.utils import get_files, load

REFDATA_ENV = 'SPH_DEM_REFDATA'


def refdata_dir(benchmark):
    """Folder of a benchmark's reference curves.

    ``$SPH_DEM_REFDATA/<benchmark>`` if that variable is set, else
    ``../shared/refdata/<benchmark>`` beside the project checkout.
    """
    root = os.environ.get(REFDATA_ENV)
    if root is None:
        here = os.path.dirname(os.path.abspath(__file__))
        root = os.path.join(here, os.pardir, os.pardir, 'shared', 'refdata')
    path = os.path.normpath(os.path.join(root, benchmark))
    if not os.path.isdir(path):
        raise FileNotFoundError(
            'reference data for %r not found at %s; set %s to the refdata '
            'folder.' % (benchmark, path, REFDATA_ENV))
    return path


def output_files(output_dir, fname=None):
    """The PySPH output files of a run (of ``fname``, the script's name, if
    given, so that other runs in the same folder are ignored), in time
    order."""
    return get_files(output_dir, fname)


def load_output(fname):
    """``(arrays, solver_data)`` of one output file."""
    data = load(fname)
    return data['arrays'], data['solver_data']


def output_time(fname):
    """Time of one output file, without loading its particles when it is
    HDF5 (PySPH keeps it in the ``solver_data`` attributes)."""
    if fname.endswith('.hdf5'):
        import h5py
        with h5py.File(fname, 'r') as f:
            return float(f['solver_data'].attrs['t'])
    return float(load_output(fname)[1]['t'])


def linf(values):
    """Largest magnitude; NaN when there is nothing to compare."""
    return float(np.max(np.abs(values))) if len(values) else np.nan


def rms(values):
    """Root mean square; NaN when there is nothing to compare."""
    return float(np.sqrt(np.mean(np.square(values)))) if len(values) else \
        np.nan


def convergence_order(resolutions, errors):
    """Least-squares slope of log(error) against log(resolution spacing)."""
    x, y = np.log(np.asarray(resolutions)), np.log(np.asarray(errors))
    return float(np.polyfit(x, y, 1)[0])


def observed_order(spacings, values):
    """Observed order ``p`` and extrapolated value ``f0`` of three solutions
    ``values`` at ``spacings`` h1 > h2 > h3, from f_i = f0 + C h_i^p
    (Richardson's extrapolation with refinement ratios that may differ
    between the pairs, as in Celik et al., J. Fluids Eng. 130, 078001,
    2008): p solves
    (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p). Returns
    ``(nan, nan)`` when no p in (0, 20) does: the differences change sign
    (oscillating) or shrink more slowly than any positive order."""
    from scipy.optimize import brentq
    h1, h2, h3 = spacings
    f1, f2, f3 = values
    if f2 == f3:
        return np.nan, np.nan
    r = (f1 - f2) / (f2 - f3)

    def mismatch(p):
        return (h1**p - h2**p) / (h2**p - h3**p) - r

    lo, hi = 1e-6, 20.0
    if mismatch(lo) * mismatch(hi) > 0:
        return np.nan, np.nan
    p = brentq(mismatch, lo, hi)
    return float(p), float(f3 - (f2 - f3) * h3**p / (h2**p - h3**p))


def time_mean_error(values):
    """Standard error of the time mean of a correlated series ``values``
    sampled at even intervals: s sqrt((1 + 2 sum_k rho_k) / n), with s^2
    the series' variance, n its samples and the sum over the lags k before
    the sample autocorrelation rho_k first falls to zero or below; in time,
    s sqrt(2 tau / T) with tau = dt (1/2 + sum_k rho_k) the integrated
    autocorrelation time and T = n dt (white noise: s / sqrt(n)). The
    estimate is low when T spans few times tau: for a first-order
    autoregressive series, by 16 % at T = 22 tau (tested). NaN for fewer
    than three samples."""
    y = np.asarray(values, float)
    n = len(y)
    if n < 3:
        return np.nan
    y = y - y.mean()
    variance = np.mean(y * y)
    if variance == 0.0:
        return 0.0
    spectrum = np.fft.rfft(y, 2 * n)
    rho = np.fft.irfft(spectrum * np.conj(spectrum))[1:n] / (n * variance)
    lags = np.argmax(rho <= 0.0) if np.any(rho <= 0.0) else len(rho)
    return float(np.sqrt(variance * (1.0 + 2.0 * rho[:lags].sum()) / n))


def _jsonable(value):
    """Plain JSON types; NaN and infinities become null."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def run_summary(output_dir, info_fname, fname=None):
    """Particle count, step count and solve wall time of a finished run
    (over all its parts, when it was resumed at the times ``resumed_at``),
    and the code of each part (``code_versions``; empty for a run from
    before they were kept)."""
    files = output_files(output_dir, fname)
    arrays, solver_data = load_output(files[-1])
    n_particles = int(sum(pa.get_number_of_particles()
                          for pa in arrays.values()))
    with open(info_fname) as f:
        info = json.load(f)
    return {'n_particles': n_particles, 'n_steps': int(solver_data['count']),
            't_final': float(solver_data['t']),
            'dt': float(solver_data['dt']),
            'run_time_s': float(info.get('cpu_time', 0.0)),
            'completed': bool(info.get('completed', False)),
            'resumed_at': info.get('resumed_at', []),
            'code_versions': info.get('code_versions', [])}


def git_version():
    """The git commit of the sph_dem checkout that runs (with ``+changes``
    when its tracked files differ from it), or None outside a checkout."""
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        commit = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=here,
                                capture_output=True, text=True, check=True)
        changed = subprocess.run(['git', 'status', '--porcelain',
                                  '--untracked-files=no'], cwd=here,
                                 capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return commit.stdout.strip() + ('+changes' if changed.stdout.strip()
                                    else '')


def write_results(output_dir, case, parameters, summary, errors, curves,
                  status='completed', code_version=None, **extra):
    """Write ``results.json`` and return its path.

    ``curves`` maps a curve name to ``{axis_name: list, ...}``; the file
    also names the code that made it, ``code_version`` (by default
    :func:`git_version` now).
    """
    results = {'case': case, 'status': status, 'parameters': parameters,
               'code_version': code_version or git_version()}
    results.update(summary)
    results['errors'] = errors
    results['curves'] = curves
    results.update(extra)
    path = os.path.join(output_dir, 'results.json')
    with open(path, 'w') as f:
        json.dump(_jsonable(results), f, indent=1)
    return path


def read_results(output_dir):
    with open(os.path.join(output_dir, 'results.json')) as f:
        return json.load(f)


class BodyHistory:
    """Time series of rigid bodies (:class:`sph_dem.rigid_body.
    RigidBodies`): centre ``x``, velocity ``v``, angular velocity ``omega``
    and the force and torque of their members (fluid and sphere contacts,
    without weight and body-level contact) ``F_members``, ``T_members``;
    arrays of shape (n_records, n_bodies, 3)."""

    FIELDS = ('x', 'v', 'omega', 'F_members', 'T_members')

    def __init__(self):
        self.t = []
        self.data = {k: [] for k in self.FIELDS}

    def record(self, t, bodies):
        self.t.append(t)
        for k in self.FIELDS:
            self.data[k].append(np.array(getattr(bodies, k), copy=True))

    def save(self, path):
        np.savez(path, t=np.asarray(self.t),
                 **{k: np.asarray(v) for k, v in self.data.items()})

    @staticmethod
    def load(path):
        return dict(np.load(path))


def read_csv(path, sort=False):
    """The two columns (x, y) of a reference CSV file (no header), in the
    file's order or, with ``sort``, in the order of x (digitised curves
    often come out of order)."""
    data = np.loadtxt(path, delimiter=',', ndmin=2)
    if sort:
        data = data[np.argsort(data[:, 0])]
    return data[:, 0], data[:, 1]


def fluid_inside_body(output_dir, fname, inside, centre, body=0,
                      fluid='fluid', bodies='bodies'):
    """Largest number, over the output files, of fluid particles inside
    rigid body number ``body`` (:func:`count_inside_body`)."""
    worst = 0
    for path in output_files(output_dir, fname):
        arrays, _ = load_output(path)
        worst = max(worst, count_inside_body(arrays[fluid], arrays[bodies],
                                             body, inside, centre))
    return worst


def count_inside_body(fluid, bodies, body, inside, centre):
    """Number of particles of the array ``fluid`` inside rigid body number
    ``body`` of the body array ``bodies``: ``inside(x, y, z)`` tests a point
    in the body's initial placement (centre of mass ``centre``); the fluid
    is moved into that placement with the body's position and rotation
    matrix ``R``. Shrink ``inside`` by half a spacing: fluid particles sit
    that far from a wall. Ghost copies (``tag`` not 0) are not counted."""
    R = bodies.R[9 * body:9 * body + 9].reshape(3, 3)
    real = fluid.tag == 0
    rel = np.c_[fluid.x[real] - bodies.x[body],
                fluid.y[real] - bodies.y[body],
                fluid.z[real] - bodies.z[body]] @ R
    x = rel + np.asarray(centre, float)
    return int(np.count_nonzero(inside(*x.T)))


def impeller_flow(output_dir, fname, blade_radius, bands, fluid='fluid',
                  members='stirrer', body='stirrer_body',
                  disks='disk_bodies'):
    """Series over the output files of a 2D impeller run, turning about z:
    the impeller's rate ``omega``; the fluid's rotation rate inside the
    blades' circle (r < ``blade_radius``), ``fluid_rate_inside``, and the
    angular momentum of all the fluid about the shaft, ``fluid_L``
    (:func:`sph_dem.stirrers.swirl`); the fluid's torque on the blades
    within each band of radius between the edges ``bands`` [m], ``T_fluid_
    <a>-<b>m``, from the forces on the dummy particles
    (:func:`sph_dem.stirrers.torque_by_radius`; the bands should cover the
    blades, so that they sum to the whole torque); and ``nearest_disk_r``,
    the distance of the disk centre nearest the shaft. Ghost copies (``tag``
    not 0) are left out."""
    from .stirrers import swirl, torque_by_radius
    names = ['T_fluid_%g-%gm' % ab for ab in zip(bands[:-1], bands[1:])]
    out = {k: [] for k in ['t', 'omega', 'fluid_rate_inside', 'fluid_L',
                           'nearest_disk_r'] + names}
    for path in output_files(output_dir, fname):
        arrays, solver_data = load_output(path)
        f, s, b, d = (arrays[k] for k in (fluid, members, body, disks))
        f = {k: getattr(f, k)[f.tag == 0] for k in ('m', 'x', 'y', 'u', 'v')}
        s = {k: getattr(s, k)[s.tag == 0] for k in ('x', 'y', 'fx', 'fy')}
        centre = (b.x[0], b.y[0])
        args = [f[k] for k in ('m', 'x', 'y', 'u', 'v')] + [centre]
        out['t'].append(float(solver_data['t']))
        out['omega'].append(float(b.wz[0]))
        out['fluid_rate_inside'].append(swirl(*args,
                                              r_max=blade_radius)[1])
        out['fluid_L'].append(swirl(*args)[0])
        out['nearest_disk_r'].append(float(np.min(np.hypot(
            d.x[d.tag == 0] - centre[0], d.y[d.tag == 0] - centre[1]))))
        for name, T in zip(names, torque_by_radius(
                s['x'], s['y'], s['fx'], s['fy'], centre, bands)):
            out[name].append(float(T))
    return out
