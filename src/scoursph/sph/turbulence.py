"""Standard k-epsilon turbulence model in SPH form (paper Eq. 2; Launder & Spalding 1974).

    Dk/Dt   = P_k + div(nu_t / sigma_k grad k) - eps
    Deps/Dt = C_eps1 (eps / k) P_k + div(nu_t / sigma_eps grad eps) - C_eps2 (eps / k) <eps>
    nu_t    = c_mu k^2 / eps,      P_k = nu_t [2 (du/dx)^2 + 2 (dw/dz)^2 + (du/dz + dw/dx)^2]

with the renormalized velocity gradient of the geometry sweep and <eps> the kernel (Shepard)
average of epsilon. The diffusion terms use the SPH Laplacian of Eq. 2,
    div(nu / sigma grad k)_i = (1/sigma) sum_j V_j (nu_i + nu_j) (k_i - k_j) x_ij . grad^ W_ij / (r^2 + 0.01 h^2),
which is Eq. 2's form with (k_i - k_j) (the printed "k_i + k_j" would not diffuse) and with
m_j (eta_i + eta_j) / (rho_i + rho_j) doubled, so that it equals nu_t laplacian(k) for constant
nu_t (Eq. 2 as printed gives half of it).

Floors: k >= K_MIN, eps >= EPS_MIN (both keep the source terms bounded), and a bound on the
turbulent length scale, l = c_mu^(3/4) k^(3/2) / eps <= l_max, held in the state as
    eps >= c_mu^(3/4) k^(3/2) / l_max,   so that   nu_t = c_mu^(1/4) sqrt(k) l <= c_mu^(1/4) sqrt(k) l_max.
l is the mixing length of the log layer (kappa y there); eddies cannot be larger than the flow
that holds them, so l_max = kappa H with H the water depth (the log-layer length at the free
surface; ``max_mixing_length``, by default kappa times the depth of the initial water). Without
it eps can sit at its floor where k is not small: measured on a T21-like scene, water flowing
back over the inlet reached eps = 1e-10 with k = 7e-4 m^2/s^2, nu_t = 422 m^2/s, and the
viscous time step fell to 7e-9 s; a classic jump at Fr1 > 3.5 went from nu_t = 0.006 to
1.3e5 m^2/s in 100 steps. With l_max = kappa H, nu_t <= 0.55 sqrt(k) 0.41 H, e.g. 2.5e-3 m^2/s
for k = 0.01 m^2/s^2 and H = 0.1 m.

The bed (``bed_as_wall_above``). In Eq. 2, as the paper prints it, the diffusion of k and eps
runs over all neighbours "irrespective of the material" with the viscosity eta of each
particle, which in the sand is the Eq. 6 viscosity (up to eta_max = 0.01 m^2/s, about 100
times the near-bed eddy viscosity): k diffuses from the water into the bed and spreads there,
where nothing produces it, so the bed is a sink of turbulent energy. That is the default
(``bed_as_wall_above: none``). With ``c3`` (or ``c2``) a sediment particle with c >= c3 (c2)
is bed, and the bed is a wall for k and eps: it is left out of the diffusion sums and the
Shepard average <eps>, both as a target and as a neighbour, and the water within 2h of it takes
the wall's bound on eps below, with y its distance to the nearest bed particle less dx/2 (the
nearer of wall and bed). The bed's own k and eps are still integrated (production and
dissipation only) and enter nothing but its own Eq. 6 blend, which at c >= c1 does not read
them. (At dx = 12.5 mm the bed's top particle row has c = 0.67-0.72 and the second 0.97, so
with ``c3`` the bed starts three rows down, beyond the water's kernel; ``c2`` makes the top
row the bed's surface, as the freezing rule does.)

Wall treatment (an equilibrium wall function, not a resolved viscous sublayer, which a 2 mm
particle cannot resolve): walls carry no k or eps flux (wall neighbours are left out of the
diffusion sums), and in the layer of fluid next to a wall (distance y < 2h from the
nearest wall particle centre, minus dx/2 to the wall surface) the state eps is held at least
at the log-layer value c_mu^(3/4) k^(3/2) / (kappa y) after every integrator stage. (Using
that value only inside the rates, and not in the state, drove eps to its floor and nu_t to
1e120 under the hydraulic jump's impinging jet within 0.17 s.) This is the standard high-Reynolds treatment
(Launder & Spalding 1974) and what the paper's resolution allows. With the momentum wall
function (numerics.wall_roughness or bed_roughness, ``wall_function``) the particles it acts
on also take the log law's shear u*/(kappa y) in the production (``turbulence_rates``).

The pair sums of Eq. 2 (diffusion and <eps>) visit the same neighbours as the force sweep and
need its kernel, renormalized gradient and 1 / (r^2 + 0.01 h^2): they run inside its loop
(``forces.force_sweep`` with the ``turbulence`` argument of ``KEpsilonTurbulence.force_terms``),
built from ``diffusion_weight``, ``turbulence_rates`` and ``wall_distance`` here. A scene
without turbulence passes None and gets a force sweep compiled without them.
"""
import numpy as np
from numba import njit, prange

