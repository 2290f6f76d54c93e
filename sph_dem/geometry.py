"""Particle geometry on a Cartesian lattice, in 2D and 3D through ``dim``.

Particles sit at cell centres: a block from ``lo`` to ``hi`` with spacing
``dx`` has its first particle at ``lo + dx/2``, so a fluid block and the wall
layers around it tile space without gaps and the no-slip plane lies exactly on
``lo`` and ``hi``. (``pysph.tools.geometry.get_2d_tank`` is 2D only and puts
its innermost layer on the box edge; these helpers follow the cell-centre
convention in any dimension.)
"""

import numpy as np
from pysph.base.utils import get_particle_array

AXES = 'xyz'


def _cells(name, lo, hi, dx):
    """Number of cells of size dx along each axis of [lo, hi]."""
    n = (np.asarray(hi, float) - np.asarray(lo, float)) / dx
    nint = np.rint(n).astype(int)
    if np.any(nint < 1) or np.any(np.abs(n - nint) > 1e-6 * np.maximum(n, 1)):
        raise ValueError(
            '%s: the extents %s are not whole multiples of dx = %g. Choose '
            'dx so that every side length divided by dx is an integer.'
            % (name, (np.asarray(hi) - np.asarray(lo)).tolist(), dx))
    return nint


def _centres(lo, dx, index_ranges):
    grids = np.meshgrid(*[np.arange(a, b) for a, b in index_ranges],
                        indexing='ij')
    return [lo[k] + (g.ravel() + 0.5) * dx for k, g in enumerate(grids)]


def block(dx, lo, hi):
    """Cell-centred particles filling the box [lo, hi] (len(lo) = dim).

    Returns a list of coordinate arrays, one per axis.
    """
    n = _cells('block', lo, hi, dx)
    return _centres(np.asarray(lo, float), dx, [(0, k) for k in n])


def box_walls(dx, lo, hi, n_layers, faces):
    """Ghost-wall layers outside the faces of the box [lo, hi].

    ``faces`` names the walled faces, e.g. ``('-x', '+x', '-y')`` for an
    open-top 2D tank or ``('-y', '+y')`` for a channel periodic in x. Corner
    regions between two walled faces are filled, so the kernel support is
    covered there too. Returns a list of coordinate arrays, one per axis.
    """
    lo = np.asarray(lo, float)
    n = _cells('box_walls', lo, hi, dx)
    for face in faces:
        if face[0] not in '+-' or face[1:] not in AXES[:len(lo)]:
            raise ValueError('box_walls: unknown face %r; use e.g. "-x", '
                             '"+y".' % (face,))
    ranges = []
    for k, axis in enumerate(AXES[:len(lo)]):
        start = -n_layers if '-' + axis in faces else 0
        stop = n[k] + n_layers if '+' + axis in faces else n[k]
        ranges.append((start, stop))
    grids = np.meshgrid(*[np.arange(a, b) for a, b in ranges], indexing='ij')
    idx = [g.ravel() for g in grids]
    outside = np.zeros(idx[0].size, dtype=bool)
    for k in range(len(lo)):
        outside |= (idx[k] < 0) | (idx[k] >= n[k])
    return [lo[k] + (idx[k][outside] + 0.5) * dx for k in range(len(lo))]


def particle_array(name, coords, dx, rho, hdx, **props):
    """A PySPH particle array of equal-volume particles.

    ``coords`` is the list returned by :func:`block` or :func:`box_walls`;
    the particle volume is ``dx**dim`` and the mass ``rho * dx**dim`` (``rho``
    may be an array). Extra properties are passed through.
    """
    dim = len(coords)
    xyz = dict(zip(AXES, coords))
    rho = np.broadcast_to(np.asarray(rho, float), coords[0].shape).copy()
    return get_particle_array(
        name=name, m=rho * dx ** dim, rho=rho, h=hdx * dx, **xyz, **props
    )


def sphere_array(name, centres, radius, material, dim, **props):
    """DEM spheres (disks of unit depth in 2D) of one material.

    (Every property given to PySPH's ``get_particle_array`` must be a full
    array: a scalar becomes a one-element array and corrupts memory.)

    ``centres`` is a list of coordinate arrays (one per axis, ``dim`` of
    them); ``radius`` a number or an array. Mass is ``rho`` times the volume
    (4/3 pi R^3) or, in 2D, the area (pi R^2); the scheme's
    ``setup_properties`` sets the moment of inertia from it.
    """
    if len(centres) != dim:
        raise ValueError('sphere_array: %d coordinate arrays for dim = %d'
                         % (len(centres), dim))
    n = np.asarray(centres[0]).size
    rad = np.broadcast_to(np.asarray(radius, float), (n,)).copy()
    volume = 4.0 / 3.0 * np.pi * rad ** 3 if dim == 3 else np.pi * rad ** 2
    xyz = dict(zip(AXES, [np.asarray(c, float) for c in centres]))
    pa = get_particle_array(name=name, m=material.rho * volume,
                            rho=np.full(n, float(material.rho)), h=rad,
                            **xyz, **props)
    for prop, value in (('rad', rad), ('E', material.E),
                        ('poisson', material.nu)):
        pa.add_property(prop)
        pa.get(prop)[:] = value
    return pa
