"""The model: which sweeps a scene needs, in which order, with which constants.

``Model.evaluate`` computes the rates of change of the current state; ``Model.step`` advances
one time step with the two-stage integrator. Both read top to bottom as the algorithm:

    neighbour list -> [component work on the new list: the sediment's summation density]
    -> equation of state -> walls
    -> geometry sweep (M_i, grad v; [the concentration of Eq. 3])
    -> [component work after geometry]
    -> viscosity (molecular, then each component: eddy viscosity, granular blend)
    -> [the wall and bed functions' viscosities; the held bed's normals, ``bed_interface``]
    -> force sweep (continuity, momentum, XSPH; [the rates of k and epsilon, Eq. 2])
    -> [component work after the forces, e.g. freezing]

A model holds only what its scene needs: optional physics are *components* (objects with the
hooks below) built from the scene by ``build_components``; a scene that declares no turbulence
has no turbulence component and runs no k-epsilon work at all.

Component hooks (all optional): ``initialise(model, s)``, ``after_neighbours(model, s)``,
``after_geometry(model, s)``,
``viscosity(model, s)``, ``after_forces(model, s)``, ``save_step_start(model, s)``,
``advance(model, s, fraction_dt)``, ``end_of_step(model, s)`` (add or remove particles),
``log_fields(model, s) -> dict``.

A component whose pair sums visit the same neighbours as a sweep of the model rides in that
sweep's loop instead of a sweep of its own: it has ``geometry_terms(model, s)`` or
``force_terms(model, s)``, returning the extra argument of ``correction.geometry_sweep`` or
``forces.force_sweep``.
"""
import math

import numpy as np

from . import (bed_interface, eos, forces, integrator, rheology, shifting, timestep,
               wall_function, walls)
from .correction import MIN_DETERMINANT, NO_CORRECTION, geometry_sweep
from .neighbours import (SEARCH_RADIUS_IN_H, SKIN_IN_H, NeighbourOverflow, allocate_bins,
                         allocate_neighbour_table,
                         build_neighbour_list, cell_sort_order, max_displacement,
                         max_neighbours_for, runs_per_thread)
from .open_boundaries import InflowBuffer, OutflowBuffer
from .state import KIND_FLUID, KIND_WALL, PHASE_SEDIMENT, PHASE_WATER, ParticleState
from .turbulence import KEpsilonTurbulence


DT_MEMORY_STEPS = 1000          # steps over which the running mean of dt adapts
WALL_PENETRATION_IN_DX = 0.5    # a fluid particle this near a wall particle is inside the wall


class UnstableRun(RuntimeError):
    """The state left the physically admissible range (NaN, runaway density, escape)."""


class CellGrid:
    """Cells at least 2h wide covering the scene domain (periodic in x if the scene is)."""

    def __init__(self, domain: dict, radius: float, period_x: float):
        self.x_min = float(domain["x_min"])
        self.z_min = float(domain["z_min"])
        self.x_max = float(domain["x_max"])
        self.z_max = float(domain["z_max"])
        self.ncx = max(1, int(math.floor((self.x_max - self.x_min) / radius)))
        self.ncz = max(1, int(math.floor((self.z_max - self.z_min) / radius)))
        self.cell_dx = (self.x_max - self.x_min) / self.ncx
        self.cell_dz = (self.z_max - self.z_min) / self.ncz
        self.period_x = period_x
        if period_x > 0.0 and self.ncx < 3:
            raise ValueError(f"a domain periodic in x needs at least 3 cells of {radius} m, "
                             f"has {self.ncx}: a cell would be scanned twice across the seam")

    def args(self):
        return self.x_min, self.z_min, self.cell_dx, self.cell_dz, self.ncx, self.ncz