from .neighbours import pair_offset
from .state import KIND_FLUID, KIND_WALL, PHASE_SEDIMENT

K_MIN = 1.0e-10     # [m^2/s^2]
EPS_MIN = 1.0e-10   # [m^2/s^3]
KARMAN = 0.41

DEFAULTS = {"c_mu": 0.09, "sigma_k": 1.0, "sigma_eps": 1.3, "c_eps1": 1.44, "c_eps2": 1.92,
            "initial_intensity": 0.01, "wall_function": True, "bed_as_wall_above": "none"}


def model_constants(options: dict) -> dict:
    """The model's constants (c_mu, sigma_k, ...): the scene's ``turbulence`` block over
    ``DEFAULTS``."""
    return {**DEFAULTS, **options}


def inflow_turbulence(velocity: float, intensity: float, length: float, c_mu: float = 0.09):
    """k = 3/2 (I U)^2 and eps = c_mu^(3/4) k^(3/2) / length for an inflow of speed U [SI]."""
    k = 1.5 * (intensity * velocity) ** 2
    return max(k, K_MIN), max(c_mu ** 0.75 * k ** 1.5 / length, EPS_MIN)


@njit(parallel=True, cache=True)
def eddy_viscosity(n, k, eps, c_mu, kind, moving_kind, nu):
    """nu += c_mu k^2 / eps for moving particles. [m^2/s]"""
    for i in prange(n):
        if kind[i] == moving_kind:
            nu[i] += c_mu * k[i] * k[i] / eps[i]


@njit(inline="always", cache=True)
def bed_flux_open(phase, conc, sediment_phase, bed_concentration):
    """1.0 if a particle takes part in the diffusion of k and eps, 0.0 if it is bed: sediment
    with a concentration (Eq. 3) of at least bed_concentration (c3 or c2 with
    ``bed_as_wall_above``; above any concentration with ``none``). A pair with a bed particle
    carries no flux and no share of <eps>, as a wall pair (module docstring)."""
    # branch-free, so that the force sweep's pair loop still vectorises
    closed = (phase == sediment_phase) & (conc >= bed_concentration)
    return 1.0 - 1.0 * closed


@njit(inline="always", cache=True)
def diffusion_weight(volume_j, nu_sum, dx, dz, cgx, cgz, inv_r2):
    """Pair weight of the diffusion terms of Eq. 2, V_j (nu_i + nu_j) x_ij . grad^ W_ij /
    (r^2 + 0.01 h^2) [m^2/s]: sum_j weight (k_i - k_j) is sigma_k div(nu / sigma_k grad k)_i.
    nu_sum is the pair's nu_i + nu_j (``forces.pair_viscosity_sum``), (cgx, cgz) = grad^ W_ij
    [1/m^3], inv_r2 = 1 / (r^2 + 0.01 h^2) [1/m^2]."""
    return volume_j * nu_sum * (dx * cgx + dz * cgz) * inv_r2


