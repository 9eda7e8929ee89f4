"""Inflow and outflow buffers (paper Sect. 2, last two paragraphs).

Inflow: a buffer at least 2h wide upstream of x_in holds a lattice of particles between the
bed and the inlet depth h1 (n_rows = round(h1/dx) rows of spacing dz = h1/n_rows, mass
rho dx dz). They move at the imposed velocity U_c with imposed k and eps (1 % intensity) and
hydrostatic pressure for a time 2h/U_c, then enter the domain at x_in and evolve by Eqs. 1-2.
Each time the most upstream column has moved by dx a new column is created behind it, so the
mass flow rate is rho U_c h1 per unit width by construction (one column of n_rows m every
dx / U_c). The columns are sheared: row r lags row 0 by (r / n_rows) dx, so the particles of
a column cross x_in one row at a time. With straight columns the mass entering in a 1 s window
moves in whole columns (1.46 % of the target at dx = 0.01 m and U_c = 0.686 m/s, which broke
the 1 % target of issue 4 in a 30 s run); sheared, it moves by single particles (0.3 %).

Backflow: a fluid particle that flows back upstream over x_in (near the surface in the first
seconds of the T21 scene, where critical inflow meets slower tailwater) leaves the domain
through the inlet: it is removed and counted (``n_backflow``, ``backflow_mass_kg_per_m``), and
the buffer keeps its imposed state. With ``regulation: net_discharge`` the buffer's velocity
is raised by the mass that backflow has cost, so that entered minus backflow is rho U_c h1 per
second (``sph/buffer_laws.py``); by default it stays U_c.

Outflow: fluid particles that pass x_out enter a buffer at least 2h wide, where they move at
the mean horizontal velocity of the fluid in the strip of the same width just upstream (zero
gradient; vertical velocity zero), keep their k and eps, and take the hydrostatic pressure of
the outlet depth h2. (Freezing each particle's velocity at entry instead let the hydraulic
jump's domain gain 8 kg/m/s of its 57 kg/m/s inflow, and the jump drifted into the inlet.)
That copy sets no level: any depth passes any discharge. With ``velocity: hold_depth`` the
buffer moves at the strip's velocity plus a proportional-integral offset on the strip's depth
minus the outlet depth (``sph/buffer_laws.DepthHold``; logged as ``strip_depth_m`` and
``outlet_velocity_offset_m_s``), which holds the outlet depth. With ``velocity_profile:
by_height`` the strip's mean is taken in layers one dx thick above the outlet's bed and each
buffer particle takes its layer's, so that du/dx = 0 at every height rather than for the
depth mean alone (the plug slides over the sand at T21's end sill at the depth-mean speed).
Particles that leave the buffer are removed and counted (``n_removed``,
``removed_mass_kg_per_m`` in log.jsonl).

Tailgate (optional ``tailgate`` block of an outflow): a hydraulic jump's toe is neutrally
placed for a given tailwater, so a small loss of momentum upstream (bed friction, the
numerical dissipation of the solver) makes it drift until it leaves the domain. A flume
operator holds it with the tailgate; the buffer does the same with a proportional-integral
law on the toe offset e = x_toe - toe_at [m]:
    h_out = h2 + gain (e_f + integral(e dt) / reset_time),
with e_f the toe offset low-pass filtered over TOE_FILTER_TIME, and h_out kept within
[0.5, 1.5] h2 (the integral stops while it is held there). The toe is the first bin (2 dx
wide) downstream of the inlet whose water depth (above the outlet's bed elevation, so a
horizontal bed is assumed) exceeds toe_depth. The outlet depth and the
toe are logged (``outlet_depth_m``, ``toe_m``): the depth that holds the jump is a result of
the run, to compare with the sequent depth of the Belanger equation.
"""
import numpy as np
from numba import njit

from .buffer_laws import DepthHold, regulated_inflow_velocity
from .eos import density_from_pressure
from .free_surface import depth_profile, first_deeper_than
from .state import KIND_FLUID, KIND_INFLOW, KIND_OUTFLOW, PHASE_SEDIMENT, PHASE_WATER
from .turbulence import inflow_turbulence


TOE_FILTER_TIME = 0.1      # [s] low-pass filter of the measured toe position (roller splashes)


# -- the per-step passes of the buffers, compiled: each one pass over the particles (as NumPy
# masks, the buffers' hooks took 0.17 ms of a 3.4 ms step of the T21 scene at 2.5k particles)

