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


def whole_multiples(lengths, dx):
    """Whether each of ``lengths`` is a whole number (one or more) of
    spacings ``dx``, to rounding."""
    n = np.asarray(lengths, float) / dx
    nint = np.rint(n)
    return bool(np.all(nint >= 1) and
                np.all(np.abs(n - nint) <= 1e-6 * np.maximum(n, 1)))


def _cells(name, lo, hi, dx):
    """Number of cells of size dx along each axis of [lo, hi]."""
    extents = np.asarray(hi, float) - np.asarray(lo, float)
    if not whole_multiples(extents, dx):
        raise ValueError(
            '%s: the extents %s are not whole multiples of dx = %g. Choose '
            'dx so that every side length divided by dx is an integer.'
            % (name, (np.asarray(hi) - np.asarray(lo)).tolist(), dx))
    return np.rint(extents / dx).astype(int)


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


def check_faces(caller, faces, dim):
    """Raise a ValueError naming ``caller`` for a face of ``faces`` that is
    not one of a box in ``dim`` dimensions: '-x', '+x', '-y', ... ."""
    valid = [side + axis for axis in AXES[:dim] for side in '-+']
    if isinstance(faces, str):
        raise ValueError('%s: faces must be a sequence of faces, e.g. '
                         '(%r,), not the string %r.' % (caller, faces, faces))
    for face in faces:
        if face not in valid:
            raise ValueError('%s: %r is not a face of a %dD box; use %s.'
                             % (caller, face, dim, ', '.join(valid)))


def tank_faces(dim, lid=False):
    """The walled faces of a tank, y up: the floor, the x sides, the z sides
    in 3D, and with ``lid`` the top, in that order (the order
    :func:`sph_dem.scheme.box_planes` gives its planes in)."""
    return ('-y', '-x', '+x') + (('-z', '+z') if dim == 3 else ()) + \
        (('+y',) if lid else ())


def box_walls(dx, lo, hi, n_layers, faces):
    """Ghost-wall layers outside the faces of the box [lo, hi].

    ``faces`` names the walled faces, e.g. ``('-x', '+x', '-y')`` for an
    open-top 2D tank or ``('-y', '+y')`` for a channel periodic in x. Corner
    regions between two walled faces are filled, so the kernel support is
    covered there too. Returns a list of coordinate arrays, one per axis.
    """
    lo = np.asarray(lo, float)
    n = _cells('box_walls', lo, hi, dx)
    check_faces('box_walls', faces, len(lo))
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


def ball_volume(radius, dim):
    """The volume of a sphere of ``radius`` (3D), or in 2D the area of a
    disk, a unit-depth volume."""
    return 4.0 / 3.0 * np.pi * radius ** 3 if dim == 3 else \
        np.pi * radius ** 2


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
        raise ValueError('sphere_array: %d coordinate arrays for dim = %d; '
                         'give one array of centres per axis, [x, y] in 2D '
                         'and [x, y, z] in 3D.' % (len(centres), dim))
    n = np.asarray(centres[0]).size
    rad = np.broadcast_to(np.asarray(radius, float), (n,)).copy()
    volume = ball_volume(rad, dim)
    xyz = dict(zip(AXES, [np.asarray(c, float) for c in centres]))
    pa = get_particle_array(name=name, m=material.rho * volume,
                            rho=np.full(n, float(material.rho)), h=rad,
                            **xyz, **props)
    for prop, value in (('rad', rad), ('E', material.E),
                        ('poisson', material.nu)):
        pa.add_property(prop)
        pa.get(prop)[:] = value
    return pa


def lattice_inside(inside, lo, hi, dx):
    """Cell-centred lattice points of the box [lo, hi] (extended outwards to
    whole cells) for which ``inside(*coords)`` is true, as a list of
    coordinate arrays."""
    lo = np.asarray(lo, float)
    n = np.ceil((np.asarray(hi, float) - lo) / dx - 1e-9).astype(int)
    coords = _centres(lo, dx, [(0, k) for k in n])
    keep = inside(*coords)
    return [c[keep] for c in coords]


def lattice_box(dx, centre, size):
    """``(lo, hi)`` of the box of ``size`` about ``centre`` with its faces
    moved to the nearest cell faces of the cell-centred lattice of spacing
    ``dx`` through the origin (by at most half a spacing; the size is
    rounded to whole cells). A body face on a row of fluid particle centres
    would put fluid particles on top of the body's own."""
    n = np.rint(np.asarray(size, float) / dx)
    lo = dx * np.floor((np.asarray(centre, float) - 0.5 * n * dx) / dx +
                       0.5 + 1e-9)
    return lo, lo + n * dx


