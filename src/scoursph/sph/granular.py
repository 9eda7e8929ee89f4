"""Granular phase component: concentration, blended viscosity and freezing (paper Eqs. 3-6).

Built by ``model.build_components`` for a scene with a sediment material; its hooks run in the
model's evaluation (``rheology`` holds the compiled sweeps and the equations):

    after_neighbours, end_of_step: with density_rule summation, the sediment's density
                    from its number density (``summation_density``), not recomputed
                    before the particles have moved (``advance``); with
                    density_relaxation_time T > 0, the geometry sweep sums the number
                    density and after_forces relaxes the integrated density towards it
    save_step_start: pore pressure under the local free surface (``pore_pressure``), or the
                    skeleton pressure from the depth below the bed surface (``bed_depth``)
    geometry_terms: the arrays of the concentration c_i (Eq. 3), summed in the geometry sweep
    viscosity:      Eq. 6 blend of the viscosity found (molecular + eddy, set by the
                    turbulence component if any) with Eqs. 4 and 5
    after_forces:   freeze unyielded bed particles (the flow half from the strain rate, or
                    from the water's stress against the critical Shields stress; with
                    freeze_support below, only those that rest on a wall or held sediment,
                    ``rheology.release_unsupported``); with
                    surface_transport bed_load, convey the released surface layer
                    (``bed_load``), whose positions ``advance`` then moves
"""
import math

import numpy as np

from . import bed_interface, bed_load, release_impulse, rheology
from .bed_depth import BedDepthPressure
from .pore_pressure import (BedSurfacePorePressure, FixedLevelPorePressure,
                            LocalSurfacePorePressure, column_count)
from .state import KIND_FLUID, KIND_WALL, PHASE_SEDIMENT, ParticleState
from .summation_density import (lattice_number_density, relax_towards_number_density,
                                summation_density)
from .turbulence import model_constants