@njit(cache=True)
def hydrostatic_density(z, surface, rho_ref, gravity, sound_speed):
    """Density [kg/m^3] of the hydrostatic pressure rho_ref |g| max(surface - z, 0) (z
    and rho_ref scalars or arrays)."""
    pressure = rho_ref * gravity * np.maximum(surface - z, 0.0)
    return density_from_pressure(pressure, rho_ref, sound_speed)


@njit(cache=True)
def row_lag(row, rows, dx):
    """Distance [m] by which row ``row`` of a sheared inflow column of ``rows`` rows trails
    row 0 (module docstring)."""
    return row / rows * dx


@njit(cache=True)
def move_inflow(n, kind, inflow_kind, x, x_old, u, fraction_dt, velocity):
    """x = x_old + fraction_dt U_b [m] and u = U_b [m/s] for the inflow buffer particles (U_b
    the buffer's velocity: U_c, or the regulated one)."""
    for i in range(n):
        if kind[i] == inflow_kind:
            x[i] = x_old[i] + fraction_dt * velocity
            u[i] = velocity


@njit(cache=True)
def move_outflow(n, kind, outflow_kind, x, x_old, u, w, z, rho, rho_ref, fraction_dt,
                 surface, weight, sound_speed):
    """Outflow buffer particles: x advances with their u, w = 0, and the hydrostatic density
    of the outlet surface (weight = |g| [m/s^2])."""
    for i in range(n):
        if kind[i] == outflow_kind:
            x[i] = x_old[i] + fraction_dt * u[i]
            w[i] = 0.0
            rho[i] = hydrostatic_density(z[i], surface, rho_ref[i], weight, sound_speed)


@njit(cache=True)
def inflow_crossings(n, kind, fluid_kind, inflow_kind, x, z, mass, x_in, bed, dz, rows, dx):
    """One pass of the inflow's end of step: the fluid particles upstream of x_in (backflow)
    are counted, not changed; the buffer particles past x_in become fluid. Returns (backflow
    count, entered count, entered mass [kg/m], x of row 0 of the most upstream column [m],
    x_in if the buffer is empty)."""
    back = 0
    entered = 0
    entered_mass = 0.0
    upstream = np.inf
    for i in range(n):
        if kind[i] == fluid_kind:
            if x[i] < x_in:
                back += 1
        elif kind[i] == inflow_kind:
            if x[i] >= x_in:
                kind[i] = fluid_kind
                entered += 1
                entered_mass += mass[i]
            else:
                row = np.round((z[i] - bed) / dz - 0.5)
                upstream = min(upstream, x[i] + row_lag(row, rows, dx))
    return back, entered, entered_mass, (upstream if upstream < np.inf else x_in)


@njit(cache=True)
def strip_water(n, kind, fluid_kind, water_phase, phase, x, z, x_from, x_to, bed):
    """The indices (int64, ascending) of the water particles with x_from <= x < x_to above
    the bed z = bed [m]: the strip whose depth the outflow's depth law reads."""
    found = np.empty(n, dtype=np.int64)
    count = 0
    for i in range(n):
        if (kind[i] == fluid_kind and phase[i] == water_phase and x_from <= x[i] < x_to
                and z[i] > bed):
            found[count] = i
            count += 1
    return found[:count]


