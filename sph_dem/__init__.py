"""sph_dem: particles and rigid bodies in free-surface flow, on PySPH.

Weakly-compressible SPH fluid, Adami ghost-particle walls and bodies, and DEM
contact between solid particles. Equations are grouped by physics:

- :mod:`sph_dem.fluid`: continuity, pressure gradient, viscosities, EOS;
- :mod:`sph_dem.walls`: Adami ghost walls and the no-penetration safeguard;
- :mod:`sph_dem.contact`: Hertz/Mindlin DEM contact of spheres and walls;
- :mod:`sph_dem.rigid_body`: rigid bodies of member particles, and
  :mod:`sph_dem.body_contact` their DEM contact;
- :mod:`sph_dem.coupling`: fluid-body coupling (dummy particles, eq. 40);
- :mod:`sph_dem.integrator`: kick-drift-kick time stepping;
- :mod:`sph_dem.scheme`: the scheme that assembles what a scene needs;
- :mod:`sph_dem.stirrers`, :mod:`sph_dem.mixing`: prescribed stirrer motions
  and mixing metrics;
- :mod:`sph_dem.app`, :mod:`sph_dem.validation`, :mod:`sph_dem.checkpoint`:
  the examples' application base, input guards and watchdog, checkpoints.
"""

__version__ = '0.1.0'
