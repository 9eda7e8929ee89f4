"""Force sweep: continuity, momentum and XSPH velocity of every moving particle (paper Eq. 1).

    D rho_i / Dt = sum_j m_j (v_i - v_j) . grad^ W_ij  +  density diffusion
                   (v_j of a wall particle is its mirror velocity, see ``walls``)
    D v_i / Dt   = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad W_ij  + viscous term + g
    XSPH:  v~_i  = v_i + phi_v sum_j (m_j / rho_ij) (v_j - v_i) W_ij   (fluid neighbours only)

grad W is the raw kernel gradient (Monaghan 1992 pressure term, momentum-conserving); grad^ W
the renormalized one (see ``correction``).

Viscous term, two operators (numerics.viscous_operator):
- "laplacian" (default):
      sum_j (m_j / rho_ij) (nu_i + nu_j) (v_i - v_j) (x_ij . G_ij) / (r_ij^2 + 0.01 h^2),
      G_ij = 1/2 (M_i + M_j) grad W_ij,  rho_ij = (rho_i + rho_j) / 2,
  the single-pass form of the same family as the paper's diffusion terms of k and epsilon
  (Eq. 2), exact for nu (laplacian of v) with constant nu where M is uniform. The pair factor
  is symmetric in i and j, so the viscous pair forces cancel and conserve momentum. With
  M_i grad W_ij and V_j instead (one-sided renormalization) they do not: measured on a sheared
  free blob with nu = 0.005 m^2/s, a net force of -0.4 % of sum |f|, which in the classic jump
  (nu_t up to 5e-3 m^2/s) acted as a bed friction on the subcritical flow: the momentum
  function fell by 16 % over the 1.4 m after the roller on a free-slip bed;
- "stress_divergence": sum_j V_j (T_j - T_i) . grad^ W_ij with T = nu S and S from the
  renormalized velocity gradient: the literal form of Eq. 1. Its two-pass (gradient of a
  gradient) stencil does not see nearest-neighbour differences: in plane Poiseuille flow at
  L/dx = 20 it settles into an odd-even checkerboard of +-40 % of the centreline velocity
  (tests/verification/test_poiseuille.py shows both), so it is kept only for comparison.

Artificial viscosity (Monaghan 1992; off in the paper's method, numerics.artificial_viscosity
= alpha for the PySPH-like "lean" comparison): Pi_ij = -alpha c h (v_ij . x_ij) / (rho_ij (r^2 +
0.01 h^2)) for approaching pairs, added to the pressure term.

Walls only push: the wall pressure is clamped at zero (``walls``) and, in a fluid-wall pair,
so is the fluid pressure p_i. Otherwise a fluid particle in tension (p_i < 0, common at a free
surface that meets a wall and at the tip of a surge) is pulled into the wall and leaks through.

Local wall pressure (numerics.wall_pressure = local; local_wall = 1): in the pair (i, wall j)
the wall's pressure is extrapolated from i alone, p_w = max(p_i + rho_i g . (x_j - x_i), 0),
instead of the Adami average over all fluid near j. On a flat bed the wall particles at
x_i - s and x_i + s then push i with equal pressures, so a frictionless bed exerts no
systematic horizontal force; the Adami p_w grows with the depth along the bed, and under a
hydraulic jump's roller it pushed the water upstream with 1.7 % of the inflow momentum flux
(measured at dx = 5 mm).

Wall contact (a backup against penetration, Monaghan 1994, J. Comput. Phys. 110:399): a fluid
particle closer than r0 = CONTACT_RADIUS_IN_DX dx to a wall particle feels
    f = D [(r0/r)^12 - (r0/r)^4] (x_i - x_j) / r^2,   D = wall_repulsion c^2 [m^2/s^2].
It is zero for every pair of a lattice at rest (r >= dx, compressed by well under 10 %), so it
acts only on a particle that is being driven into the wall, which the Adami wall pressure does
not stop where the fluid is in tension: walls only push, so a fluid particle with p_i < 0 next
to a wall with p_w = 0 feels no wall at all (measured: in the hydraulic jump at dx = 5 mm, particles
sank 1.3 dx below the bed surface under the roller, and one reached a density deviation of
94 %). D = 0.01 c^2 is the square of the velocity scale at Mach 0.1, Monaghan's choice
(numerics.wall_repulsion; 0 switches it off).

Pair contact (numerics.pair_contact; not in the paper, 0 = off): two moving particles closer
than r_p = PAIR_CONTACT_RADIUS_IN_DX dx push each other apart with
    a_i = a_p 2 m_j / (m_i + m_j) (1 - r / r_p) (x_i - x_j) / r,   a_p = pair_contact c^2 / dx,
equal and opposite forces m_i a_i = -m_j a_j (momentum exact), bounded as r -> 0. The kernel
gradient of the pressure term vanishes at r = 0 (Wendland C2: dW/dr ~ r), and a density
integrated by the continuity equation does not see two particles on one point, so nothing
else in the scheme separates a pair that has come together: in T21 clumps of 2-9 water
particles on one point sink into the bed and stay (docs/t21_scour.md, "Clumped particles").
A lattice has no pair closer than dx, and a flow compressed by the weak compressibility's 1 %
none closer than 0.99 dx, so the contact is exactly zero wherever particles keep their
spacing. a_p = 0.01 c^2 / dx is 320 m/s^2 at c = 20 m/s, dx = 12.5 mm: its time-step limit
0.25 (h / a_p)^1/2 is 10 times the acoustic one at h = 1.5 dx.

Density diffusion ("delta-SPH", Molteni & Colagrossi 2009, Comput. Phys. Commun. 180:861,
with the hydrostatic correction of Fourtakas et al. 2019, Comput. Fluids 190:346):
    + delta h c sum_j w_ij 2 (rho'_j - rho'_i - rho_ij^H) (x_j - x_i) . grad W_ij / (r_ij^2 + 0.01 h^2) V_j
over fluid neighbours, with rho' = rho - rho_0 the density excess of each particle's own
material (so that the jump of rho_0 across a water-sediment interface is not diffused as if
it were a pressure difference: 2.2e5 kg/m^3/s at dx = 0.01 m otherwise) and
rho_ij^H = rho_0,ij g . (x_j - x_i) / c^2 the hydrostatic density difference: without it the term diffuses the hydrostatic density gradient away and a tank at
rest slowly loses its bottom pressure (measured: -10 % in 2 s at dx = H/20).
Across a water-sediment interface (numerics.density_diffusion_interface):
- "same_phase" (default): w_ij = 0 for a pair of two phases (the multiphase practice of
  DualSPHysics), so nothing is diffused across the interface;
- "pair_mean": w_ij = 1 and rho_0,ij = (rho_0,i + rho_0,j) / 2, antisymmetric in i and j;
- "own_reference": w_ij = 1 and rho_0,ij = rho_0,i. Not antisymmetric for a water-sediment
  pair: at rest both sides gain density, (rho_0,b - rho_0,w) g |z_ij| / c^2 per pair weight
  (measured on the 60 s still-water bed: the water surface rose by 3.0 dx at dx = 12.5 mm,
  docs/granular.md).
Within one phase the three are the same.

Viscosity of a pair of two phases (numerics.interface_viscosity): "arithmetic" (the paper's
form), nu_i + nu_j as in a single phase, or "harmonic" (the default), 4 nu_i nu_j /
(nu_i + nu_j), twice the harmonic mean (the usual multiphase choice, e.g. Hu & Adams 2006,
J. Comput. Phys. 213:844: it keeps the shear stress continuous across an interface between
two viscosities, as conductances in series). Both are used for the momentum and the
k-epsilon diffusion of the pair. Across a water-sediment interface where the sand carries eta_max = 0.01 m^2/s and the
water nu_t ~ 1e-4 m^2/s, the arithmetic pair viscosity is 50 times the water's and ties the
first water rows to the bed (docs/granular.md, "The flow's stress on the bed"); the harmonic
one is twice the smaller of the two. Within one phase both give nu_i + nu_j. With the bed's
momentum wall function (numerics.bed_roughness > 0, ``wall_function``) a pair of two phases
takes instead the viscosity that carries the rough log law's stress, and a wall pair adds
the walls' (numerics.wall_roughness).

Pressure term across phases (numerics.pressure_term): "monaghan" (the paper's,
p_i / rho_i^2 + p_j / rho_j^2) or "colagrossi_landrini" ((p_i + p_j) / (rho_i rho_j),
Colagrossi & Landrini 2003, J. Comput. Phys. 191:448, consistent across a density ratio).
Both are symmetric in i and j and conserve momentum; within one phase at equal density they
agree to O((rho - rho_0)^2 / rho_0^2). This is the pressure smoothing of the scheme: it removes the
high-frequency pressure noise of the weakly compressible method continuously in time instead of
a periodic Shepard filter, and needs no free-surface detection. delta = 0.1 (Antuono et al.
2010 recommend 0.1 for all their tests); the scene can change it (numerics.density_diffusion).
"""
from numba import njit, prange