@njit(cache=True)
def outflow_crossings(n, kind, fluid_kind, outflow_kind, water_phase, x, z, u, phase, x_out,
                      width, bed, offset, layer):
    """One pass of the outflow's end of step: fluid past x_out joins the buffer, buffer
    particles back upstream of x_out rejoin the fluid, and the buffer takes the mean u of the
    water above the outlet's bed in the strip of the buffer's width upstream of x_out (if
    there is water there) plus ``offset`` [m/s] (the depth law; 0 for zero gradient), never
    below 0. ``layer`` > 0 [m]: the mean is taken per layer of that thickness above the bed,
    and a buffer particle takes its own layer's (the nearest layer below that holds strip
    water, else the nearest above); 0: one depth mean for all. Returns the number of buffer
    particles past the buffer's end."""
    top = 0.0                         # the highest strip or buffer particle above the bed
    for i in range(n):
        if kind[i] == fluid_kind and x[i] >= x_out:
            kind[i] = outflow_kind
        if layer > 0.0 and x[i] >= x_out - width and (kind[i] == outflow_kind
                                                     or kind[i] == fluid_kind):
            top = max(top, z[i] - bed)
    layers = int(top / layer) + 1 if layer > 0.0 else 1
    layer_sum = np.zeros(layers)
    layer_count = np.zeros(layers, np.int64)
    for i in range(n):
        if (kind[i] == fluid_kind and x[i] >= x_out - width and phase[i] == water_phase
                and z[i] > bed):
            k = int((z[i] - bed) / layer) if layer > 0.0 else 0
            layer_sum[k] += u[i]
            layer_count[k] += 1
    strip_count = layer_count.sum()
    layer_mean = np.empty(layers)
    for k in range(layers):          # each layer's mean, empty ones from the nearest below
        if layer_count[k] > 0:
            layer_mean[k] = layer_sum[k] / layer_count[k]
        elif k > 0:
            layer_mean[k] = layer_mean[k - 1]
        else:
            layer_mean[k] = np.nan
    first = 0                         # layers below the lowest filled one take its mean
    while first < layers and layer_count[first] == 0:
        first += 1
    for k in range(min(first, layers)):
        layer_mean[k] = layer_mean[first] if first < layers else 0.0
    leaving = 0
    for i in range(n):
        if kind[i] == outflow_kind:
            if strip_count > 0:
                k = min(max(int((z[i] - bed) / layer), 0), layers - 1) if layer > 0.0 else 0
                u[i] = max(layer_mean[k] + offset, 0.0)
            if x[i] < x_out:
                kind[i] = fluid_kind
            elif x[i] >= x_out + width:
                leaving += 1
    return leaving


def buffer_columns(h: float, dx: float) -> int:
    """Columns of a buffer at least 2h wide."""
    return int(np.ceil(2.0 * h / dx - 1e-9))




