r"""Kick-drift-kick time integration (paper eqs. 41-44).

One step of size :math:`\Delta t`:

1. half kick:  :math:`\mathbf{v}^{n+1/2} = \mathbf{v}^n + \tfrac{\Delta t}{2}\mathbf{a}^n`
2. continuity with the half-step velocities at :math:`\mathbf{x}^n`:
   :math:`(d\rho/dt)^{n+1/2}` (equation stage 0)
3. drift: :math:`\mathbf{x}^{n+1} = \mathbf{x}^n + \Delta t\,\mathbf{v}^{n+1/2}`,
   :math:`\rho^{n+1} = \rho^n + \Delta t\,(d\rho/dt)^{n+1/2}`
4. forces at the new positions: :math:`\mathbf{a}^{n+1}` (equation stage 1)
5. second half kick:
   :math:`\mathbf{v}^{n+1} = \mathbf{v}^{n+1/2} + \tfrac{\Delta t}{2}\mathbf{a}^{n+1}`

Reusing the density rate of the previous force evaluation in step 3 (a
plain leap-frog) is unstable for WCSPH; evaluating continuity with the
half-step velocities is the arrangement of PySPH's ``GTVFIntegrator``, whose
stage order this follows. The scheme supplies the equations as a
``MultiStageEquations`` of two stages: [continuity, forces].
"""

from pysph.sph.integrator import Integrator
from pysph.sph.integrator_step import IntegratorStep


class KickDriftKickIntegrator(Integrator):
    """Kick-drift-kick integrator over the two equation stages of the scheme.

    Differs from ``GTVFIntegrator`` in two places: the first force stage is
    evaluated before the first step (``initial_acceleration``), and, in a
    periodic domain, the ghost copies are refreshed before continuity so that
    they carry the half-step velocities too.

    A run resumed from a checkpoint sets ``resumed``: its accelerations came
    with the checkpoint, and the first evaluation is skipped
    (:mod:`sph_dem.checkpoint`).
    """

    resumed = False

    def one_timestep(self, t, dt):
        self.stage1()
        self.do_post_stage(0.5 * dt, 1)

        # one_timestep is compiled by PySPH; ``self.integrator`` is this
        # Python object there.
        self.integrator.compute_continuity()

        self.stage2()
        self.update_domain()
        self.do_post_stage(dt, 2)

        self.compute_accelerations(self.integrator.force_stage)

        self.stage3()
        self.do_post_stage(dt, 3)

    @property
    def force_stage(self):
        """Index of the force stage: the last one."""
        return len(self.acceleration_evals) - 1

    def compute_continuity(self):
        """Equation stage 0 at the unchanged positions; a periodic domain
        first refreshes its ghost copies with the half-step velocities. A
        scene without fluid has a single (force) stage and skips this."""
        if len(self.acceleration_evals) == 1:
            return
        if self.nnps.is_periodic:
            self.update_domain()
            self.compute_accelerations(0)
        else:
            self.compute_accelerations(0, update_nnps=False)

    def initial_acceleration(self, t, dt):
        """Evaluate the force stage once, so that the first half kick has
        :math:`\\mathbf{a}^0`. It is given a zero step so that contact
        histories are not advanced by this extra evaluation."""
        if not self.resumed:
            self.acceleration_evals[-1].compute(t, 0.0)


class FluidStep(IntegratorStep):
    """Kick-drift-kick stepper for fluid particles (velocity, position,
    density)."""

    def stage1(self, d_idx, d_u, d_v, d_w, d_au, d_av, d_aw, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] += dtb2 * d_au[d_idx]
        d_v[d_idx] += dtb2 * d_av[d_idx]
        d_w[d_idx] += dtb2 * d_aw[d_idx]

    def stage2(self, d_idx, d_x, d_y, d_z, d_u, d_v, d_w, d_rho, d_arho,
               dt):
        d_x[d_idx] += dt * d_u[d_idx]
        d_y[d_idx] += dt * d_v[d_idx]
        d_z[d_idx] += dt * d_w[d_idx]
        d_rho[d_idx] += dt * d_arho[d_idx]

    def stage3(self, d_idx, d_u, d_v, d_w, d_au, d_av, d_aw, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] += dtb2 * d_au[d_idx]
        d_v[d_idx] += dtb2 * d_av[d_idx]
        d_w[d_idx] += dtb2 * d_aw[d_idx]