def box_union(boxes):
    """``inside(x, y[, z])`` of a union of boxes ``[(lo, hi), ...]``."""
    def inside(*coords):
        out = np.zeros(np.shape(coords[0]), dtype=bool)
        for lo, hi in boxes:
            box = np.ones(np.shape(coords[0]), dtype=bool)
            for c, a, b in zip(coords, lo, hi):
                box &= (c > a) & (c < b)
            out |= box
        return out
    return inside


def ball(centre, radius):
    """``inside(x, y[, z])`` of a disk (2D) or a sphere (3D)."""
    centre = np.asarray(centre, dtype=float)

    def inside(*coords):
        return sum((c - a) ** 2 for c, a in zip(coords, centre)) < \
            radius * radius
    return inside


def jittered(points, amplitude, seed):
    """``points`` (n x dim) each moved by its own displacement, drawn
    uniformly inside a ball (2D: a disk) of radius ``amplitude``, from the
    random generator seeded with ``seed``: the same seed gives the same
    points. A flow that amplifies small differences, such as disks stirred
    in a tank, gives one sample of its outcome per run; starts moved by a
    tiny ``amplitude`` give others, and their spread is the run-to-run
    spread of what it measures (docs/stirred_tank.md)."""
    points = np.asarray(points, dtype=float)
    n, dim = points.shape
    rng = np.random.default_rng(seed)
    direction = rng.standard_normal((n, dim))
    direction /= np.linalg.norm(direction, axis=1)[:, None]
    # Uniform in the ball: the radius's distribution grows as r**dim.
    r = amplitude * rng.random(n) ** (1.0 / dim)
    return points + r[:, None] * direction


def union(insides):
    """``inside(x, y[, z])`` of the union of solids, given by theirs."""
    def inside(*coords):
        out = insides[0](*coords)
        for other in insides[1:]:
            out = out | other(*coords)
        return out
    return inside


def solid_body(inside, lo, hi, dx, layers, rho, origin=None):
    """Dummy particles and mass properties of a solid immersed body.

    ``inside(x, y[, z])`` tells whether a point is in the solid; the solid
    lies in the box [lo, hi] and is sampled on the cell-centred lattice of
    spacing ``dx`` anchored at ``origin`` (default ``lo``; use the fluid's
    lattice origin so the body fits the fluid's gaps). The dummy particles
    are the lattice points within ``layers`` spacings of the surface: a
    fluid particle half a spacing outside sees into the body as far as its
    kernel support, ``radius_scale * hdx * dx``, so
    :func:`sph_dem.walls.wall_layers` layers fill that support. Points deeper
    than that never meet fluid and are left out.

    The mass properties are those of the whole lattice fill at density
    ``rho`` (mass per unit depth in 2D), each cell counted with its own
    inertia. Returns ``(coords, MassProperties)``.
    """
    from scipy.spatial import cKDTree

    from .rigid_body import MassProperties
    dim = len(lo)
    origin = np.asarray(lo if origin is None else origin, float)
    pad = (layers + 1) * dx
    start = origin + np.floor((np.asarray(lo) - pad - origin) / dx) * dx
    stop = np.asarray(hi, float) + pad
    everything = lattice_inside(lambda *c: np.ones(c[0].shape, bool),
                                start, stop, dx)
    solid = inside(*everything)
    if not np.any(solid):
        raise ValueError('solid_body: no lattice point of spacing dx = %g '
                         'lies inside the body; use a smaller dx.' % dx)
    pts = np.c_[tuple(everything)]
    depth, _ = cKDTree(pts[~solid]).query(pts[solid])
    coords = [c[solid][depth <= layers * dx + 1e-9 * dx] for c in everything]
    filled = pts[solid]
    m = rho * dx ** dim
    mass = m * len(filled)
    centre = filled.mean(axis=0)
    r = np.zeros((len(filled), 3))
    r[:, :dim] = filled - centre
    inertia = m * (np.sum(r * r) * np.eye(3) - r.T @ r)
    # Each cell's own inertia: dx^2/6 about every axis of a cube; a lamina
    # cell (2D) has dx^2/12 about x and y and dx^2/6 about z.
    own = np.diag([1.0, 1.0, 2.0]) if dim == 2 else 2.0 * np.eye(3)
    inertia += mass * dx ** 2 / 12.0 * own
    full_centre = np.zeros(3)
    full_centre[:dim] = centre
    return coords, MassProperties(mass, tuple(full_centre), inertia)