from .correction import matrix_of, renormalized
from .kernel import wendland_c2, wendland_c2_dw_over_r
from .neighbours import pair_offset
from .turbulence import (bed_distance, bed_flux_open, diffusion_weight, turbulence_rates,
                         wall_distance)

CONTACT_RADIUS_IN_DX = 0.9     # r0 of the wall contact force, in lattice spacings
PAIR_CONTACT_RADIUS_IN_DX = 0.5    # r_p of the pair contact, in lattice spacings
# numerics.density_diffusion_interface -> (w_ij of a pair of two phases, weight of rho_0,j in
# the pair's hydrostatic reference density), module docstring
INTERFACE_WEIGHTS = {"same_phase": (0.0, 0.0), "pair_mean": (1.0, 0.5),
                     "own_reference": (1.0, 0.0)}


@njit(inline="always", cache=True)
def pair_kernel(x, z, i, j, period_x, h):
    """Separation (dx, dz) = x_i - x_j [m], r^2 [m^2], r [m], f = (dW/dr)/r [1/m^4] and the
    raw kernel gradient grad W_ij = f (dx, dz) [1/m^3] of one pair."""
    dx, dz = pair_offset(x, z, i, j, period_x)
    r2 = dx * dx + dz * dz
    r = r2 ** 0.5
    f = wendland_c2_dw_over_r(r, h)
    return dx, dz, r2, r, f, f * dx, f * dz