class GranularPhase:
    """Sediment as a viscoplastic continuum with concentration-blended viscosity (Eqs. 3-6)."""

    needs_velocity_gradient = True

    def __init__(self, scene):
        prm = scene.sediment
        self.rho_g = float(prm["density"])
        self.cohesion = float(prm["cohesion"])
        phi = math.radians(float(prm["friction_angle"]))
        self.sin_phi, self.cos_phi = math.sin(phi), math.cos(phi)
        self.eta_max = float(prm["eta_max"])
        self.c_f = float(prm["suspension_friction"])
        # c1 < c2 < c3 and pore_water_level only with yield_pressure effective: scene checks
        self.c1, self.c2, self.c3 = (float(c) for c in prm["concentration_thresholds"])
        waters = [m for m in scene.materials.values() if m.phase == "water"]
        rho_pore = waters[0].density if waters else 0.0
        effective = prm["yield_pressure"] == "effective" and bool(waters)
        pore_weight = rho_pore * math.hypot(*scene.gravity)
        d = scene.domain
        periodic = bool(d.get("periodic_x", False))
        # yield_pressure bed_depth: the skeleton pressure from the geometry (``bed_depth``)
        self.skeleton_model = (BedDepthPressure(d["x_min"], d["x_max"], scene.dx,
                                                (self.rho_g - rho_pore)
                                                * math.hypot(*scene.gravity), periodic)
                               if prm["yield_pressure"] == "bed_depth" else None)
        self.skeleton = np.zeros(0)
        if not effective:
            self.pore_model = None
        elif "pore_water_level" in prm:
            self.pore_model = FixedLevelPorePressure(float(prm["pore_water_level"]), pore_weight)
        else:
            rule = (BedSurfacePorePressure if prm["pore_pressure"] == "bed_surface"
                    else LocalSurfacePorePressure)
            self.pore_model = rule(d["x_min"], d["x_max"], scene.dx, pore_weight, periodic)
        self.pore = np.zeros(0)
        self.freeze = bool(prm["freeze_unyielded"])
        self.freeze_above = rheology.bed_concentration_threshold(prm)
        # freeze_support: below holds only what rests on a wall or held sediment, lower along
        # gravity by more than a quarter spacing; from the second evaluation on (the first
        # has no held state to rest on)
        self.freeze_support = prm["freeze_support"] == "below"
        gravity = math.hypot(*scene.gravity)
        self.down = ((scene.gravity[0] / gravity, scene.gravity[1] / gravity) if gravity > 0.0
                     else (0.0, -1.0))
        self.support_below = 0.25 * scene.dx
        self.support_known = False
        self.unsupported_count = 0
        self.static_limit = (rheology.submerged_gravity(scene.gravity, self.rho_g, rho_pore)
                             * self.sin_phi)
        # freeze_flow_test: shields reads the water's stress (rheology module docstring)
        self.flow_test = prm["freeze_flow_test"]
        self.critical_stress = rheology.critical_shields_stress(
            float(prm["critical_shields"]), float(prm["grain_density"]), rho_pore,
            scene.gravity, float(prm["grain_diameter"]))
        # the surface layer (less than dx below the bed surface) from the bed-depth rule: its
        # skeleton pressure where Eq. 4 takes it (the threshold then in Pa), else a unit-weight
        # copy of it that gives the depth in m; one bed-surface pass per step either way
        self.surface_model = None
        if self.flow_test == "shields":
            self.surface_model = (self.skeleton_model if self.skeleton_model is not None
                                  else BedDepthPressure(d["x_min"], d["x_max"], scene.dx, 1.0,
                                                        periodic))
            self.surface_layer = self.surface_model.submerged_weight * scene.dx
        # surface_transport: bed_load conveys the surface layer the Shields test releases
        self.bed_load = prm["surface_transport"] == "bed_load"
        self.bed_load_law = bed_load.LAWS[prm["bed_load_law"]]
        self.conveyed_spreading = float(prm["conveyed_spreading"])
        # static_test: bed_contact reads the held bed's normals; magnitude a zero normal
        self.static_contact = prm["static_test"] == "bed_contact"
        # static_release: impulse holds a particle over the limit until the excess has
        # carried it release_travel_grains d50 (travel limit 0: released at once)
        self.release_travel = (float(prm["release_travel_grains"])
                               * float(prm["grain_diameter"])
                               if prm["static_release"] == "impulse" else 0.0)
        self.load_excess = np.zeros(0)
        # saturation_length L > 0: the conveyed row's q* relaxed along the bed over L, in
        # columns of width dx over the domain (work arrays: the column values and 4 passes)
        self.saturation_length = float(prm["saturation_length"])
        if self.saturation_length > 0.0:
            columns = column_count(scene.domain["x_min"], scene.domain["x_max"], scene.dx)
            self.saturation_bins = tuple(np.zeros(columns) for _ in range(5))
        self.relaxed_number = np.zeros(0)
        # conveyed_velocity: conveying shows the neighbours a conveyed particle's u_b
        self.carry_conveying_velocity = int(prm["conveyed_velocity"] == "conveying")
        # conveyed_path: bed_tangent projects the conveyed row's path on the tangent of the
        # held bed's normals (the conveyed row among them); held_bed_tangent on that of the
        # bed beneath the released row (bed_interface.normals_of_the_bed_beneath)
        self.conveyed_path = prm["conveyed_path"]
        self.path_normals = (np.zeros(0), np.zeros(0))
        self.no_normal = np.zeros(0)
        # 1 / ((rho_s - rho_w) |g| d50): the Shields number per Pa of the water's stress (0
        # without gravity, where no grain has a weight to lift)
        grain_weight = self.critical_stress / float(prm["critical_shields"])
        self.stress_to_shields = 1.0 / grain_weight if grain_weight > 0.0 else 0.0
        self.conveyed_count = 0
        self.wet_surface = np.zeros(0, dtype=np.int8)
        self.flow_u = np.zeros(0)
        self.flow_w = np.zeros(0)
        if self.bed_load:
            self.advance = self._positions_moved
            self.bed_load_speed_scale = bed_load.speed_scale(
                float(prm["grain_density"]), rho_pore, self.rho_g, scene.gravity,
                float(prm["grain_diameter"]), scene.dx)
        self.water_viscosity = waters[0].viscosity if waters else 0.0
        self.rho_water = rho_pore
        turbulence = scene.config.get("turbulence") or {}
        self.sqrt_c_mu = (math.sqrt(float(model_constants(turbulence)["c_mu"]))
                          if turbulence else 0.0)
        self.mc_capped = np.zeros(0, dtype=np.int8)
        self.held_by_stress = np.zeros(0, dtype=np.int8)
        self.flow_stress = np.zeros(0)
        self.surface_depth = np.zeros(0)
        self.frozen_count = 0
        # density_rule summation: the sediment's density from its number density, set after
        # each neighbour search, before the equation of state (``summation_density``)
        # (density_relaxation_time T > 0: relaxed towards it, D rho/Dt += (rho_sigma - rho) / T)
        self.relaxation_time = float(prm["density_relaxation_time"])
        self.number_density = np.zeros(0)      # rho_sigma [kg/m^3] with T > 0
        self.kernel_sum = np.zeros(0)          # sigma = sum_j W_ij [1/m^2], geometry sweep
        self.density_at_step_end = False
        if prm["density_rule"] == "summation":
            self.lattice_density = lattice_number_density(scene.dx, scene.h)
            self.dx = scene.dx
            if self.relaxation_time == 0.0:
                self.after_neighbours = self._density_after_neighbours
                # and at the step's end, so that the state's density (the integrator's start,
                # the health check, the snapshots) is that of the particles' final positions
                self.density_at_step_end = True
                self.advance = self._positions_moved
                self.density_is_current = False    # set from the positions the particles hold
        if self.density_at_step_end or self.release_travel > 0.0:
            self.end_of_step = self._end_of_step

    def _end_of_step(self, model, s) -> None:
        """The summation density of the final positions (density_rule summation, T = 0) and
        the held particles' travel under their load's excess (static_release: impulse)."""
        if self.density_at_step_end:
            self._density_from_number_density(model, s)
        if self.release_travel > 0.0 and self.load_excess.size >= s.n:
            release_impulse.accumulate_travel(s.n, self.load_excess, s.frozen,
                                              model.last_dt, s.release_speed,
                                              s.release_travel)

    def _density_after_neighbours(self, model, s) -> None:
        """The summation density for an evaluation, unless the particles have not moved since
        the last one: the step's first evaluation reads the positions that the end of the
        previous step set the density from (a third of the cost saved)."""
        if not self.density_is_current:
            self._density_from_number_density(model, s)

    def _positions_moved(self, model, s, fraction_dt) -> None:
        """After the integrator's update: the conveyed surface layer moved (``bed_load``), and
        the summation density no longer that of the positions."""
        if self.bed_load:
            bed_load.advance_conveyed(s.n, s.frozen, s.x, s.z, s.x_old, s.z_old, s.convey_u,
                                      s.convey_w, fraction_dt, model.grid.x_min,
                                      model.period_x, self.carry_conveying_velocity, s.u, s.w)
        self.density_is_current = False

    def _density_from_number_density(self, model, s) -> None:
        """rho of the moving sediment particles from their number density (resting ones keep
        theirs, as every other part of their state)."""
        self.density_is_current = True
        self._summed_density(model, s, s.rho)

    def _summed_density(self, model, s, out) -> None:
        """The number density rho_sigma of the moving sediment particles into ``out``."""
        summation_density(self._moving_sediment(model, s), s.x, s.z, s.mass, s.rho_ref,
                          model.neighbours, model.count, model.h, model.period_x,
                          self.lattice_density, self.dx, out)

    @staticmethod
    def _moving_sediment(model, s) -> np.ndarray:
        """The sediment particles among the targets of the force sweep (uint32)."""
        ids = model.moving_ids
        return ids[(s.phase[ids] == PHASE_SEDIMENT) & (s.kind[ids] == KIND_FLUID)]

    def relax_density(self, model, s) -> None:
        """D rho/Dt += (rho_sigma - rho) / T for the moving sediment particles [kg/m^3/s]:
        the continuity-integrated density follows the number density with the lag T, which
        filters its particle-scale noise (the water's particles passing over the bed surface
        move its number density within dx / |u|, 0.03 s at 12.5 mm and 0.4 m/s) and keeps
        the slow packing out (``docs/granular.md``). rho_sigma comes from the number density
        that this evaluation's geometry sweep summed (``geometry_terms``) and is kept in
        ``number_density``."""
        if self.number_density.size < s.capacity:
            self.number_density = np.zeros(s.capacity)
        relax_towards_number_density(self._moving_sediment(model, s), s.mass, s.rho_ref,
                                     self.kernel_sum, self.lattice_density, self.dx,
                                     self.relaxation_time, s.rho, self.number_density, s.drho)

    def _ensure_capacity(self, capacity: int) -> None:
        if self.mc_capped.size < capacity:
            self.mc_capped = np.zeros(capacity, dtype=np.int8)
            self.no_normal = np.zeros(capacity)
            self.pore = np.zeros(capacity)
            if self.skeleton_model is not None:
                self.skeleton = np.zeros(capacity)
            if self.flow_test == "shields":
                self.held_by_stress = np.zeros(capacity, dtype=np.int8)
                self.flow_stress = np.zeros(capacity)
                self.wet_surface = np.zeros(capacity, dtype=np.int8)
                self.flow_u = np.zeros(capacity)
                self.flow_w = np.zeros(capacity)
                # the skeleton pressure itself where the surface model is the skeleton's
                self.surface_depth = (self.skeleton if self.surface_model is self.skeleton_model
                                      else np.zeros(capacity))

    def save_step_start(self, model, s) -> None:
        """Pore pressure of this step (after the re-sort; particles are added and removed
        only at the end of a step)."""
        self._ensure_capacity(s.capacity)
        if self.pore_model is not None:
            self.pore_model.update(s, KIND_FLUID, KIND_WALL, self.pore)
        if self.skeleton_model is not None:
            self.skeleton_model.update(s, KIND_FLUID, KIND_WALL, self.skeleton)
        if self.surface_model is not None and self.surface_model is not self.skeleton_model:
            self.surface_model.update(s, KIND_FLUID, KIND_WALL, self.surface_depth)

    def yield_pressure(self, s) -> np.ndarray:
        """The pressure that Eq. 4 takes for the live particles [Pa], as of the last
        ``save_step_start``: the SPH pressure less the pore pressure, or the skeleton pressure
        from the bed depth."""
        return self._eq4_pressure(s)[:s.n] - self.pore[:s.n]

    def _eq4_pressure(self, s) -> np.ndarray:
        """The pressure array that Eq. 4 takes less ``self.pore``: the SPH pressure (pore
        pressure, or zeros for the total pressure), or the skeleton pressure from the bed
        depth (pore zeros)."""
        return s.p if self.skeleton_model is None else self.skeleton

    def initialise(self, model, s) -> None:
        self.save_step_start(model, s)

    def geometry_terms(self, model, s):
        """The ``concentration`` argument of ``correction.geometry_sweep``, which writes the
        concentration c of Eq. 3 into s.conc and the number density into ``kernel_sum``
        (read by ``relax_density``)."""
        if self.kernel_sum.size < s.capacity:
            self.kernel_sum = np.zeros(s.capacity)
        return s.phase, PHASE_SEDIMENT, s.conc, self.kernel_sum

    def viscosity(self, model, s) -> None:
        # the work arrays first: an evaluation may come before any step (e.g. the first
        # rates of a run), and granular_viscosity writes mc_capped[i] for every particle
        self._ensure_capacity(s.capacity)
        rheology.granular_viscosity(s.n, s.kind, KIND_FLUID, s.conc, s.u, s.w,
                                    self._eq4_pressure(s), self.pore,
                                    s.dudx, s.dudz, s.dwdx, s.dwdz, self.rho_g, self.cohesion,
                                    self.sin_phi, self.cos_phi, self.eta_max, self.c_f,
                                    self.c1, self.c2, self.c3, s.nu, s.strain_rate,
                                    self.mc_capped)

    def after_forces(self, model, s) -> None:
        n = s.n
        if self.relaxation_time > 0.0:
            self.relax_density(model, s)
        if not self.freeze:
            return
        held_by_flow = self.mc_capped
        if self.flow_test == "shields":
            rheology.held_by_water_stress(
                n, model.moving_ids, s.x, s.z, s.kind, KIND_FLUID, s.phase, PHASE_SEDIMENT,
                s.conc, self.freeze_above, self.surface_depth, self.surface_layer, s.mass,
                s.rho, s.u, s.w, s.k, s.strain_rate, model.neighbours,
                model.moving_count, model.period_x, model.h, self.rho_water,
                self.water_viscosity, self.sqrt_c_mu, model.bed_friction_velocity2,
                float(model.bed_roughness > 0.0), self.critical_stress, self.mc_capped,
                int(self.bed_load), self.flow_stress, self.held_by_stress, self.flow_u,
                self.flow_w, self.wet_surface)
            held_by_flow = self.held_by_stress
        if self.load_excess.size < s.capacity:
            self.load_excess = np.zeros(s.capacity)
        # (passed as three arguments: with numba 0.68 a parallel loop lost its writes to an
        # array unpacked from a tuple argument)
        release = (s.release_travel, self.release_travel, self.load_excess)
        if self.freeze_support and self.support_known:
            wet = self.wet_surface if self.flow_test == "shields" else held_by_flow
            self.unsupported_count = rheology.release_unsupported(
                model.moving_ids, s.x, s.z, s.kind, KIND_FLUID, s.phase, PHASE_SEDIMENT,
                s.conc, self.freeze_above, s.frozen, model.neighbours, model.moving_count,
                model.count, model.period_x, *self.down, self.support_below, held_by_flow, wet)
        self.support_known = True
        self.frozen_count = rheology.freeze_unyielded(
            n, s.kind, KIND_FLUID, s.phase, PHASE_SEDIMENT, s.conc, self.freeze_above,
            held_by_flow, s.ax, s.az, self.static_limit,
            *self._normals_if(self.static_contact, model), s.frozen, *release)
        if self.bed_load:
            coefficient, critical_shields = self.bed_load_law
            self.conveyed_count = bed_load.convey_released_surface(
                n, self.wet_surface, self.flow_stress, self.critical_stress, s.ax, s.az,
                self.static_limit, self.flow_u, self.flow_w, self.stress_to_shields,
                coefficient, critical_shields, self.bed_load_speed_scale,
                *self._path_normals(model, s), s.frozen, s.convey_u,
                s.convey_w, self._relaxed_number(model, s), *release)
            if self.conveyed_spreading > 0.0:
                bed_load.spread_conveyed_row(n, s.frozen, s.x, s.z, s.phase, PHASE_SEDIMENT,
                                             model.neighbours, model.moving_count, model.h,
                                             model.period_x, model.dx,
                                             self.conveyed_spreading, *model.bed_normals,
                                             s.convey_u, s.convey_w)

    def _relaxed_number(self, model, s):
        """q* of the wet surface relaxed over the saturation length (``bed_load``), or None
        (each particle's own stress) without one."""
        if self.saturation_length == 0.0:
            return None
        if self.relaxed_number.size < s.capacity:
            self.relaxed_number = np.zeros(s.capacity)
        coefficient, critical_shields = self.bed_load_law
        bed_load.relaxed_bed_load_number(
            s.n, s.x, self.wet_surface, self.flow_stress, self.flow_u, self.stress_to_shields,
            coefficient, critical_shields, model.grid.x_min, model.dx, self.saturation_length,
            model.period_x, *self.saturation_bins, self.relaxed_number)
        return self.relaxed_number

    def _path_normals(self, model, s):
        """The normals whose tangent a conveyed particle's path follows (``bed_load``,
        ``materials.<sand>.conveyed_path``): none (flow), the held bed's of this evaluation
        (bed_tangent), or those of the bed beneath the wet surface layer, taken now, after the
        freezing rule and before the conveying (held_bed_tangent)."""
        if self.conveyed_path != "held_bed_tangent":
            return self._normals_if(self.conveyed_path == "bed_tangent", model)
        if self.path_normals[0].size < s.capacity:
            self.path_normals = (np.zeros(s.capacity), np.zeros(s.capacity))
        bed_interface.normals_of_the_bed_beneath(
            s.n, self.wet_surface, s.x, s.z, s.frozen, model.neighbours, model.moving_count,
            model.count, model.h, model.period_x, *self.path_normals)
        return self.path_normals

    def _normals_if(self, wanted: bool, model):
        """The held bed's normals (normal_x, normal_z) where an option reads them, else a zero
        normal, with which the compiled tests fall back to their form without one."""
        return model.bed_normals if wanted else (self.no_normal, self.no_normal)

    def log_fields(self, model, s) -> dict:
        sediment = (s.live("phase") == PHASE_SEDIMENT) & (s.live("kind") == KIND_FLUID)
        fields = {}
        if self.flow_test == "shields":
            fields["bed_flow_stress_max_Pa"] = float(self.flow_stress[:s.n].max(initial=0.0))
        if self.bed_load:
            fields["n_conveyed"] = int(self.conveyed_count)
        if self.freeze_support:
            fields["n_unsupported"] = int(self.unsupported_count)
        return {**fields, "n_frozen": int(self.frozen_count),
                "granular_nu_max_m2_s": float(s.live("nu")[sediment].max(initial=0.0))}


def yield_pressure_of(scene, x, z, p, phase, kind) -> np.ndarray:
    """The pressure that Eq. 4 takes [Pa] for particles given as arrays (a snapshot, say),
    with the scene's rule (``GranularPhase.yield_pressure``)."""
    s = ParticleState.allocate(len(x))
    s.append(x=np.asarray(x), z=np.asarray(z), p=np.asarray(p), phase=np.asarray(phase),
             kind=np.asarray(kind))
    granular = GranularPhase(scene)
    granular.save_step_start(None, s)
    return granular.yield_pressure(s)