def round_body(centre, radius, dx, layers, rho, origin=None):
    """Dummy particles and mass properties of a disk (2D) or sphere (3D)
    that is buoyed by the fluid's pressure.

    The fluid sees a body as its lattice fill, the cells of the lattice
    points inside it: a disk of D/dx = 5 held in still water feels a fluid
    force of 1.068 rho_f g pi R^2, and its fill is 1.070 pi R^2 (at
    D/dx = 10, on a lattice half a spacing off the centre, 1.023 against
    1.019; examples/body_in_still_water.py with ``--settle`` beyond
    ``--tf``). With the exact mass rho pi R^2 such a disk of density 1050
    is lighter than the water it displaces, and rose. So the mass
    properties are the fill's (:func:`solid_body`), and the density ratio
    is the one asked for. A sphere's inertia is made isotropic (the mean of
    the fill's three moments), as a contact sphere's is; a fill on a
    lattice shifted in only some axes is not (its moments differ by up to
    20 % at D/dx = 5).

    ``origin`` puts the body on a given lattice (e.g. the fluid's, so that
    fluid and dummy particles start whole spacings apart). Without it the
    lattice goes through the centre or half a spacing off it in each axis,
    mirror-symmetric about the centre either way (the fill's centre of
    mass is the centre), and of these the one whose fill is nearest the
    exact volume is used, so that the body the fluid sees is as near the
    contact sphere of ``radius`` as the lattice allows (a disk's fill is
    7 % larger at D/dx = 5 and 0.7 % smaller at D/dx = 10; a sphere's 8 %
    smaller at D/dx = 5). Returns ``(coords, MassProperties)`` as
    :func:`solid_body`.
    """
    from itertools import product

    from .rigid_body import MassProperties
    centre = np.asarray(centre, float)
    dim = centre.size
    exact = ball_volume(radius, dim)

    def inside(*x):
        # Lattice points on the surface itself are left out, all of them:
        # round-off would otherwise take some and not their mirror images.
        return sum((xi - ci) ** 2 for xi, ci in zip(x, centre)) < \
            radius ** 2 * (1.0 - 1e-9)
    origins = [np.asarray(origin, float)] if origin is not None else [
        centre + (np.array(shift) - 0.5) * dx
        for shift in product((0.0, 0.5), repeat=dim)]
    best = None
    for o in origins:
        coords, mass = solid_body(inside, centre - radius, centre + radius,
                                  dx, layers, rho, origin=o)
        miss = abs(mass.mass / rho - exact)
        if best is None or miss < best[0] - 1e-12 * exact:
            best = (miss, coords, mass)
    coords, mass = best[1:]
    if dim == 3:
        mass = MassProperties(mass.mass, mass.centre, np.trace(
            mass.inertia) / 3.0 * np.eye(3))
    return coords, mass


def disk_mass_properties(centre, radius, rho, dim):
    """Exact mass properties of a solid disk (2D, per unit depth) or sphere
    (3D). For a body whose buoyancy is put into its gravity (a fluid without
    gravity, as in the settling benchmarks) or whose inertia is what is
    compared (water entry); a body buoyed by the fluid's pressure needs the
    mass of its lattice fill instead (:func:`round_body`)."""
    from .rigid_body import MassProperties
    mass = rho * ball_volume(radius, dim)
    if dim == 2:
        inertia = mass * radius ** 2 * np.diag([0.25, 0.25, 0.5])
    else:
        inertia = 0.4 * mass * radius ** 2 * np.eye(3)
    c = np.zeros(3)
    c[:dim] = centre[:dim]
    return MassProperties(mass, tuple(c), inertia)


def round_bodies(name, centres, radii, densities, dx, layers, rho0, hdx):
    """One particle array of the dummy particles of several disks or
    spheres (:func:`round_body`, each on a lattice through its own centre),
    with ``body_id`` numbering them in the order of ``centres``, and the
    list of their :class:`~sph_dem.rigid_body.MassProperties`."""
    dim = len(centres[0])
    coords, ids, masses = [[] for _ in range(dim)], [], []
    for k, (c, r, rho) in enumerate(zip(centres, radii, densities)):
        pts, mass = round_body(c, r, dx, layers, rho)
        for axis in range(dim):
            coords[axis].append(pts[axis])
        ids.append(np.full(pts[0].size, k))
        masses.append(mass)
    members = particle_array(name, [np.concatenate(c) for c in coords], dx,
                             rho0, hdx, body_id=np.concatenate(ids))
    return members, masses