class InflowBuffer:
    def __init__(self, spec: dict, scene):
        self.x_in = float(spec["x"])
        self.bed = float(spec["bed"])
        self.depth = float(spec["depth"])
        self.velocity = float(spec["velocity"])
        material = scene.materials[spec.get("material", "water")]
        self.rho_ref, self.nu_ref = material.density, material.viscosity
        self.dx = scene.dx
        self.columns = buffer_columns(scene.h, scene.dx)
        self.rows = max(1, int(round(self.depth / scene.dx)))
        self.dz = self.depth / self.rows
        self.mass = material.density * self.dx * self.dz
        self.gravity = float(np.hypot(*scene.gravity))
        self.sound_speed = scene.sound_speed
        self.x_first = self.x_in - (self.columns - 0.5) * self.dx   # most upstream centre
        turbulence = scene.config.get("turbulence") or {}
        intensity = turbulence.get("initial_intensity", 0.01)
        self.k, self.eps = inflow_turbulence(self.velocity, intensity, 0.07 * self.depth)
        self.entered = 0
        self.entered_mass = 0.0
        self.backflow = 0            # fluid particles that flowed back upstream over x_in
        self.backflow_mass = 0.0
        self.created_mass = 0.0      # mass of the columns created after the start
        self.mass_flow_target = self.rho_ref * self.velocity * self.depth   # [kg/m/s]
        self.regulated = spec.get("regulation", "none") == "net_discharge"
        self.regulation_time = float(spec.get("regulation_time", 1.0))
        self.buffer_velocity = self.velocity     # U_b [m/s]: U_c, or regulated
        self.time = 0.0                          # [s] since the start, the regulation's clock

    def deficit(self) -> float:
        """Mass still owed [kg/m]: rho U_c h1 t - (entered - backflow)."""
        return self.mass_flow_target * self.time - (self.entered_mass - self.backflow_mass)

    def _column(self, x: float) -> dict:
        row = np.arange(self.rows)
        z = self.bed + (row + 0.5) * self.dz
        x = x - row_lag(row, self.rows, self.dx)
        rho = hydrostatic_density(z, self.bed + self.depth, self.rho_ref, self.gravity,
                                  self.sound_speed)
        count = self.rows
        return dict(x=x, z=z, u=np.full(count, self.velocity), w=np.zeros(count),
                    rho=rho, mass=np.full(count, self.mass), rho_ref=np.full(count, self.rho_ref),
                    nu_ref=np.full(count, self.nu_ref), kind=np.full(count, KIND_INFLOW, np.int8),
                    phase=np.zeros(count, np.int8))

    def initial_particles(self) -> list:
        return [self._column(self.x_first + c * self.dx) for c in range(self.columns)]

    def extra_capacity(self, scene) -> int:
        d = scene.domain
        return int(1.2 * (d["x_max"] - d["x_min"]) * (d["z_max"] - d["z_min"]) / scene.dx**2)

    def initialise(self, model, s):
        inflow = s.live("kind") == KIND_INFLOW
        s.live("k")[inflow] = self.k
        s.live("eps")[inflow] = self.eps

    def advance(self, model, s, fraction_dt):
        move_inflow(s.n, s.kind, KIND_INFLOW, s.x, s.x_old, s.u, fraction_dt,
                    self.buffer_velocity)

    def end_of_step(self, model, s):
        # water that flows back upstream over x_in leaves the domain through the inlet and
        # is removed (counted: backflow_mass_kg_per_m); the buffer keeps its imposed state.
        # Buffer particles past x_in enter; row 0 of the most upstream column (the shear
        # undone) says whether a new column is due
        back, entered, entered_mass, upstream = inflow_crossings(
            s.n, s.kind, KIND_FLUID, KIND_INFLOW, s.x, s.z, s.mass, self.x_in, self.bed,
            self.dz, self.rows, self.dx)
        if back:
            backflow = (s.live("kind") == KIND_FLUID) & (s.live("x") < self.x_in)
            self.backflow += back
            self.backflow_mass += float(s.live("mass")[backflow].sum())
            s.remove(backflow)
        self.entered += entered
        self.entered_mass += entered_mass
        while upstream - self.dx >= self.x_first - 1e-9 * self.dx:
            upstream -= self.dx
            column = self._column(upstream)
            column["u"][:] = self.buffer_velocity
            start = s.n
            s.append(**column)
            s.arrays["k"][start:s.n] = self.k
            s.arrays["eps"][start:s.n] = self.eps
            s.arrays["x_old"][start:s.n] = column["x"]
            self.created_mass += float(column["mass"].sum())
        self.time += model.last_dt
        if self.regulated:
            self.buffer_velocity = regulated_inflow_velocity(
                self.velocity, self.deficit(), self.rho_ref, self.depth, self.regulation_time)

    def log_fields(self, model, s):
        return {"n_entered": self.entered, "entered_mass_kg_per_m": self.entered_mass,
                "n_backflow": self.backflow, "backflow_mass_kg_per_m": self.backflow_mass,
                "created_mass_kg_per_m": self.created_mass,
                "inflow_target_kg_per_m_s": self.mass_flow_target,
                "inflow_velocity_m_s": self.buffer_velocity}