def build_components(scene) -> list:
    """The optional physics a scene asks for, in the order their hooks run."""
    components = []
    turbulence = scene.config.get("turbulence")
    if turbulence:
        # first: its viscosity hook sets nu = nu_ref + nu_t, which the granular blend reads
        sediment = scene.sediment
        components.append(KEpsilonTurbulence(
            turbulence, scene.dx, scene.initial_water_depth or scene.h,
            sediment["concentration_thresholds"] if sediment else None))
    if any(m["phase"] == "sediment" for m in scene.config["materials"].values()):
        # after turbulence: the Eq. 6 blend takes the nu it finds as the eddy viscosity
        from .granular import GranularPhase
        components.append(GranularPhase(scene))
        if scene.sediment["skip_resting"]:      # the scene checks it comes with freezing
            from .resting_sediment import RestingSediment
            components.append(RestingSediment())
    for spec in scene.config.get("inflow", []):
        components.append(InflowBuffer(spec, scene))
    for spec in scene.config.get("outflow", []):
        components.append(OutflowBuffer(spec, scene))
    return components


class Model:
    """Weakly compressible SPH of the paper (Eq. 1) for one scene."""

    def __init__(self, scene, capacity: int, components=None):
        self.h = scene.h
        self.sound_speed = scene.sound_speed
        self.gravity = scene.gravity
        self.numerics = dict(scene.numerics)
        self.period_x = scene.period_x
        self.skin = SKIN_IN_H * self.h
        self.search_radius = SEARCH_RADIUS_IN_H * self.h
        self.grid = CellGrid(scene.domain, self.search_radius, self.period_x)
        width = max_neighbours_for(scene.config["resolution"]["h_over_dx"] * self.search_radius
                                   / (2.0 * self.h))
        self.neighbours, self.count, self.moving_count = allocate_neighbour_table(capacity, width)
        self.bins = allocate_bins(capacity, self.grid.ncx, self.grid.ncz)
        self.x_at_build = np.zeros(capacity)
        self.z_at_build = np.zeros(capacity)
        self.layout_at_build = -1
        self.wall_blocks = None            # the wall particles near moving ones, at each rebuild
        self.wall_sweep_arguments = None
        self.moving_ids = None             # the non-wall particles, at each rebuild
        self.moving_parts = None           # ... in one run per thread of equal pair work
        self.geometry_ids = None           # ... and the wall particles near them
        self.builds = 0
        self.evaluations = 0    # of the rates (two per step; about one with lagged_predictor)
        self.volume = np.zeros(capacity)
        self.p_over_rho2 = np.zeros(capacity)
        self.density_excess = np.zeros(capacity)
        self.fluid_flag = np.zeros(capacity)
        # the rough-wall function (``wall_function``): what it adds to a wall pair's viscosity
        self.wall_roughness = self.numerics["wall_roughness"]     # k_s [m], 0 = off
        self.wall_extra_nu = np.zeros(capacity)
        self.bed_roughness = self.numerics["bed_roughness"]       # k_s [m], 0 = off
        self.bed_nu = np.zeros(capacity)
        self.bed_friction_velocity2 = np.zeros(capacity)    # u*^2 of the bed's log law [m^2/s^2]
        self.log_law_shear = np.zeros(capacity)    # u*/(kappa y) of both [1/s], 0 elsewhere
        if self.wall_roughness > 0.0 or self.bed_roughness > 0.0:
            self.wall_share = wall_function.pair_term_share(scene.dx, self.h)
        # the held bed a boundary of the water's continuity (``bed_interface``): the held
        # particles' normals, only in a scene with sediment
        self.bed_normals = None
        if self.numerics["bed_continuity"] == "normal" and scene.sediment is not None:
            self.bed_normals = (np.zeros(capacity), np.zeros(capacity))
        # bed_normal_from: bed sums the freezing rule's whole bed (c > c_bed), so that a
        # particle the rule releases leaves no hole in its neighbours' normals
        self.bed_members = None
        if self.bed_normals is not None and self.numerics["bed_normal_from"] == "bed":
            self.bed_member_threshold = rheology.bed_concentration_threshold(scene.sediment)
            self.bed_members = np.zeros(capacity, dtype=np.int8)
        self.slip_sign = -1.0 if self.numerics["wall_slip"] == "no_slip" else 1.0
        self.diffusion_coef = self.numerics["density_diffusion"] * self.h * self.sound_speed
        self.interface_weights = forces.INTERFACE_WEIGHTS[self.numerics["density_diffusion_interface"]]
        self.colagrossi_weight = float(self.numerics["pressure_term"] == "colagrossi_landrini")
        self.harmonic_weight = float(self.numerics["interface_viscosity"] == "harmonic")
        self.volume_continuity = float(self.numerics["continuity"] == "volume")
        self.stress_divergence = self.numerics["viscous_operator"] == "stress_divergence"
        self.contact_radius = forces.CONTACT_RADIUS_IN_DX * scene.dx
        self.contact_coef = self.numerics["wall_repulsion"] * self.sound_speed ** 2
        self.pair_contact_radius = forces.PAIR_CONTACT_RADIUS_IN_DX * scene.dx
        self.pair_contact_coef = self.numerics["pair_contact"] * self.sound_speed ** 2 / scene.dx
        self.walls_only_push = self.numerics["wall_pressure"] in ("push_only", "local")
        self.local_wall = 1.0 if self.numerics["wall_pressure"] == "local" else 0.0
        self.lagged_predictor = self.numerics["integrator"] == "lagged_predictor"
        self.shifting_coefficient = self.numerics["particle_shifting"]
        if self.shifting_coefficient > 0.0:      # a scene without shifting holds none of it
            self.shifting_work = np.zeros((4, capacity))
            self.surface_flags = np.zeros(capacity, dtype=np.int8)
        lean = self.numerics["method"] == "lean"
        renormalize = self.numerics["renormalization"] and not lean
        self.min_determinant = MIN_DETERMINANT if renormalize else NO_CORRECTION
        self.components = build_components(scene) if components is None else components
        # the geometry sweep gives M_i and grad v; without renormalization only a component
        # (turbulence production, granular strain rate) or the stress operator needs it
        self.needs_geometry = (renormalize or self.stress_divergence
                               or any(getattr(c, "needs_velocity_gradient", False)
                                      for c in self.components))
        # the Taylor correction of a shift needs the velocity gradient of the geometry sweep
        self.shift_velocity = (self.numerics["shifting_velocity"] == "taylor"
                               and self.needs_geometry)
        self.geometry_terms = self._single_hook("geometry_terms")
        self.force_terms = self._single_hook("force_terms")
        self.resting_mask = self._single_hook("resting_mask")
        self.steps_done = 0
        self.last_dt = 0.0       # [s], read by end-of-step hooks (the tailgate's clock)
        self.running_dt = 0.0    # [s], running mean of dt over about DT_MEMORY_STEPS steps
        self.dx = scene.dx
        self.escaped = 0         # particles that left through the open top or an open end
        self.escaped_mass = 0.0  # [kg/m]

    def initialise(self, s: ParticleState) -> None:
        """Set the wall normals (numerics.wall_contact = normal) and component variables
        (k, eps, ...) of the initial state."""
        if self.numerics["wall_contact"] == "normal":
            self.rebuild_neighbours(s)
            walls.wall_normals(np.flatnonzero(s.kind[:s.n] == KIND_WALL).astype(np.uint32),
                               s.x, s.z, self.neighbours, self.count, self.moving_count,
                               self.h, self.period_x, s.wall_nx, s.wall_nz)
        for hook in self._hooks("initialise"):
            hook(self, s)

    def _single_hook(self, name):
        """The one component hook of this name (the extra argument of a sweep, the resting
        particles), or None."""
        hooks = self._hooks(name)
        if len(hooks) > 1:
            raise ValueError(f"two components give {name}")
        return hooks[0] if hooks else None

    def _hooks(self, name):
        """The components' bound hooks of one name, in component order (found once per name:
        looked up at each of the ~10 hook calls of a step, they cost 50 us at 2.5k particles)."""
        found = self.__dict__.setdefault("_hook_cache", {})
        if name not in found:
            found[name] = [getattr(c, name) for c in self.components if hasattr(c, name)]
        return found[name]

    # -- one evaluation of the rates ---------------------------------------------------------
    def find_neighbours(self, s: ParticleState) -> None:
        """Rebuild the Verlet list if particles moved more than skin/2 or were renumbered."""
        n = s.n
        if (s.layout == self.layout_at_build
                and max_displacement(n, s.x, s.z, self.x_at_build, self.z_at_build)
                < 0.5 * self.skin):
            return
        self.rebuild_neighbours(s)

    def rebuild_neighbours(self, s: ParticleState) -> None:
        """The Verlet list of the current positions and the sweep lists that follow from it
        (``update_sweep_lists``)."""
        n = s.n
        largest = build_neighbour_list(s.x, s.z, s.kind, KIND_WALL, n, *self.grid.args(),
                                       self.search_radius, self.period_x, self.neighbours,
                                       self.count, self.moving_count, self.bins)
        self.x_at_build[:n] = s.x[:n]
        self.z_at_build[:n] = s.z[:n]
        self.layout_at_build = s.layout
        self.update_sweep_lists(s)
        self.builds += 1
        if largest > self.neighbours.shape[1]:
            raise NeighbourOverflow(
                f"a particle has {largest} neighbours, the table holds "
                f"{self.neighbours.shape[1]}: the flow is compressed far beyond weak compressibility")

    def update_sweep_lists(self, s: ParticleState) -> None:
        """The index lists of the current neighbour list: the targets of the force sweep
        (the moving particles: non-wall, less any that a component lets rest,
        ``resting_sediment``), of the geometry sweep (those and the wall particles near
        them), the blocks of the wall sweep, and the wall particles with no non-wall
        neighbour, set quiet (``walls.quiet_walls``)."""
        n = s.n
        wall = s.kind[:n] == KIND_WALL
        near_fluid = self.moving_count[:n] > 0
        walls_near_fluid = np.flatnonzero(wall & near_fluid)
        active = ~wall
        walls_in_geometry = walls_near_fluid
        if self.resting_mask is not None:
            resting, wall_needed = self.resting_mask(self, s, walls_near_fluid)
            active &= ~resting
            walls_in_geometry = walls_near_fluid[wall_needed]
        in_geometry = active.copy()
        in_geometry[walls_in_geometry] = True
        # unsigned: an index read from a signed array gets numba's negative-index wraparound
        # at every use (1 thread: 0.96x of the loop over 0..n-1 with int64, 0.99-1.00x with uint32)
        self.moving_ids = np.flatnonzero(active).astype(np.uint32)
        self.moving_parts = runs_per_thread(self.count[self.moving_ids])
        self.geometry_ids = np.flatnonzero(in_geometry).astype(np.uint32)
        self.wall_blocks = walls.wall_blocks(walls_near_fluid, self.neighbours,
                                             self.moving_count)
        # built once per rebuild: assembled at each call, the 23 arguments cost 6 us, 12 % of
        # the sweep on the sill at dx = 2 mm
        self.wall_sweep_arguments = self.wall_blocks + (
            s.x, s.z, s.u, s.w, s.rho, s.p, s.rho_ref, self.h, self.period_x, *self.gravity,
            self.sound_speed, self.slip_sign, self.walls_only_push, s.u_grad, s.w_grad,
            s.u_mirror, s.w_mirror)
        walls.quiet_walls(np.flatnonzero(wall & ~near_fluid), s.p, s.rho, s.rho_ref,
                          s.u_grad, s.w_grad, s.u_mirror, s.w_mirror)

    def activate(self, ids: np.ndarray, wall_ids: np.ndarray) -> None:
        """Make the particles ``ids`` (uint32, resting until now) targets of the force and
        geometry sweeps again, and the wall particles ``wall_ids`` (uint32, near them and
        not yet in it) targets of the geometry sweep, until the next ``update_sweep_lists``."""
        self.moving_ids = np.concatenate((self.moving_ids, ids))
        self.moving_parts = runs_per_thread(self.count[self.moving_ids])
        self.geometry_ids = np.concatenate((self.geometry_ids, ids, wall_ids))

    def evaluate(self, s: ParticleState) -> None:
        """Rates of change a, D rho/Dt and the XSPH velocity of the current state."""
        self.evaluations += 1
        self.find_neighbours(s)
        for hook in self._hooks("after_neighbours"):
            hook(self, s)
        self.sweep_walls(s)
        self.sweep_geometry(s)
        for hook in self._hooks("after_geometry"):
            hook(self, s)
        s.nu[:s.n] = s.nu_ref[:s.n]
        for hook in self._hooks("viscosity"):
            hook(self, s)
        self.sweep_forces(s)
        for hook in self._hooks("after_forces"):
            hook(self, s)
        if self.lagged_predictor:
            np.equal(s.kind[:s.n], KIND_FLUID, out=s.fluid_at_rates[:s.n], casting="unsafe")

    def predictor_rates(self, s: ParticleState) -> None:
        """The rates of stage 1. Two-stage: evaluated at the step's start. Lagged predictor:
        the last step's corrector rates, which are state arrays and so follow the particles
        through a sort, an append or a removal (a particle that left the flow into the
        outflow buffer is moved by the buffer, not by them); a particle that entered the flow
        since that evaluation (an inflow particle released at the end of the last step) has
        none of its own and keeps its buffer's motion for the half step
        (``integrator.hold_entrants``); stage 2 evaluates it with the rest. The first step
        evaluates them."""
        if not self.lagged_predictor or self.evaluations == 0:
            self.evaluate(s)
        else:
            integrator.hold_entrants(s.n, s.kind, KIND_FLUID, s.fluid_at_rates, s.ax, s.az,
                                     s.drho, s.xsph_u, s.xsph_w, s.dk, s.deps, s.wall_y)

    def sweep_walls(self, s: ParticleState) -> None:
        """Pressure (Eq. 1) of the moving particles, Adami wall pressures and ghost
        velocities, and the per-particle inputs of the pair sweeps."""
        n = s.n
        eos.pressure_from_density(n, s.rho, s.rho_ref, s.kind, KIND_WALL, self.sound_speed, s.p)
        walls.wall_sweep(*self.wall_sweep_arguments)
        forces.pair_inputs(n, s.mass, s.rho, s.p, s.rho_ref, s.kind, KIND_WALL, self.volume,
                           self.p_over_rho2, self.density_excess, self.fluid_flag)

    def sweep_geometry(self, s: ParticleState, with_terms: bool = True) -> None:
        """Renormalization matrices and the corrected velocity gradient, if anything needs them,
        and the components' geometry terms (``with_terms`` False leaves them out: the cost
        table times the sweep both ways)."""
        if self.needs_geometry:
            terms = self.geometry_terms(self, s) if with_terms and self.geometry_terms else None
            geometry_sweep(self.geometry_ids, s.x, s.z, self.volume, s.u, s.w, s.u_grad, s.w_grad,
                           self.fluid_flag, self.neighbours, self.count, self.moving_count,
                           self.h, self.period_x, self.min_determinant,
                           s.m11, s.m12, s.m21, s.m22, s.dudx, s.dudz, s.dwdx, s.dwdz, terms)

    def sweep_forces(self, s: ParticleState, with_terms: bool = True) -> None:
        """Continuity, momentum and XSPH (``forces.force_sweep``) with the current nu, and the
        components' force terms (``with_terms`` as in ``sweep_geometry``)."""
        n = s.n
        terms = self.force_terms(self, s) if with_terms and self.force_terms else None
        if self.wall_roughness > 0.0:
            wall_function.wall_function_viscosity(
                self.moving_ids, s.x, s.z, s.u, s.w, s.nu, s.phase, PHASE_WATER,
                self.neighbours, self.count, self.moving_count, self.period_x, self.h,
                self.dx, s.wall_nx, s.wall_nz, self.wall_roughness, self.wall_share,
                self.wall_extra_nu, self.log_law_shear)
        if self.bed_roughness > 0.0:
            if self.wall_roughness == 0.0:
                self.log_law_shear[:] = 0.0
            wall_function.bed_function_viscosity(
                self.moving_ids, s.x, s.z, s.u, s.w, s.rho_ref, s.phase, PHASE_WATER,
                self.neighbours, self.moving_count, self.period_x, self.h, self.dx,
                self.bed_roughness, self.wall_share, self.bed_nu, self.log_law_shear,
                self.bed_friction_velocity2)
        if self.bed_normals is not None:
            members = s.frozen
            if self.bed_members is not None:
                members = self.bed_members
                bed_interface.bed_members(n, s.frozen, s.kind, KIND_FLUID, s.phase,
                                          PHASE_SEDIMENT, s.conc, self.bed_member_threshold,
                                          members)
            bed_interface.bed_normals(n, self.moving_ids, s.x, s.z, s.phase, s.frozen,
                                      PHASE_WATER, self.neighbours, self.moving_count,
                                      self.count, self.h, self.period_x, *self.bed_normals,
                                      members)
        forces.force_sweep(self.moving_ids, self.moving_parts, s.x, s.z, s.u, s.w, s.u_grad,
                           s.w_grad, s.u_mirror, s.w_mirror, s.rho, s.p, s.mass, self.volume,
                           self.p_over_rho2, self.density_excess, s.rho_ref, s.nu,
                           self.neighbours, self.count, self.moving_count, self.h, self.period_x,
                           s.m11, s.m12, s.m21, s.m22, 0.0 if self.stress_divergence else 1.0,
                           self.walls_only_push, self.local_wall, *self.gravity,
                           self.sound_speed, self.diffusion_coef,
                           (s.phase, *self.interface_weights, self.colagrossi_weight,
                            self.harmonic_weight, self.volume_continuity),
                           self.numerics["artificial_viscosity"], self.numerics["xsph"],
                           self.contact_radius, self.contact_coef, self.pair_contact_radius,
                           self.pair_contact_coef, s.wall_nx, s.wall_nz,
                           self.wall_extra_nu, self.bed_nu, float(self.bed_roughness > 0.0),
                           s.ax, s.az, s.drho, s.xsph_u, s.xsph_w, terms,
                           self.bed_normals)
        if self.stress_divergence:
            forces.newtonian_stress(n, s.nu, s.dudx, s.dudz, s.dwdx, s.dwdz, s.txx, s.txz, s.tzz)
            forces.stress_divergence_sweep(n, s.x, s.z, self.volume, self.fluid_flag,
                                           self.neighbours, self.count, self.h, self.period_x,
                                           s.m11, s.m12, s.m21, s.m22, s.txx, s.txz, s.tzz,
                                           s.ax, s.az)

    # -- one time step -------------------------------------------------------------------------
    def step(self, s: ParticleState):
        """Advance one two-stage step. Returns (dt [s], limiting constraint)."""
        if self.steps_done % self.numerics["sort_every"] == 0:
            s.permute(cell_sort_order(s.x, s.z, s.n, *self.grid.args(), self.bins))
        n = s.n
        integrator.save_step_start(n, s.x, s.z, s.u, s.w, s.rho,
                                   s.x_old, s.z_old, s.u_old, s.w_old, s.rho_old)
        for hook in self._hooks("save_step_start"):
            hook(self, s)
        self.predictor_rates(s)
        maxima = timestep.rate_maxima(n, s.u, s.w, s.ax, s.az, s.nu, s.kind, KIND_FLUID)
        dt, limit = timestep.stable_time_step(self.h, self.sound_speed,
                                              self.numerics["courant"], *maxima)
        self._check_time_step(s, dt, limit, timestep.acoustic_time_step(
            self.h, self.sound_speed, self.numerics["courant"], maxima[0]))
        self._advance(s, 0.5 * dt)
        self.evaluate(s)
        self._advance(s, dt)
        if self.shifting_coefficient > 0.0:
            self.shift_particles(s, dt, maxima[0])
        self.last_dt = dt
        for hook in self._hooks("end_of_step"):
            hook(self, s)
        self.remove_escaped(s)
        self.steps_done += 1
        return dt, limit

    def _check_time_step(self, s: ParticleState, dt: float, limit: str,
                         acoustic_dt: float) -> None:
        """A collapsing step is a failure: raise UnstableRun when dt falls below
        numerics.dt_collapse_fraction of its running mean, or of the acoustic limit (a
        viscosity or force that makes the run take that many more steps than its sound speed
        needs), naming the limit and the particle that sets it."""
        if self.running_dt == 0.0:
            self.running_dt = dt
        fraction = self.numerics["dt_collapse_fraction"]
        if dt < fraction * self.running_dt:
            raise UnstableRun(timestep.collapse_message(s, dt, limit, self.running_dt,
                                                        "its running mean", KIND_FLUID))
        if dt < fraction * acoustic_dt:
            raise UnstableRun(timestep.collapse_message(s, dt, limit, acoustic_dt,
                                                        "the acoustic limit", KIND_FLUID))
        self.running_dt += (dt - self.running_dt) / DT_MEMORY_STEPS

    def remove_escaped(self, s: ParticleState) -> None:
        """Remove fluid particles that left the domain box through its top or an end (a
        splash over an open top, water leaving past an open end) and count them; one that
        left through the bottom can only have crossed a wall: UnstableRun."""
        g = self.grid
        x, z = s.x[:s.n], s.z[:s.n]
        if not timestep.any_outside(s.n, x, z, s.kind, KIND_FLUID, g.x_min, g.x_max, g.z_min,
                                    g.z_max, self.period_x > 0.0):
            return
        fluid = s.kind[:s.n] == KIND_FLUID
        below = fluid & (z < g.z_min)
        if np.any(below):
            first = np.flatnonzero(below)[0]
            raise UnstableRun(f"a fluid particle crossed the bottom of the domain at "
                              f"x = {x[first]:.4f} m, z = {z[first]:.4f} m (through a wall)")
        out = fluid & (z > g.z_max)
        if self.period_x == 0.0:
            out |= fluid & ((x < g.x_min) | (x > g.x_max))
        self.escaped += int(out.sum())
        self.escaped_mass += float(s.mass[:s.n][out].sum())
        s.remove(out)

    def shift_particles(self, s: ParticleState, dt: float, max_speed: float) -> None:
        """Particle shifting (``shifting``) of the water particles, by -A h U dt grad C with
        U = max_speed [m/s], the largest fluid speed of the step. Sediment particles do not
        shift: a shift moves a grain whatever its rheology says (a creep of the bed at the
        rate of the flow's fastest particle)."""
        n = s.n
        ids = np.flatnonzero((s.kind[:n] == KIND_FLUID)
                             & (s.phase[:n] == PHASE_WATER)).astype(np.uint32)
        diffusion = self.shifting_coefficient * self.h * max_speed * dt
        shifting.shift_particles(ids, s.x, s.z, s.u, s.w, s.phase, self.neighbours,
                                 self.count, self.moving_count, self.h, self.grid.x_min,
                                 self.period_x, self.dx, diffusion, s.dudx, s.dudz, s.dwdx,
                                 s.dwdz, self.shift_velocity, self.shifting_work,
                                 self.surface_flags)

    def _advance(self, s: ParticleState, fraction_dt: float) -> None:
        integrator.advance_from_step_start(
            s.n, fraction_dt, s.kind, KIND_FLUID, s.frozen, s.x, s.z, s.u, s.w, s.rho,
            s.x_old, s.z_old, s.u_old, s.w_old, s.rho_old,
            s.ax, s.az, s.drho, s.xsph_u, s.xsph_w, self.grid.x_min, self.period_x)
        for hook in self._hooks("advance"):
            hook(self, s, fraction_dt)

    def log_fields(self, s: ParticleState) -> dict:
        fields = {"n_escaped": self.escaped, "escaped_mass_kg_per_m": self.escaped_mass,
                  "n_evaluations": self.evaluations}
        for hook in self._hooks("log_fields"):
            fields.update(hook(self, s))
        return fields

    # -- health ------------------------------------------------------------------------------
    def check_health(self, s: ParticleState, max_density_deviation: float = 0.5,
                     isolated_fraction: float = 1e-3, hard_limit: float = 0.9) -> None:
        """Raise UnstableRun with a clear message if the state is no longer admissible:
        any non-finite value; density beyond max_density_deviation from its reference in more
        than max(10, isolated_fraction) of the fluid particles, or beyond hard_limit in any;
        a fluid particle inside a wall (nearer than WALL_PENETRATION_IN_DX dx to a wall
        particle, where the contact force is (0.9/0.5)^12 = 1e3 times its scale). Particles
        that leave the domain box are handled each step by ``remove_escaped``. (A lone splash particle may pass 50 % for a
        moment: measured in the dam break at a/dx = 80, one particle reached 56 % when the
        surge hit the far wall and the run went on to T = 6 with no other excursion.)"""
        fluid = s.live("kind") == KIND_FLUID
        for name in ("x", "z", "u", "w", "rho"):
            if not np.all(np.isfinite(s.live(name)[fluid])):
                raise UnstableRun(f"non-finite {name} in the fluid (numerical blow-up)")
        deviation = np.abs(s.live("rho")[fluid] / s.live("rho_ref")[fluid] - 1.0)
        if deviation.size:
            beyond = int(np.count_nonzero(deviation > max_density_deviation))
            if beyond > max(10, isolated_fraction * deviation.size) or deviation.max() > hard_limit:
                worst = int(np.argmax(deviation))
                raise UnstableRun(
                    f"density deviates {deviation.max():.0%} from its reference at x = "
                    f"{s.live('x')[fluid][worst]:.4f} m, z = {s.live('z')[fluid][worst]:.4f} m; "
                    f"{beyond} particles beyond {max_density_deviation:.0%} (limits: more than "
                    f"max(10, {isolated_fraction:.1%}) of them, or any beyond {hard_limit:.0%})")
        if s.layout != self.layout_at_build:
            # particles were added or removed at the end of the step: the list is stale (the
            # next evaluation would rebuild it at these same positions)
            self.rebuild_neighbours(s)
        ids = np.flatnonzero(fluid).astype(np.uint32)
        nearest, where = walls.nearest_wall_distance(ids, s.x, s.z, self.neighbours, self.count,
                                                     self.moving_count, self.period_x)
        if nearest < WALL_PENETRATION_IN_DX * self.dx:
            raise UnstableRun(f"a fluid particle is inside a wall at x = {s.x[where]:.4f} m, "
                              f"z = {s.z[where]:.4f} m ({nearest / self.dx:.2f} dx from a wall "
                              f"particle; the wall contact force acts from "
                              f"{forces.CONTACT_RADIUS_IN_DX} dx)")


def state_from_columns(columns: dict, capacity: int | None = None) -> ParticleState:
    """Pack the initial columns of a scene into a particle state."""
    count = len(columns["x"])
    s = ParticleState.allocate(capacity or count)
    s.append(**columns)
    return s