def still_water_tank(dx, width, depth, tank_height, hdx, layers, rho0, c0,
                     g, exclude=None, closed=False):
    """Water at rest in an open tank, y up: a fluid block ``width`` by
    ``depth`` (2D), or ``width = (lx, lz)`` in plan by ``depth`` (3D), with
    the hydrostatic density of the linear equation of state,
    ``rho0 (1 + rho0 g (depth - y) / K)``, and its pressure, and Adami walls
    ``tank_height`` high on the sides and bottom. Fluid points for which
    ``exclude(*coords)`` is true (a body) are left out; ``closed`` puts a
    lid on the tank at ``tank_height`` (a closed channel filled to it).
    Returns ``(fluid, wall)``; the scheme's ``setup_properties`` must still
    be called on them."""
    plan = tuple(np.atleast_1d(width).astype(float))
    dim = len(plan) + 1
    hi = (plan[0], depth) + plan[1:]
    top = (plan[0], tank_height) + plan[1:]
    lo = (0.0,) * dim
    xy = block(dx, lo, hi)
    if exclude is not None:
        wet = ~exclude(*xy)
        xy = [c[wet] for c in xy]
    K = rho0 * c0 * c0
    p = rho0 * g * (depth - xy[1])
    fluid = particle_array('fluid', xy, dx, rho0 * (1.0 + p / K), hdx)
    fluid.add_property('p')
    fluid.p[:] = p
    wall = particle_array('wall', box_walls(dx, lo, top, layers,
                                            tank_faces(dim, closed)),
                          dx, rho0, hdx)
    return fluid, wall


def _neighbour_offsets(dim):
    """The 3^dim - 1 lattice offsets to the axis and diagonal neighbours."""
    offsets = np.array(np.meshgrid(*[[-1, 0, 1]] * dim, indexing='ij')
                       ).reshape(dim, -1).T
    return offsets[np.any(offsets != 0, axis=1)]


def surface_normals(inside, coords, dx):
    """Outward unit normals of the outer layer of a solid's lattice points
    (zero deeper in): the mean direction to the neighbouring lattice points
    (axes and diagonals) that lie outside, ``inside(*c)`` false. Returns an
    (n, 3) array."""
    dim = len(coords)
    pts = np.c_[tuple(coords)]
    normal = np.zeros((len(pts), 3))
    for off in _neighbour_offsets(dim):
        out = ~inside(*(pts + off * dx).T)
        unit = off / np.linalg.norm(off)
        normal[out, :dim] += unit
    size = np.linalg.norm(normal, axis=1)
    outer = size > 1e-12
    normal[outer] /= size[outer, None]
    return normal


def _directions(dim):
    """Unit vectors over the circle (2D: every 5 degrees) or the sphere
    (3D: the 26 lattice directions and 400 spread evenly), the axes and
    diagonals among them."""
    if dim == 2:
        a = np.radians(np.arange(0.0, 360.0, 5.0))
        return np.c_[np.cos(a), np.sin(a)]
    k = np.arange(400) + 0.5
    polar = np.arccos(1.0 - 2.0 * k / 400)
    azimuth = np.pi * (1.0 + 5.0 ** 0.5) * k
    spread = np.c_[np.sin(polar) * np.cos(azimuth),
                   np.sin(polar) * np.sin(azimuth), np.cos(polar)]
    lattice = _neighbour_offsets(3).astype(float)
    lattice /= np.linalg.norm(lattice, axis=1)[:, None]
    return np.r_[lattice, spread]