# not inline="always": numba 0.68's IR inliner dropped the production of exactly the
# particles with wall neighbours in two builds of ``forces.force_sweep`` that differed from
# a correct one only in where a wall-pair array was read (Dk/Dt = -eps there; the same code
# with NUMBA_DISABLE_JIT was right); LLVM still inlines the call
# (tests/unit/test_turbulence.py::test_the_force_sweep_gives_every_row_its_production)
@njit(cache=True)
def turbulence_rates(k_i, eps_i, dudx, dudz, dwdx, dwdz, diffusion_k, diffusion_eps,
                     smoothed_eps, c_mu, sigma_k, sigma_eps, c_eps1, c_eps2, log_law_shear):
    """Dk/Dt [m^2/s^3] and Deps/Dt [m^2/s^4] of Eq. 2 for one particle, from its velocity
    gradient [1/s], the sums of ``diffusion_weight`` times (k_i - k_j) and (eps_i - eps_j)
    over its moving neighbours, and the Shepard average <eps> [m^2/s^3]. Where the momentum
    wall function acts (``wall_function``), log_law_shear = u*/(kappa y) [1/s] > 0 takes the
    place of the strain rate in the production (Launder & Spalding 1974: the velocity
    gradient beside the wall is the log law's, not the SPH gradient against the ghost
    velocity, which at dx = 12.5 mm gave the first row 2.8 times the equilibrium k)."""
    strain2 = (2.0 * dudx * dudx + 2.0 * dwdz * dwdz + (dudz + dwdx) * (dudz + dwdx))
    if log_law_shear > 0.0:
        strain2 = log_law_shear * log_law_shear
    nu_t = c_mu * k_i * k_i / eps_i
    production = nu_t * strain2
    dk = production + diffusion_k / sigma_k - eps_i
    deps = (c_eps1 * eps_i / k_i * production + diffusion_eps / sigma_eps
            - c_eps2 * eps_i / k_i * smoothed_eps)
    return dk, deps


@njit(inline="always", cache=True)
def surface_distance(nearest, h, dx_lattice):
    """Distance y [m] to a boundary's surface from the centre distance ``nearest`` of its
    nearest particle: nearest - dx/2, at least dx/2; 1e300 beyond the kernel's support 2h."""
    if nearest < 2.0 * h:
        return max(nearest - 0.5 * dx_lattice, 0.5 * dx_lattice)
    return 1.0e300


@njit(inline="always", cache=True)
def wall_distance(i, x, z, neighbours, moving_count, count, period_x, h, dx_lattice):
    """Distance y of particle i to the nearest wall surface within 2h, the wall neighbour's
    centre distance minus dx/2 and at least dx/2 [m]; 1e300 if no wall particle is that near.
    (Its own pass over the row's wall part: a min-reduction in the sums' loop stops that
    loop vectorising.)"""
    nearest = 1.0e300
    for m in range(moving_count[i], count[i]):
        dx, dz = pair_offset(x, z, i, neighbours[i, m], period_x)
        nearest = min(nearest, (dx * dx + dz * dz) ** 0.5)
    return surface_distance(nearest, h, dx_lattice)


@njit(inline="always", cache=True)
def bed_distance(i, x, z, neighbours, moving_count, period_x, h, dx_lattice, phase, conc,
                 sediment_phase, bed_concentration):
    """Distance y of particle i to the bed's surface within 2h (``bed_flux_open``): the nearest
    bed particle's centre distance minus dx/2 and at least dx/2 [m]; 1e300 if none is that
    near. (Its own pass over the moving part of the row, as ``wall_distance``.)"""
    nearest = 1.0e300
    for m in range(moving_count[i]):
        j = neighbours[i, m]
        if bed_flux_open(phase[j], conc[j], sediment_phase, bed_concentration) == 0.0:
            dx, dz = pair_offset(x, z, i, j, period_x)
            nearest = min(nearest, (dx * dx + dz * dz) ** 0.5)
    return surface_distance(nearest, h, dx_lattice)