@njit(inline="always", cache=True)
def pair_viscosity_sum(nu_i, nu_j, harmonic):
    """The pair's nu_i + nu_j of the viscous and Eq. 2 diffusion terms [m^2/s]: the arithmetic
    sum (harmonic = 0), or twice the harmonic mean, 4 nu_i nu_j / (nu_i + nu_j) (harmonic = 1,
    a pair of two phases with numerics.interface_viscosity = harmonic; module docstring)."""
    total = nu_i + nu_j
    return total + harmonic * (4.0 * nu_i * nu_j / (total + 1.0e-300) - total)


@njit(inline="always", cache=True)
def viscous_coefficient(mass_j, inv_rho_mean, nu_sum, a11, a12, a21, a22, m11_j, m12_j,
                        m21_j, m22_j, dx, dz, gx, gz, inv_r2):
    """(m_j / rho_ij) (nu_i + nu_j) (x_ij . G_ij) / (r^2 + 0.01 h^2) with the pair-symmetric
    G_ij = 1/2 (M_i + M_j) grad W_ij (the Laplacian viscous term, module docstring); nu_sum is
    the pair's nu_i + nu_j (``pair_viscosity_sum``). [1/s]"""
    sgx, sgz = renormalized(0.5 * (a11 + m11_j), 0.5 * (a12 + m12_j),
                            0.5 * (a21 + m21_j), 0.5 * (a22 + m22_j), gx, gz)
    return mass_j * inv_rho_mean * nu_sum * (dx * sgx + dz * sgz) * inv_r2