def add_surface_layer(members, inside, coords, dx):
    """Give a body's member array what the surface safeguard needs
    (:class:`sph_dem.walls.SurfaceRepulsion`): for each member of the outer
    layer (a lattice neighbour, along an axis or a diagonal, is not
    ``inside``), the direction to the nearest point of the body's surface
    (``nx, ny, nz``, its outward normal there) and the distance to it
    (``depth``); zero deeper in. Where two or three faces' points are as
    near (a member at an edge or a corner of a box), their directions are
    ``nx2, ny2, nz2`` and ``nx3, ny3, nz3`` (zero elsewhere). The members
    are at ``coords`` on a lattice of spacing ``dx``.

    The surface is the body's own, ``inside``, not its lattice fill: the
    fill's staircase would put a fluid particle sitting beside a step, on
    its lattice point outside the body, below the plane of the step. The
    nearest point is found by bisection to where ``inside`` turns false,
    along directions every 5 degrees in 2D and 426 over the sphere in 3D,
    the axes and diagonals among them, so that a flat face parallel to an
    axis gets its exact normal and depth.

    ``inside`` is one function for all the members, or a sequence of them,
    one for each body of ``members.body_id``. Bodies less than two spacings
    apart need their own: a search from one body's member must not end
    inside its neighbour.
    """
    pts = np.c_[tuple(coords)]
    normals = np.zeros((3, len(pts), 3))
    depth = np.zeros(len(pts))
    if callable(inside):
        parts = [(inside, np.arange(len(pts)))]
    else:
        body = members.body_id.astype(int)
        parts = [(f, np.flatnonzero(body == b)) for b, f in enumerate(inside)]
    for body_inside, sel in parts:
        normals[:, sel], depth[sel] = _nearest_surface(body_inside, pts[sel],
                                                       dx)
    for k, n in zip(('', '2', '3'), normals):
        for axis, values in zip('xyz', n.T):
            members.add_property('n%s%s' % (axis, k), data=values.copy())
    members.add_property('depth', data=depth)


def body_members(name, coords, dx, rho, hdx, inside):
    """The member particles of one rigid body (``body_id`` 0) at
    ``coords`` (e.g. from :func:`solid_body`): a :func:`particle_array` of
    density ``rho`` (the fluid's, for which the members are ghosts) with the
    surface layer of the body ``inside`` (:func:`add_surface_layer`)."""
    members = particle_array(name, coords, dx, rho, hdx,
                             body_id=np.zeros(coords[0].size, int))
    add_surface_layer(members, inside, coords, dx)
    return members


def _nearest_surface(inside, pts, dx):
    """Normals (3, n, 3) and depths (n) of :func:`add_surface_layer` for
    the lattice points ``pts`` (n, dim) of one solid."""
    dim = pts.shape[1]
    outer = np.linalg.norm(surface_normals(inside, tuple(pts.T), dx),
                           axis=1) > 0.5
    ends = pts[outer]
    directions = _directions(dim)
    # All directions at once, in blocks of members that keep the
    # (directions, members, dim) points near 10^5.
    block = max(1, 100000 // len(directions))
    distance = np.full((len(directions), len(ends)), np.inf)
    for i in range(0, len(ends), block):
        distance[:, i:i + block] = _distance_along(
            inside, ends[i:i + block], directions, dx)
    best = distance.min(axis=0)
    found = np.flatnonzero(np.isfinite(best))
    normals = np.zeros((3, len(pts), 3))
    depth = np.zeros(len(pts))
    index = np.flatnonzero(outer)[found]
    depth[index] = best[found]
    for i, member in zip(found, index):
        # At an edge or a corner the nearest points of two or three faces
        # are as near: keep them all.
        tied = np.flatnonzero(distance[:, i] < best[i] + 1e-6 * dx)[:3]
        normals[:len(tied), member, :dim] = directions[tied]
    return normals, depth


def _distance_along(inside, ends, directions, dx):
    """Distance from each of ``ends`` (n, dim) along each of ``directions``
    to where ``inside`` turns false, by 30 bisections within two spacings:
    (directions, n), infinite where two spacings out is still inside."""
    def inside_at(t):
        return inside(*(ends[None] + t[:, :, None] * directions[:, None]
                        ).reshape(-1, ends.shape[1]).T).reshape(t.shape)
    lo = np.zeros((len(directions), len(ends)))
    hi = np.full(lo.shape, 2.0 * dx)
    reaches = ~inside_at(hi)
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        still = inside_at(mid)
        lo, hi = np.where(still, mid, lo), np.where(still, hi, mid)
    return np.where(reaches, hi, np.inf)


def shrunk(inside, margin, dim):
    """``inside`` of a solid shrunk by about ``margin``: a point counts if
    it and its neighbours ``margin`` away along the axes and diagonals are
    all inside. Takes and returns ``inside(x, y[, z])`` functions."""
    offsets = _neighbour_offsets(dim)

    def test(*coords):
        pts = np.c_[tuple(coords[:dim])]
        ok = inside(*pts.T)
        for off in offsets:
            ok &= inside(*(pts + margin * off / np.linalg.norm(off)).T)
        return ok
    return test
