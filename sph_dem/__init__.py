"""sph_dem: particles and rigid bodies in free-surface flow, on PySPH.

Weakly-compressible SPH fluid, Adami ghost-particle walls and bodies, and DEM
contact between solid particles. Equations are grouped by physics:

- :mod:`sph_dem.fluid`: continuity, pressure gradient, viscosities, EOS;
- :mod:`sph_dem.walls`: Adami ghost walls;
- :mod:`sph_dem.integrator`: kick-drift-kick time stepping;
- :mod:`sph_dem.scheme`: the scheme that assembles what a scene needs.
"""

__version__ = '0.1.0'