@njit(inline="always", cache=True)
def continuity_weight(mass_j, rho_i, volume_j, volume_continuity):
    """The weight of neighbour j in D rho_i / Dt = sum_j weight (v_i - v_j) . grad^ W_ij
    [kg/m]: m_j in the paper's Eq. 1 (volume_continuity 0), rho_i V_j with V_j = m_j / rho_j
    in the multiphase form (volume_continuity 1; Colagrossi & Landrini 2003, Hu & Adams
    2006). The two differ by rho_j / rho_i: within one phase by the density's fluctuation
    (about 1e-3), across the water-sand interface by the density ratio. With m_j a water
    particle among sand particles takes twice its velocity divergence into its density, and
    a sand particle half of it."""
    return mass_j + volume_continuity * (rho_i * volume_j - mass_j)


@njit(inline="always", cache=True)
def normal_relative_velocity(du, dw, normal_x, normal_z):
    """The relative velocity (du, dw) [m/s] of a pair as the continuity equation takes it:
    whole where (normal_x, normal_z) is zero, its component ((du, dw) . n) n along n where n
    is a unit bed normal (a water particle with a held sediment particle, ``bed_interface``).
    Branch-free: |n|^2 is 0 or 1."""
    along = du * normal_x + dw * normal_z
    unit = normal_x * normal_x + normal_z * normal_z
    return du * (1.0 - unit) + along * normal_x, dw * (1.0 - unit) + along * normal_z


@njit(inline="always", cache=True)
def pair_contact(r, radius, coefficient, mass_i, mass_j):
    """The pair contact's acceleration of particle i per metre of x_i - x_j [1/s^2]:
    a_i = coefficient 2 m_j / (m_i + m_j) (1 - r / radius) (x_i - x_j) / r for r < radius,
    zero beyond (module docstring). Branch-free: the overlap is clamped at zero, and a pair at
    one point (r = 0, direction undefined) gets no push."""
    overlap = max(radius - r, 0.0) / radius
    return coefficient * 2.0 * mass_j / (mass_i + mass_j) * overlap / max(r, 1.0e-12 * radius)