class OutflowBuffer:
    def __init__(self, spec: dict, scene):
        self.x_out = float(spec["x"])
        self.bed = float(spec["bed"])
        self.depth = float(spec["depth"])
        self.width = buffer_columns(scene.h, scene.dx) * scene.dx
        # the dx-wide bins of the strip upstream of x_out that the depth law reads
        self.strip_bins = (self.x_out - self.width
                           + scene.dx * np.arange(round(self.width / scene.dx) + 1))
        self.gravity = float(np.hypot(*scene.gravity))
        self.sound_speed = scene.sound_speed
        self.removed = 0
        self.removed_mass = 0.0
        self.removed_sediment_mass = 0.0     # of removed_mass [kg/m]
        self.dx = scene.dx
        gate = spec.get("tailgate")
        self.tailgate = Tailgate(gate, self.depth, self.bed, scene.dx, self.x_out) if gate else None
        self.hold = (DepthHold(self.depth, self.gravity, spec.get("reset_time", 2.0))
                     if spec.get("velocity", "zero_gradient") == "hold_depth" else None)
        # the buffer's u by layers of one dx above the bed, or one depth mean (a plug)
        self.layer = (scene.dx if spec.get("velocity_profile", "depth_mean") == "by_height"
                      else 0.0)

    @property
    def outlet_depth(self) -> float:
        """Depth of the hydrostatic outlet pressure now [m]."""
        return self.tailgate.depth if self.tailgate else self.depth

    def advance(self, model, s, fraction_dt):
        move_outflow(s.n, s.kind, KIND_OUTFLOW, s.x, s.x_old, s.u, s.w, s.z, s.rho, s.rho_ref,
                     fraction_dt, self.bed + self.outlet_depth, self.gravity, self.sound_speed)

    def strip_depth(self, s) -> float:
        """Mean over the dx-wide bins of the strip upstream of x_out of the water depth above
        the outlet's bed [m] (NaN if the strip holds no water)."""
        x, z = s.live("x"), s.live("z")
        strip = strip_water(x.size, s.live("kind"), KIND_FLUID, PHASE_WATER, s.live("phase"),
                            x, z, self.x_out - self.width, self.x_out, self.bed)
        if strip.size == 0:
            return float("nan")
        _, depth, _ = depth_profile(x[strip], z[strip], np.zeros(strip.size),
                                    self.strip_bins, self.bed, self.dx)
        filled = ~np.isnan(depth)         # np.nanmean's sum, without its overhead (0.1 ms)
        return float(np.where(filled, depth, 0.0).sum() / filled.sum())

    def end_of_step(self, model, s):
        if self.tailgate:
            self.tailgate.update(s, model.last_dt)
        offset = 0.0
        if self.hold:
            offset = self.hold.update(self.strip_depth(s), self.outlet_depth, model.last_dt)
        # zero gradient: the buffer moves at the mean velocity of the water in the strip of
        # the same width just upstream, so the outflow follows the interior flow rate. Water
        # only, above the outlet's bed: a sand bed at rest in the strip (T21's end sill) held
        # the buffer still, nothing left the domain and the tailwater rose to 0.12 m
        if outflow_crossings(s.n, s.kind, KIND_FLUID, KIND_OUTFLOW, PHASE_WATER, s.x, s.z,
                             s.u, s.phase, self.x_out, self.width, self.bed, offset, self.layer):
            leaving = (s.live("kind") == KIND_OUTFLOW) & (s.live("x") >= self.x_out + self.width)
            self.removed += int(leaving.sum())
            self.removed_mass += float(s.live("mass")[leaving].sum())
            sediment = leaving & (s.live("phase") == PHASE_SEDIMENT)
            self.removed_sediment_mass += float(s.live("mass")[sediment].sum())
            s.remove(leaving)

    def log_fields(self, model, s):
        fields = {"n_removed": self.removed, "removed_mass_kg_per_m": self.removed_mass,
                  "removed_sediment_mass_kg_per_m": self.removed_sediment_mass}
        if self.tailgate:
            fields.update(outlet_depth_m=self.tailgate.depth, toe_m=self.tailgate.toe)
        if self.hold:
            fields.update(strip_depth_m=self.hold.depth,
                          outlet_velocity_offset_m_s=self.hold.offset)
        return fields


class Tailgate:
    """Proportional-integral hold of a jump's toe by the outlet depth (see module docstring)."""

    def __init__(self, spec: dict, depth: float, bed: float, dx: float, x_out: float):
        self.toe_at = float(spec["toe_at"])
        self.toe_depth = float(spec["toe_depth"])
        self.gain = float(spec.get("gain", 0.05))
        self.reset_time = float(spec.get("reset_time", 2.0))
        self.nominal = depth
        self.depth = depth
        self.bed = bed
        self.dx = dx
        self.x_out = x_out
        self.toe = float("nan")
        self.filtered_offset = None
        self.integral = 0.0

    def measure_toe(self, s) -> float:
        """First x downstream of the upstream end of the water where the depth exceeds
        toe_depth [m] (NaN if none)."""
        fluid = s.live("kind") == KIND_FLUID
        x, z = s.live("x")[fluid], s.live("z")[fluid]
        bins = np.arange(x.min(), self.x_out + 2.0 * self.dx, 2.0 * self.dx)
        centres, depth, _ = depth_profile(x, z, np.zeros_like(x), bins, self.bed, self.dx)
        return first_deeper_than(centres, depth, self.toe_depth)

    def update(self, s, dt: float) -> None:
        self.toe = self.measure_toe(s)
        if not np.isfinite(self.toe):
            return
        offset = self.toe - self.toe_at
        if self.filtered_offset is None:
            self.filtered_offset = offset
        self.filtered_offset += (offset - self.filtered_offset) * min(1.0, dt / TOE_FILTER_TIME)
        integral = self.integral + offset * dt
        depth = self.nominal + self.gain * (self.filtered_offset + integral / self.reset_time)
        low, high = 0.5 * self.nominal, 1.5 * self.nominal
        if low <= depth <= high:
            self.integral = integral
        self.depth = min(max(depth, low), high)