class SphereStep(IntegratorStep):
    r"""Kick-drift-kick stepper for DEM spheres (disks in 2D):
    :math:`\mathbf{v} \mathrel{+}= \tfrac{\Delta t}{2}\mathbf{F}/m`,
    :math:`\boldsymbol{\omega} \mathrel{+}= \tfrac{\Delta t}{2}
    \mathbf{T}/I` (isotropic inertia, ``I_inv = 1/I``), drift of the centre.
    A sphere needs no orientation for its contacts.

    After the drift it predicts the end-of-step velocities
    :math:`\mathbf{v}^{n+1} \approx \mathbf{v}^{n+1/2} +
    \tfrac{\Delta t}{2}\mathbf{F}^n/m` (and likewise the spin) in ``up, vp,
    wp, wxp, wyp, wzp``, which the damping and tangential laws use."""

    def stage1(self, d_idx, d_u, d_v, d_w, d_fx, d_fy, d_fz, d_m, d_wx,
               d_wy, d_wz, d_tx, d_ty, d_tz, d_I_inv, dt):
        dtb2m = 0.5 * dt / d_m[d_idx]
        dtb2i = 0.5 * dt * d_I_inv[d_idx]
        d_u[d_idx] += dtb2m * d_fx[d_idx]
        d_v[d_idx] += dtb2m * d_fy[d_idx]
        d_w[d_idx] += dtb2m * d_fz[d_idx]
        d_wx[d_idx] += dtb2i * d_tx[d_idx]
        d_wy[d_idx] += dtb2i * d_ty[d_idx]
        d_wz[d_idx] += dtb2i * d_tz[d_idx]

    def stage2(self, d_idx, d_x, d_y, d_z, d_u, d_v, d_w, d_fx, d_fy, d_fz,
               d_m, d_wx, d_wy, d_wz, d_tx, d_ty, d_tz, d_I_inv, d_up, d_vp,
               d_wp, d_wxp, d_wyp, d_wzp, dt):
        d_x[d_idx] += dt * d_u[d_idx]
        d_y[d_idx] += dt * d_v[d_idx]
        d_z[d_idx] += dt * d_w[d_idx]
        dtb2m = 0.5 * dt / d_m[d_idx]
        dtb2i = 0.5 * dt * d_I_inv[d_idx]
        d_up[d_idx] = d_u[d_idx] + dtb2m * d_fx[d_idx]
        d_vp[d_idx] = d_v[d_idx] + dtb2m * d_fy[d_idx]
        d_wp[d_idx] = d_w[d_idx] + dtb2m * d_fz[d_idx]
        d_wxp[d_idx] = d_wx[d_idx] + dtb2i * d_tx[d_idx]
        d_wyp[d_idx] = d_wy[d_idx] + dtb2i * d_ty[d_idx]
        d_wzp[d_idx] = d_wz[d_idx] + dtb2i * d_tz[d_idx]

    def stage3(self, d_idx, d_u, d_v, d_w, d_fx, d_fy, d_fz, d_m, d_wx,
               d_wy, d_wz, d_tx, d_ty, d_tz, d_I_inv, dt):
        dtb2m = 0.5 * dt / d_m[d_idx]
        dtb2i = 0.5 * dt * d_I_inv[d_idx]
        d_u[d_idx] += dtb2m * d_fx[d_idx]
        d_v[d_idx] += dtb2m * d_fy[d_idx]
        d_w[d_idx] += dtb2m * d_fz[d_idx]
        d_wx[d_idx] += dtb2i * d_tx[d_idx]
        d_wy[d_idx] += dtb2i * d_ty[d_idx]
        d_wz[d_idx] += dtb2i * d_tz[d_idx]


class RigidBodyKDKIntegrator(KickDriftKickIntegrator):
    """Kick-drift-kick with rigid bodies (:class:`sph_dem.rigid_body.
    RigidBodies`) stepped alongside the particles: half kick of the bodies
    with the last force and torque, drift (which places their members
    before the neighbour update), force evaluation and sum of the members'
    forces, second half kick. ``bodies`` is the scheme's list, filled when
    the particles are made."""

    def __init__(self, bodies=None, **steppers):
        super().__init__(**steppers)
        self.bodies = bodies if bodies is not None else []

    def one_timestep(self, t, dt):
        self.stage1()
        self.integrator.kick_bodies(0.5 * dt, t + 0.5 * dt)
        self.do_post_stage(0.5 * dt, 1)

        self.integrator.compute_continuity()

        self.stage2()
        self.integrator.drift_bodies(dt)
        self.update_domain()
        self.do_post_stage(dt, 2)

        self.compute_accelerations(self.integrator.force_stage)
        self.integrator.sum_body_forces(t + dt)

        self.stage3()
        self.integrator.kick_bodies(0.5 * dt, t + dt)
        self.do_post_stage(dt, 3)

    def kick_bodies(self, dt, t):
        """Half kick to time ``t`` (bodies with prescribed motion take its
        velocity at ``t``)."""
        for bodies in self.bodies:
            bodies.kick(dt, t)

    def drift_bodies(self, dt):
        for bodies in self.bodies:
            bodies.drift(dt)

    def sum_body_forces(self, t):
        for bodies in self.bodies:
            bodies.sum_forces(t)

    def initial_acceleration(self, t, dt):
        super().initial_acceleration(t, dt)
        if not self.resumed:
            self.sum_body_forces(t)


class MemberStep(IntegratorStep):
    """Rigid-body members are placed by their bodies
    (:class:`RigidBodyKDKIntegrator`), so their stages do nothing; the
    stepper gives a scene made only of rigid bodies the stages that PySPH's
    compiled integrator needs."""

    def stage1(self, d_idx):
        pass

    def stage2(self, d_idx):
        pass

    def stage3(self, d_idx):
        pass