@njit(parallel=True, cache=True)
def advance_turbulence(n, fraction_dt, kind, moving_kind, k, eps, k_old, eps_old, dk, deps,
                       wall_y, c_mu, max_length):
    """k = k^n + fraction_dt Dk/Dt (and eps), floored at K_MIN, EPS_MIN and at the length
    bound eps >= c_mu^(3/4) k^(3/2) / max_length [m]; next to a wall (wall_y < 1e300) eps is
    at least the log-layer value c_mu^(3/4) k^(3/2) / (kappa y)."""
    c_mu34 = c_mu ** 0.75
    for i in prange(n):
        if kind[i] == moving_kind:
            k_i = max(k_old[i] + fraction_dt * dk[i], K_MIN)
            scale = c_mu34 * k_i * k_i ** 0.5       # c_mu^(3/4) k^(3/2) [m^3/s^3]
            eps_i = max(eps_old[i] + fraction_dt * deps[i], EPS_MIN, scale / max_length)
            if wall_y[i] < 1.0e299:
                eps_i = max(eps_i, scale / (KARMAN * wall_y[i]))
            k[i] = k_i
            eps[i] = eps_i


class KEpsilonTurbulence:
    """Model component: eddy viscosity of the water and transport of k and epsilon."""

    needs_velocity_gradient = True

    def __init__(self, options: dict, dx: float, water_depth: float, thresholds=None):
        """thresholds: the concentrations (c1, c2, c3) of the scene's sediment (None without
        sediment), from which ``bed_as_wall_above`` takes the bed's."""
        self.c = model_constants(options)
        self.dx = dx
        choice = self.c["bed_as_wall_above"]
        self.bed_concentration = (float(thresholds[{"c2": 1, "c3": 2}[choice]])
                                  if thresholds is not None and choice != "none" else 1.0e300)
        # the length bound (module docstring): kappa H unless the scene gives l_max [m]
        self.max_length = float(options.get("max_mixing_length", KARMAN * water_depth))
        if "initial_k" in options:
            self.initial_k, self.initial_eps = float(options["initial_k"]), float(options["initial_eps"])
        else:
            self.initial_k, self.initial_eps = inflow_turbulence(
                options["velocity_scale"], self.c["initial_intensity"], options["length_scale"],
                self.c["c_mu"])

    def initialise(self, model, s):
        """Uniform initial k and eps in every non-wall particle."""
        moving = s.live("kind") != KIND_WALL
        s.live("k")[moving] = self.initial_k
        s.live("eps")[moving] = self.initial_eps
        s.live("k")[~moving] = K_MIN
        s.live("eps")[~moving] = EPS_MIN

    def viscosity(self, model, s):
        eddy_viscosity(s.n, s.k, s.eps, self.c["c_mu"], s.kind, KIND_FLUID, s.nu)

    def force_terms(self, model, s):
        """The arrays and constants of Eq. 2 that ``forces.force_sweep`` takes as its
        ``turbulence`` argument: it writes dk, deps and wall_y of the fluid particles."""
        c = self.c
        return (s.k, s.eps, s.kind, KIND_FLUID, s.dudx, s.dudz, s.dwdx, s.dwdz, c["c_mu"],
                c["sigma_k"], c["sigma_eps"], c["c_eps1"], c["c_eps2"],
                bool(c["wall_function"]), self.dx, s.dk, s.deps, s.wall_y,
                model.log_law_shear, s.conc, self.bed_concentration, PHASE_SEDIMENT)

    def save_step_start(self, model, s):
        n = s.n
        s.k_old[:n] = s.k[:n]
        s.eps_old[:n] = s.eps[:n]

    def advance(self, model, s, fraction_dt):
        advance_turbulence(s.n, fraction_dt, s.kind, KIND_FLUID, s.k, s.eps, s.k_old, s.eps_old,
                           s.dk, s.deps, s.wall_y, self.c["c_mu"], self.max_length)

    def log_fields(self, model, s):
        fluid = s.live("kind") == KIND_FLUID
        if not np.any(fluid):
            return {}
        k = s.live("k")[fluid]
        return {"k_mean_m2_s2": float(k.mean()), "eps_mean_m2_s3": float(s.live("eps")[fluid].mean()),
                "nu_t_max_m2_s": float(np.max(self.c["c_mu"] * k**2 / s.live("eps")[fluid]))}