@njit(parallel=True, cache=True)
def force_sweep(moving_ids, parts, x, z, u, w, u_grad, w_grad, u_mirror, w_mirror, rho, p, mass,
                volume, p_over_rho2, density_excess, rho_ref, nu, neighbours, count,
                moving_count, h, period_x, m11, m12, m21, m22, laplacian_weight,
                walls_only_push, local_wall, gravity_x, gravity_z, sound_speed, diffusion_coef,
                interface, alpha, xsph_coef, contact_radius, contact_coef, pair_contact_radius,
                pair_contact_coef, wall_nx, wall_nz, wall_extra_nu, bed_nu, bed_weight, ax, az,
                drho, xsph_u, xsph_w, turbulence, bed=None):
    """Rates of change of the non-wall particles ``moving_ids`` (paper's method), and with
    ``turbulence`` those of k and epsilon (Eq. 2).

    The loop runs over the moving particles' indices, not over 0..n-1 skipping walls: numba
    splits a prange into equal index ranges, and the walls are not spread evenly along the
    cell-sorted order (at 12.5k dam-break particles, the first half of 0..n-1 held 46 % of
    the pairs; the halves of moving_ids hold 50.3 %: 1.09-1.12x on 2 threads there, 1.01-1.02x
    at 97k). ``parts`` splits moving_ids into one run per thread of about equal neighbour
    entries (``neighbours.balanced_parts``): in T21 the sand bed's full rows come first.
    moving_ids is unsigned (uint32), else every use of i pays numba's negative-index
    wraparound. Wall particles' rates are never written: they keep their allocated zeros, and
    every reader (integrator, time step, freezing rule) skips walls.

    laplacian_weight: 1 for the Laplacian viscous operator, 0 where ``stress_divergence_sweep``
    adds the stress-divergence operator instead (a branch here stopped the vectorisation).
    diffusion_coef = delta h c [m^2/s]; interface = (phase, cross_phase_weight,
    hydrostatic_mix, colagrossi_weight, harmonic_weight, volume_continuity): the particles'
    phases, w_ij of a pair of two phases (1 or 0), the weight of rho_0,j in rho_0,ij (0 own
    reference, 0.5 pair mean), the weight of the Colagrossi-Landrini pressure term (1) against
    Monaghan's (0), whether a pair of two phases takes the harmonic mean viscosity (1) or the
    arithmetic (0) in the momentum and the k-epsilon diffusion, and whether the continuity
    equation takes each neighbour's mass m_j (0, the paper's Eq. 1) or rho_i V_j (1;
    ``continuity_weight``), module docstring; alpha: Monaghan artificial viscosity (0 in
    the paper's method); xsph_coef = phi_v [-]; contact_radius = r0 [m] and contact_coef = D [m^2/s^2] of the wall contact force, which pushes along the wall normal (wall_nx, wall_nz)
    where the wall particle has one and along x_i - x_j where it is zero;
    pair_contact_radius = r_p [m] and pair_contact_coef = a_p [m/s^2] of the pair contact
    between moving particles (``pair_contact``; a_p = 0: off); wall_extra_nu
    [m^2/s] is added to nu_i + nu_j in each pair of particle i with a wall (the rough-wall
    function of ``wall_function``; zeros without it); with bed_weight = 1 a pair of two phases
    takes bed_nu_i + bed_nu_j as its viscosity (the bed function of ``wall_function``: one of
    the two is the water particle's value, the other 0), with bed_weight = 0 the pair
    viscosity above. Writes a [m/s^2],
    D rho/Dt [kg/m^3/s] and the XSPH velocity correction [m/s]. volume, p_over_rho2,
    and density_excess are precomputed per particle (``pair_inputs``).

    Two pair loops per particle, over the rows' two parts (``build_neighbour_list``): the
    moving neighbours, with density diffusion and XSPH, and the wall neighbours, with the
    mirror and ghost velocities, the walls-only-push pressure and the contact force. Neither
    loop has a data-dependent branch (the contact force uses a radius that makes it exactly
    zero beyond r0), so the compiler vectorises both with gathers. Verlet entries beyond the
    kernel support 2h need no test either: the kernel and its gradient are exactly zero
    there, so every term of the pair is (a `continue` on r >= 2h made the sweep 1.39x / 1.41x
    slower on 1 / 2 threads, 97k particles, same-process A/B; results equal to 6e-16).

    bed: None (the default: every pair's continuity takes the whole relative velocity, the
    paper's Eq. 1), or (normal_x, normal_z) of ``bed_interface.bed_normals``: a pair of two
    phases whose sediment particle is held (frozen or conveyed) takes the relative velocity's
    component along that particle's bed normal (``normal_relative_velocity``).

    turbulence: None, or the tuple of ``turbulence.KEpsilonTurbulence.force_terms`` (k, eps,
    kind, fluid kind, the velocity gradient, the constants of Eq. 2, the wall function's
    switch and dx, the outputs dk, deps, wall_y, the log-law shear of the momentum wall
    function, ``wall_function``, 0 where it does not act, and the concentration, the
    concentration from which sediment is a wall for k and eps, ``bed_flux_open`` and
    ``bed_distance``, and the sediment's phase id). Numba compiles one version per argument
    type and drops the ``turbulence is not None`` branches from the version for None, so a
    scene without turbulence runs the force sweep alone. With it, the diffusion and Shepard
    sums of Eq. 2 reuse this loop's kernel, renormalized gradient and 1 / (r^2 + 0.01 h^2)
    (in their own sweep they cost 22 % of a T21 step at 2.5k particles, most of it that
    recomputation). The fluid particles get dk, deps and wall_y; the other moving ones
    (buffers) dk = deps = 0.
    """
    eps2 = 0.01 * h * h
    inv_c2 = 1.0 / (sound_speed * sound_speed)
    contact2 = contact_radius * contact_radius
    viscosity_scale = alpha * sound_speed * h
    (phase, cross_phase_weight, hydrostatic_mix, colagrossi_weight, harmonic_weight,
     volume_continuity) = interface
    monaghan_weight = 1.0 - colagrossi_weight
    if turbulence is not None:
        (k, eps, kind, fluid_kind, dudx, dudz, dwdx, dwdz, c_mu, sigma_k, sigma_eps, c_eps1,
         c_eps2, wall_function, dx_lattice, dk, deps, wall_y, log_law_shear, conc,
         bed_concentration, sediment_phase) = turbulence
        w0 = wendland_c2(0.0, h)
    for part in prange(parts.size - 1):
        for t in range(parts[part], parts[part + 1]):
            i = moving_ids[t]
            # per-particle values, loaded once (the compiler cannot hoist them past the writes)
            u_i = u[i]
            w_i = w[i]
            rho_i = rho[i]
            nu_i = nu[i]
            excess_i = density_excess[i]
            a11, a12, a21, a22 = matrix_of(i, m11, m12, m21, m22)
            p_over_rho2_i = p_over_rho2[i]
            rho_ref_i = rho_ref[i]
            phase_i = phase[i]
            p_i = p[i]
            inv_rho_i = 1.0 / rho_i
            inv_rho_i2 = inv_rho_i * inv_rho_i
            wall_side_i = (max(p_i, 0.0) if walls_only_push else p_i) * inv_rho_i2
            mass_i = mass[i]
            if bed is not None:
                normal_x, normal_z = bed
                normal_x_i = normal_x[i]
                normal_z_i = normal_z[i]
            acc_x = 0.0
            acc_z = 0.0
            rate = 0.0
            smooth_u = 0.0
            smooth_w = 0.0
            if turbulence is not None:
                k_i = k[i]
                eps_i = eps[i]
                diffusion_k = 0.0
                diffusion_eps = 0.0
                open_i = bed_flux_open(phase_i, conc[i], sediment_phase, bed_concentration)
                eps_sum = volume[i] * eps_i * w0      # the Shepard sum of <eps>, self term first
                shepard = volume[i] * w0
            for m in range(moving_count[i]):          # moving neighbours
                j = neighbours[i, m]
                dx, dz, r2, r, f, gx, gz = pair_kernel(x, z, i, j, period_x, h)
                cgx, cgz = renormalized(a11, a12, a21, a22, gx, gz)
                mass_j = mass[j]
                du = u_i - u[j]
                dw = w_i - w[j]
                inv_r2 = 1.0 / (r2 + eps2)
                inv_rho_mean = 2.0 / (rho_i + rho[j])
                cross_phase = 0.0 if phase[j] == phase_i else 1.0
                du_c = du
                dw_c = dw
                if bed is not None:
                    du_c, dw_c = normal_relative_velocity(
                        du, dw, cross_phase * (normal_x_i + normal_x[j]),
                        cross_phase * (normal_z_i + normal_z[j]))
                rate += continuity_weight(mass_j, rho_i, volume[j], volume_continuity) * (
                    du_c * cgx + dw_c * cgz)
                # pressure (Monaghan) and artificial viscosity
                approach = min(du * dx + dw * dz, 0.0)
                pair_pressure = (monaghan_weight * (p_over_rho2_i + p_over_rho2[j])
                                 + colagrossi_weight * (p_i + p[j]) * inv_rho_i / rho[j])
                pressure = mass_j * (pair_pressure
                                     - viscosity_scale * approach * inv_r2 * inv_rho_mean)
                # viscous Laplacian (laplacian_weight 0 with the stress-divergence operator)
                nu_sum = pair_viscosity_sum(nu_i, nu[j], harmonic_weight * cross_phase)
                nu_sum += cross_phase * bed_weight * (bed_nu[i] + bed_nu[j] - nu_sum)
                laplacian = laplacian_weight * viscous_coefficient(
                    mass_j, inv_rho_mean, nu_sum, a11, a12, a21, a22,
                    m11[j], m12[j], m21[j], m22[j], dx, dz, gx, gz, inv_r2)
                contact = pair_contact(r, pair_contact_radius, pair_contact_coef, mass_i, mass_j)
                acc_x += laplacian * du - pressure * gx + contact * dx
                acc_z += laplacian * dw - pressure * gz + contact * dz
                # density diffusion with the hydrostatic correction, and XSPH
                pair_rho_ref = rho_ref_i + hydrostatic_mix * (rho_ref[j] - rho_ref_i)
                hydrostatic = pair_rho_ref * inv_c2 * -(gravity_x * dx + gravity_z * dz)
                excess = density_excess[j] - excess_i     # (p_j - p_i) / c^2
                pair_weight = 1.0 + cross_phase * (cross_phase_weight - 1.0)
                rate += (diffusion_coef * pair_weight * 2.0 * (excess - hydrostatic)
                         * (-f * r2) * inv_r2 * volume[j])
                kernel = wendland_c2(r, h)
                weight = mass_j * inv_rho_mean * kernel
                smooth_u -= du * weight
                smooth_w -= dw * weight
                if turbulence is not None:
                    open_ij = open_i * bed_flux_open(phase[j], conc[j], sediment_phase,
                                                     bed_concentration)
                    diffusion = open_ij * diffusion_weight(volume[j], nu_sum, dx, dz, cgx, cgz,
                                                           inv_r2)
                    diffusion_k += diffusion * (k_i - k[j])
                    diffusion_eps += diffusion * (eps_i - eps[j])
                    shepard_j = open_ij * volume[j] * kernel
                    eps_sum += eps[j] * shepard_j
                    shepard += shepard_j
            for m in range(moving_count[i], count[i]):  # wall neighbours
                j = neighbours[i, m]
                dx, dz, r2, r, f, gx, gz = pair_kernel(x, z, i, j, period_x, h)
                cgx, cgz = renormalized(a11, a12, a21, a22, gx, gz)
                mass_j = mass[j]
                du = u_i - u_mirror[j]     # the wall's mirror velocity (continuity, ``walls``)
                dw = w_i - w_mirror[j]
                inv_r2 = 1.0 / (r2 + eps2)
                inv_rho_mean = 2.0 / (rho_i + rho[j])
                rate += continuity_weight(mass_j, rho_i, volume[j], volume_continuity) * (
                    du * cgx + dw * cgz)
                # local_wall = 1: the wall particle's pressure extrapolated from particle i alone,
                # p_w = max(p_i + rho_i g . (x_j - x_i), 0) (see the module docstring)
                head = -(gravity_x * dx + gravity_z * dz)     # g . (x_j - x_i) [m^2/s^2]
                local = max(p_i + rho_i * head, 0.0) * inv_rho_i2
                other = p_over_rho2[j] + local_wall * (local - p_over_rho2[j])
                approach = min(du * dx + dw * dz, 0.0)
                pressure = mass_j * (wall_side_i + other
                                     - viscosity_scale * approach * inv_r2 * inv_rho_mean)
                # wall contact: r_c = r where it acts, r0 elsewhere (there the bracket is 0)
                r2_contact = min(r2, contact2)
                inv_contact = 1.0 / r2_contact
                ratio4 = (contact2 * inv_contact) ** 2
                push = contact_coef * (ratio4 * ratio4 * ratio4 - ratio4) * inv_contact
                # along the wall normal n (numerics.wall_contact = normal): (r . n) n, else r
                n_x = wall_nx[j]
                n_z = wall_nz[j]
                has_normal = n_x * n_x + n_z * n_z          # 1 or 0
                along = dx * n_x + dz * n_z
                contact_x = has_normal * along * n_x + (1.0 - has_normal) * dx
                contact_z = has_normal * along * n_z + (1.0 - has_normal) * dz
                # viscous Laplacian against the wall's ghost velocity (no-slip or free-slip)
                laplacian = laplacian_weight * viscous_coefficient(
                    mass_j, inv_rho_mean, nu_i + nu[j] + wall_extra_nu[i], a11, a12, a21, a22,
                    m11[j], m12[j], m21[j], m22[j], dx, dz, gx, gz, inv_r2)
                acc_x += laplacian * (u_i - u_grad[j]) - pressure * gx + push * contact_x
                acc_z += laplacian * (w_i - w_grad[j]) - pressure * gz + push * contact_z
            ax[i] = acc_x + gravity_x
            az[i] = acc_z + gravity_z
            drho[i] = rate
            xsph_u[i] = xsph_coef * smooth_u
            xsph_w[i] = xsph_coef * smooth_w
            if turbulence is not None:
                if kind[i] == fluid_kind:
                    dk[i], deps[i] = turbulence_rates(
                        k_i, eps_i, dudx[i], dudz[i], dwdx[i], dwdz[i], diffusion_k, diffusion_eps,
                        eps_sum / shepard, c_mu, sigma_k, sigma_eps, c_eps1, c_eps2,
                        log_law_shear[i])
                    wall_y[i] = (wall_distance(i, x, z, neighbours, moving_count, count, period_x,
                                               h, dx_lattice) if wall_function else 1.0e300)
                    if wall_function and bed_concentration < 1.0e299 and phase_i != sediment_phase:
                        wall_y[i] = min(wall_y[i], bed_distance(
                            i, x, z, neighbours, moving_count, period_x, h, dx_lattice, phase,
                            conc, sediment_phase, bed_concentration))
                else:
                    dk[i] = 0.0
                    deps[i] = 0.0


@njit(parallel=True, cache=True)
def pair_inputs(n, mass, rho, p, rho_ref, kind, wall_kind, volume, p_over_rho2,
                density_excess, fluid_flag):
    """Per-particle values read by the pair sweeps: V = m / rho [m^2], p / rho^2
    [m^5/(kg s^2)], the density excess rho - rho_0 [kg/m^3] and fluid_flag (0.0 for a wall
    particle, 1.0 otherwise)."""
    for i in prange(n):
        volume[i] = mass[i] / rho[i]
        p_over_rho2[i] = p[i] / (rho[i] * rho[i])
        density_excess[i] = rho[i] - rho_ref[i]
        fluid_flag[i] = 0.0 if kind[i] == wall_kind else 1.0


@njit(parallel=True, cache=True)
def stress_divergence_sweep(n, x, z, volume, fluid_flag, neighbours, count, h, period_x,
                            m11, m12, m21, m22, txx, txz, tzz, ax, az):
    """a_i += sum_j V_j (T_j - T_i) . grad^ W_ij for the non-wall particles among 0..n-1: the
    literal viscous term of Eq. 1 (numerics.viscous_operator = stress_divergence). [m/s^2]"""
    for i in prange(n):
        if fluid_flag[i] == 0.0:
            continue
        a11, a12, a21, a22 = matrix_of(i, m11, m12, m21, m22)
        acc_x = 0.0
        acc_z = 0.0
        for k in range(count[i]):
            j = neighbours[i, k]
            dx, dz = pair_offset(x, z, i, j, period_x)
            r2 = dx * dx + dz * dz     # no support test: beyond 2h the gradient is zero
            f = wendland_c2_dw_over_r(r2 ** 0.5, h)
            cgx, cgz = renormalized(a11, a12, a21, a22, f * dx, f * dz)
            acc_x += volume[j] * ((txx[j] - txx[i]) * cgx + (txz[j] - txz[i]) * cgz)
            acc_z += volume[j] * ((txz[j] - txz[i]) * cgx + (tzz[j] - tzz[i]) * cgz)
        ax[i] += acc_x
        az[i] += acc_z


@njit(parallel=True, cache=True)
def newtonian_stress(n, nu, dudx, dudz, dwdx, dwdz, txx, txz, tzz):
    """T = nu (grad v + grad v^T) per unit density for particles 0..n-1. [m^2/s^2]"""
    for i in prange(n):
        txx[i] = 2.0 * nu[i] * dudx[i]
        txz[i] = nu[i] * (dudz[i] + dwdx[i])
        tzz[i] = 2.0 * nu[i] * dwdz[i]
