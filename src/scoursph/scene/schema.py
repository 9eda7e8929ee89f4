"""JSON Schema of a scene file. Every key is documented here; unknown keys are errors."""
from .release import RELEASED_FACES

NUMBER = {"type": "number"}
POSITIVE = {"type": "number", "exclusiveMinimum": 0}
POINT = {"type": "array", "items": NUMBER, "minItems": 2, "maxItems": 2}
RECTANGLE = {"type": "array", "items": NUMBER, "minItems": 4, "maxItems": 4,
             "description": "[x_min, z_min, x_max, z_max] in m"}
POLYGON = {"type": "array", "items": POINT, "minItems": 3,
           "description": "vertices [[x, z], ...] in m, either orientation"}

SHAPE_CHOICE = [{"required": ["rectangle"]}, {"required": ["polygon"]}]

MATERIAL = {
    "type": "object",
    "additionalProperties": False,
    "required": ["phase", "density"],
    "properties": {
        "phase": {"enum": ["water", "sediment"]},
        "density": {**POSITIVE, "description": "reference density rho_0 [kg/m^3]"},
        "viscosity": {"type": "number", "minimum": 0,
                      "description": "kinematic viscosity [m^2/s]"},
        # sediment only (paper Sect. 2, Eqs. 3-6; defaults are the paper's values). For a
        # sediment, "density" is the saturated bulk density of the bed,
        # (1 - n) rho_grain + n rho_water (docs/granular.md)
        "cohesion": {"type": "number", "minimum": 0, "default": 10.0,
                     "description": "Mohr-Coulomb cohesion chi, Eq. 4 [Pa]"},
        "friction_angle": {"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 90,
                           "default": 41.0,
                           "description": "Mohr-Coulomb friction angle phi, Eq. 4 [deg]"},
        "eta_max": {**POSITIVE, "default": 0.01,
                    "description": "viscosity cap of Eqs. 4-5 [m^2/s]"},
        "suspension_friction": {"type": "number", "minimum": 0, "default": 0.01,
                                "description": "friction coefficient c_f of Eq. 5 [-]"},
        "concentration_thresholds": {
            "type": "array", "items": {"type": "number", "exclusiveMinimum": 0,
                                       "exclusiveMaximum": 1},
            "minItems": 3, "maxItems": 3, "default": [0.3, 0.6, 0.99],
            "description": "c1 < c2 < c3 of the viscosity blend, Eq. 6 [-]"},
        "yield_pressure": {"enum": ["bed_depth", "effective", "total"], "default": "bed_depth",
                           "description": "pressure in Eq. 4: the SPH pressure less the pore "
                                          "pressure (effective), the submerged weight of the "
                                          "bed above the particle (bed_depth, "
                                          "sph/bed_depth.py), or the total SPH pressure"},
        "pore_pressure": {"enum": ["bed_surface", "free_surface"], "default": "bed_surface",
                          "description": "hydrostatic pore pressure from the water pressure "
                                         "on the bed surface (bed_surface) or from the local "
                                         "free surface (free_surface); sph/pore_pressure.py"},
        "pore_water_level": {**NUMBER, "description": "a fixed still-water level for the "
                                                      "hydrostatic pore pressure [m]; default: "
                                                      "the local free surface above each "
                                                      "particle, updated every step "
                                                      "(sph/pore_pressure.py)"},
        "freeze_unyielded": {"type": "boolean", "default": True,
                             "description": "hold unyielded bed particles at rest"},
        "freeze_above": {"enum": ["c1", "c2", "c3"], "default": "c2",
                         "description": "the particles freezing may hold: sediment with "
                                        "c > c1 (where Eq. 6's suspension begins), c > c2 "
                                        "(where Eq. 6 begins to blend in Eq. 4) or c > c3 "
                                        "(where Eq. 6 is Eq. 4 alone)"},
        "freeze_support": {"enum": ["none", "below"], "default": "none",
                           "description": "below: freezing and bed load hold only a bed "
                                          "particle that rests on a wall or on held "
                                          "sediment lower than itself (a clump lifted into "
                                          "the water sinks); none: any bed particle "
                                          "(sph/rheology.py, release_unsupported)"},
        "freeze_flow_test": {"enum": ["strain_rate", "shields"], "default": "shields",
                             "description": "the flow half of the freezing rule: the capped "
                                            "Eq. 4 stress rho_g eta_max ||s|| below the yield "
                                            "stress (strain_rate), or, for the bed's surface "
                                            "layer under water, the water's turbulent stress "
                                            "on it below the critical Shields stress of the "
                                            "grain and the strain-rate test elsewhere "
                                            "(shields, sph/rheology.py)"},
        "grain_diameter": {**POSITIVE, "default": 0.0018,
                           "description": "median grain diameter d50 [m] (freeze_flow_test: "
                                          "shields)"},
        "grain_density": {**POSITIVE, "default": 2650.0,
                          "description": "density of the grains [kg/m^3] (freeze_flow_test: "
                                         "shields)"},
        "critical_shields": {**POSITIVE, "default": 0.047,
                             "description": "critical Shields number theta_c [-] "
                                            "(freeze_flow_test: shields; Meyer-Peter & Mueller "
                                            "1948)"},
        "surface_transport": {"enum": ["creep", "bed_load"], "default": "creep",
                              "description": "how the surface layer that the Shields test "
                                             "releases moves: as Eqs. 4-6 make it (creep, "
                                             "the paper's form), or conveyed along the "
                                             "water's near-bed direction at the speed that "
                                             "carries a bed-load law's flux in one particle "
                                             "row (bed_load, sph/bed_load.py; not in the "
                                             "paper; needs freeze_flow_test: shields)"},
        "bed_load_law": {"enum": ["wong_parker", "meyer_peter_mueller"],
                         "default": "wong_parker",
                         "description": "the law of surface_transport: bed_load: "
                                        "q* = 3.97 (theta - 0.0495)^1.5 (Wong & Parker "
                                        "2006) or 8 (theta - 0.047)^1.5 (Meyer-Peter & "
                                        "Mueller 1948)"},
        "conveyed_spreading": {"type": "number", "minimum": 0.0, "default": 0.0,
                               "description": "A [-] of the conveyed row's spreading "
                                              "(surface_transport: bed_load): each conveyed "
                                              "particle's speed times 1 - A h grad C . e over "
                                              "the sediment neighbours in its own row, so "
                                              "that the row keeps its spacing "
                                              "(sph/bed_load.py; not in the paper; 0 = off)"},
        "conveyed_path": {"enum": ["flow", "bed_tangent", "held_bed_tangent"],
                          "default": "flow",
                          "description": "the path of a conveyed particle (surface_transport: "
                                         "bed_load): the water's near-bed direction (flow), "
                                         "its projection on the tangent of the held bed's "
                                         "normals, the conveyed row among them (bed_tangent; "
                                         "needs numerics.bed_continuity: normal), or on the "
                                         "tangent of the bed beneath the released row, from "
                                         "the held particles and walls alone "
                                         "(held_bed_tangent); sph/bed_load.py, not in the "
                                         "paper"},
        "saturation_length": {"type": "number", "minimum": 0.0, "default": 0.0,
                              "description": "L [m] over which the conveyed row's bed-load "
                                             "flux relaxes along the bed towards the law's "
                                             "value for the local stress (surface_transport: "
                                             "bed_load; sph/bed_load.py; not in the paper; "
                                             "0 = off: each particle at its own stress)"},
        "conveyed_velocity": {"enum": ["zero", "conveying"], "default": "zero",
                              "description": "the velocity a conveyed particle shows its "
                                             "neighbours (surface_transport: bed_load): zero, "
                                             "as every held particle (zero), or the conveying "
                                             "velocity u_b e at which its position moves "
                                             "(conveying), so that the continuity and viscous "
                                             "sums see the row move (sph/bed_load.py; not in "
                                             "the paper)"},
        "static_test": {"enum": ["magnitude", "bed_contact"], "default": "magnitude",
                        "description": "the static half of the freezing rule: the whole "
                                       "acceleration a that holds a bed particle within "
                                       "g' sin phi (magnitude), or, for a held particle of the "
                                       "bed surface, a less its part along the bed normal "
                                       "that pushes it into the bed, which the grains below "
                                       "carry (bed_contact, sph/rheology.py; not in the "
                                       "paper; needs numerics.bed_continuity: normal)"},
        "static_release": {"enum": ["instant", "impulse"], "default": "instant",
                           "description": "when a held particle whose load exceeds the "
                                          "static limit is released: at once (instant), or "
                                          "once the excess, integrated twice over the steps "
                                          "it lasts, has carried it release_travel_grains "
                                          "d50 (impulse; sph/release_impulse.py, not in the "
                                          "paper)"},
        "release_travel_grains": {**POSITIVE, "default": 0.5,
                                  "description": "with static_release: impulse, the travel "
                                                 "[grain diameters d50] that releases a held "
                                                 "particle (sph/release_impulse.py)"},
        "skip_resting": {"type": "boolean", "default": False,
                         "description": "leave out of the step the frozen bed particles whose "
                                        "neighbours are all frozen or walls: they keep the "
                                        "state they had at rest and act only as neighbours "
                                        "(sph/resting_sediment.py); a speed option, not in "
                                        "the paper"},
        "density_rule": {"enum": ["continuity", "summation"], "default": "continuity",
                         "description": "the sediment particles' density: integrated by the "
                                        "continuity equation (the paper's Eq. 1), or from "
                                        "their number density, rho = m sigma / (sigma_0 dx^2), "
                                        "which sees a packing of the bed "
                                        "(sph/summation_density.py; not in the paper)"},
        "density_relaxation_time": {"type": "number", "minimum": 0, "default": 0.0,
                                    "description": "with density_rule summation: 0 sets the "
                                    "density to the number density at every evaluation; "
                                    "T > 0 [s] integrates it by continuity and relaxes it "
                                    "towards the number density, D rho/Dt += (rho_sigma - "
                                    "rho) / T (sph/summation_density.py; not in the paper)"},
    },
}

FLUID_BLOCK = {
    "type": "object",
    "additionalProperties": False,
    "required": ["material"],
    "oneOf": SHAPE_CHOICE,
    "properties": {
        "material": {"type": "string"},
        "rectangle": RECTANGLE,
        "polygon": POLYGON,
        "velocity": {**POINT, "description": "initial velocity [m/s]"},
        "initial_pressure": {"enum": ["hydrostatic", "zero", *RELEASED_FACES],
                             "description": "hydrostatic; zero; or, for a rectangle against a "
                                            "wall, the incompressible field at the instant its "
                                            "face at x_max (x_min) is released (dam break)"},
        "surface_level": {**NUMBER, "description": "free surface for the hydrostatic start [m]"},
        "velocity_profile": {
            "type": "object", "additionalProperties": False,
            "required": ["law", "shear_velocity", "roughness"],
            "description": "a start velocity u(z) in place of velocity's u "
                           "(scene/start_velocity.py)",
            "properties": {"law": {"enum": ["rough_log_law"],
                                   "description": "(u*/kappa) ln(30 (z - bed_level) / k_s)"},
                           "shear_velocity": {"type": "number", "minimum": 0,
                                              "description": "u* [m/s]"},
                           "roughness": {"type": "number", "exclusiveMinimum": 0,
                                         "description": "k_s [m]"},
                           "bed_level": {"type": "number",
                                         "description": "z of the bed [m] (default: the "
                                                        "block's bottom)"}}},
        "velocity_noise": {
            "type": "object", "additionalProperties": False, "required": ["amplitude"],
            "description": "a random start on top of velocity (white: each particle's u "
                           "and w offset by values drawn uniformly from [-amplitude, "
                           "amplitude]; or solenoidal), "
                           "so that a flow that the lattice keeps column-symmetric starts "
                           "disordered, as a developed flow is",
            "properties": {"amplitude": {"type": "number", "minimum": 0,
                                         "description": "[m/s]"},
                           "seed": {"type": "integer", "minimum": 0,
                                    "description": "of the random draw (default 0)"},
                           "form": {"enum": ["white", "solenoidal"],
                                    "description": "white (default): a draw per particle; "
                                                   "solenoidal: the velocity of a random "
                                                   "stream function, divergence-free, rms "
                                                   "amplitude / sqrt(3) per component "
                                                   "(scene/start_velocity.py)"},
                           "wavelength": {"type": "number", "exclusiveMinimum": 0,
                                          "description": "shortest wavelength of the "
                                                         "solenoidal form [m] (default "
                                                         "0.05)"}}},
    },
}

WALL = {
    "type": "object",
    "additionalProperties": False,
    "oneOf": [{"required": ["rectangle"]}, {"required": ["polygon"]}, {"required": ["tank"]},
              {"required": ["polyline"]}],
    "properties": {
        "polyline": {"type": "array", "items": POINT, "minItems": 2,
                     "description": "wall surface [[x, z], ...] drawn with the solid on its "
                                    "right (below, left to right); 2h thick at any dx"},
        "rectangle": RECTANGLE,
        "polygon": POLYGON,
        "tank": {**RECTANGLE, "description": "inner faces [x_min, z_min, x_max, z_max] [m]"},
        "open_top": {"type": "boolean"},
    },
}

SCENE_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "type": "object",
    "additionalProperties": False,
    "required": ["name", "domain", "resolution", "sound_speed", "materials", "fluid", "output"],
    "properties": {
        "name": {"type": "string", "pattern": "^[A-Za-z0-9_.-]+$"},
        "description": {"type": "string"},
        "domain": {
            "type": "object",
            "additionalProperties": False,
            "required": ["x_min", "x_max", "z_min", "z_max"],
            "properties": {
                "x_min": NUMBER, "x_max": NUMBER, "z_min": NUMBER, "z_max": NUMBER,
                "periodic_x": {"type": "boolean"},
            },
        },
        "gravity": {**POINT, "description": "body force per unit mass (g_x, g_z) [m/s^2]"},
        "resolution": {
            "type": "object",
            "additionalProperties": False,
            "required": ["dx"],
            "properties": {
                "dx": {**POSITIVE, "description": "initial particle spacing [m]"},
                "h_over_dx": {"type": "number", "minimum": 1.0, "maximum": 3.0},
            },
        },
        "sound_speed": {
            "type": "object",
            "additionalProperties": False,
            "oneOf": [{"required": ["value"]}, {"required": ["velocity_scale", "mach"]}],
            "properties": {
                "value": {**POSITIVE, "description": "speed of sound c [m/s]"},
                "velocity_scale": {**POSITIVE, "description": "largest expected speed [m/s]"},
                "mach": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.3},
            },
        },
        "materials": {"type": "object", "minProperties": 1,
                      "additionalProperties": MATERIAL},
        "fluid": {"type": "array", "minItems": 1, "items": FLUID_BLOCK},
        "walls": {"type": "array", "items": WALL},
        "numerics": {
            "type": "object",
            "additionalProperties": False,
            "properties": {
                "method": {"enum": ["paper", "lean"]},
                "integrator": {"enum": ["two_stage", "lagged_predictor"],
                               "description": "two_stage: two force evaluations per step (the "
                               "paper's); lagged_predictor: the predictor reuses the previous "
                               "step's rates, one evaluation per step (PySPH's PEC default)"},
                "courant": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.5},
                "xsph": {"type": "number", "minimum": 0, "maximum": 1},
                "particle_shifting": {
                    "type": "number", "minimum": 0, "maximum": 10,
                    "description": "coefficient A [-] of the Fickian shifting of the "
                                   "water particles, delta r = -A h U dt grad C, at the end "
                                   "of each step (not in the paper; 0 = off, the paper's "
                                   "scheme; Sun et al. 2017 use 4); measured in "
                                   "docs/verification.md; sph/shifting.py"},
                "shifting_velocity": {
                    "enum": ["taylor", "none"],
                    "description": "what a shift does to the velocity: carried to the new "
                                   "position by the velocity gradient, v += (dr . grad) v "
                                   "(taylor, Lind et al. 2012; momentum to first order), or "
                                   "kept (none: momentum exact); sph/shifting.py"},
                "wall_roughness": {
                    "type": "number", "minimum": 0, "maximum": 0.1,
                    "description": "Nikuradse roughness k_s [m] of the no-slip walls' "
                                   "momentum wall function, tau_w = rho (kappa u / ln(30 y / "
                                   "k_s))^2 (not in the paper; 0 = off, the paper's no-slip "
                                   "pair term); sph/wall_function.py"},
                "bed_roughness": {
                    "type": "number", "minimum": 0, "maximum": 0.1,
                    "description": "Nikuradse roughness k_s [m] of the water-sediment "
                                   "interface's momentum wall function (not in the paper; 0 = "
                                   "off, the pair viscosity of numerics.interface_viscosity); "
                                   "sph/wall_function.py"},
                "density_diffusion": {"type": "number", "minimum": 0, "maximum": 1},
                "density_diffusion_interface": {
                    "enum": ["same_phase", "pair_mean", "own_reference"],
                    "description": "density diffusion across a water-sediment interface: "
                                   "none (same_phase), with the pair's mean reference density "
                                   "in the hydrostatic correction (pair_mean), or with each "
                                   "particle's own (own_reference); sph/forces.py"},
                "pressure_term": {
                    "enum": ["monaghan", "colagrossi_landrini"],
                    "description": "pair pressure term of Eq. 1: p_i/rho_i^2 + p_j/rho_j^2 "
                                   "(monaghan, the paper's) or (p_i + p_j)/(rho_i rho_j) "
                                   "(colagrossi_landrini); sph/forces.py"},
                "bed_continuity": {
                    "enum": ["full", "normal"],
                    "description": "relative velocity that the continuity equation takes in "
                                   "a pair of a water particle and a held (frozen or "
                                   "conveyed) sediment particle: the whole (full, the paper's "
                                   "Eq. 1) or its component along the bed normal (normal: the "
                                   "held bed a boundary the water slides along, as the walls' "
                                   "mirror velocity); sph/bed_interface.py"},
                "bed_normal_from": {
                    "enum": ["held", "bed"],
                    "description": "the particles whose positions give the bed normal of "
                                   "bed_continuity: normal (and of the options that read it): "
                                   "the held ones (held), or the freezing rule's whole bed, "
                                   "sediment with c above its freezing threshold, held or "
                                   "not (bed), so that a particle the rule releases leaves "
                                   "no hole in its neighbours' normals; sph/bed_interface.py, "
                                   "not in the paper"},
                "continuity": {
                    "enum": ["mass", "volume"],
                    "description": "neighbour weight of the continuity equation: m_j (mass, "
                                   "the paper's Eq. 1) or rho_i V_j (volume, the multiphase "
                                   "form, exact across a density jump); sph/forces.py"},
                "interface_viscosity": {
                    "enum": ["arithmetic", "harmonic"],
                    "description": "viscosity of a water-sediment pair in the viscous and "
                                   "k-epsilon diffusion terms: nu_i + nu_j (arithmetic, the "
                                   "paper's Eq. 2) or 4 nu_i nu_j / (nu_i + nu_j) (harmonic); "
                                   "sph/forces.py"},
                "artificial_viscosity": {"type": "number", "minimum": 0, "maximum": 1},
                "wall_slip": {"enum": ["no_slip", "free_slip"]},
                "viscous_operator": {"enum": ["laplacian", "stress_divergence"]},
                "wall_pressure": {"enum": ["push_only", "extrapolated", "local"]},
                "wall_repulsion": {"type": "number", "minimum": 0, "maximum": 1,
                                   "description": "wall contact force D / c^2 (0: off)"},
                "pair_contact": {
                    "type": "number", "minimum": 0, "maximum": 1,
                    "description": "pair contact a_p dx / c^2 [-]: two moving particles "
                                   "closer than dx / 2 push each other apart with up to a_p "
                                   "(not in the paper; 0 = off; 0.01 in t21_scour.yaml); "
                                   "sph/forces.py"},
                "wall_contact": {"enum": ["radial", "normal"],
                                 "description": "direction of the wall contact force: along "
                                                "the pair (radial) or the wall normal"},
                "renormalization": {"type": "boolean"},
                "sort_every": {"type": "integer", "minimum": 1},
                "dt_collapse_fraction": {
                    "type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 1,
                    "description": "stop the run when dt falls below this fraction of its "
                                   "running mean (a collapsing step is a failure)"},
            },
        },
        "inflow": {"type": "array", "items": {
            "type": "object", "additionalProperties": False,
            "required": ["x", "bed", "depth", "velocity"],
            "properties": {
                "x": {**NUMBER, "description": "downstream end of the buffer, where particles enter [m]"},
                "bed": {**NUMBER, "description": "bed elevation under the buffer [m]"},
                "depth": {**POSITIVE, "description": "inlet depth h1 [m]"},
                "velocity": {**POSITIVE, "description": "imposed velocity U_c [m/s]"},
                "regulation": {
                    "enum": ["none", "net_discharge"],
                    "description": "none (default): the buffer moves at U_c, rho U_c h1 enters "
                                   "whatever flows back over x_in; net_discharge: the buffer's "
                                   "velocity is raised by the mass owed, so that entered minus "
                                   "backflow is rho U_c h1 per second (sph/buffer_laws.py)"},
                "regulation_time": {**POSITIVE, "description": "lag of net_discharge [s] "
                                                               "(default 1)"},
                "material": {"type": "string"},
            }}},
        "outflow": {"type": "array", "items": {
            "type": "object", "additionalProperties": False,
            "required": ["x", "bed", "depth"],
            "properties": {
                "x": {**NUMBER, "description": "upstream end of the buffer [m]"},
                "bed": {**NUMBER, "description": "bed elevation under the buffer [m]"},
                "depth": {**POSITIVE, "description": "outlet depth h2 for the hydrostatic pressure [m]"},
                "velocity": {
                    "enum": ["zero_gradient", "hold_depth"],
                    "description": "the buffer's velocity: zero_gradient (default), the mean u of "
                                   "the strip upstream, so the outflow follows the arriving depth "
                                   "and sets no level; hold_depth, that u plus a proportional-"
                                   "integral offset on the strip's depth minus the outlet depth, "
                                   "gain sqrt(g/h2), which holds the outlet depth "
                                   "(sph/buffer_laws.py)"},
                "velocity_profile": {
                    "enum": ["depth_mean", "by_height"],
                    "description": "how the buffer's u varies with height: depth_mean (default), "
                                   "the strip's depth mean for every buffer particle (a plug); "
                                   "by_height, the strip's mean in each layer one dx thick above "
                                   "the bed, so that du/dx = 0 at every height"},
                "reset_time": {**POSITIVE, "description": "integral time of hold_depth [s] "
                                                          "(default 2)"},
                "tailgate": {
                    "type": "object", "additionalProperties": False,
                    "required": ["toe_at", "toe_depth"],
                    "description": "adjust the outlet depth to hold a hydraulic jump's toe, as a "
                                   "flume's tailgate is operated",
                    "properties": {
                        "toe_at": {**NUMBER, "description": "toe position to hold [m]"},
                        "toe_depth": {**POSITIVE, "description": "depth that marks the toe [m]"},
                        "gain": {**POSITIVE, "description": "outlet depth per toe offset [m/m]"},
                        "reset_time": {**POSITIVE, "description": "integral time [s]"},
                    }},
            }}},
        "turbulence": {
            "type": "object",
            "additionalProperties": False,
            "required": ["model"],
            "oneOf": [{"required": ["initial_k", "initial_eps"]},
                      {"required": ["velocity_scale", "length_scale"]}],
            "properties": {
                "model": {"enum": ["k_epsilon"]},
                "velocity_scale": {**POSITIVE, "description": "for the initial k [m/s]"},
                "length_scale": {**POSITIVE, "description": "mixing length of the initial eps [m]"},
                "initial_intensity": {"type": "number", "exclusiveMinimum": 0, "maximum": 1},
                "initial_k": {**POSITIVE, "description": "[m^2/s^2]"},
                "initial_eps": {**POSITIVE, "description": "[m^2/s^3]"},
                "c_mu": POSITIVE, "sigma_k": POSITIVE, "sigma_eps": POSITIVE,
                "c_eps1": POSITIVE, "c_eps2": POSITIVE,
                "wall_function": {"type": "boolean"},
                "bed_as_wall_above": {
                    "enum": ["none", "c2", "c3"], "description": "none (the paper's Eq. 2): k "
                    "and eps diffuse into the sand with its Eq. 6 viscosity; c2 / c3: sediment "
                    "at c >= c2 / c3 is a wall for k and eps, no flux and the log-layer bound "
                    "on eps beside it (sph/turbulence.py)"},
                "max_mixing_length": {
                    **POSITIVE, "description": "upper bound l_max of the turbulent length "
                    "c_mu^(3/4) k^(3/2) / eps [m] (eps >= c_mu^(3/4) k^(3/2) / l_max); "
                    "default: kappa times the depth of the initial water"},
            },
        },
        "output": {
            "type": "object",
            "additionalProperties": False,
            "required": ["end_time", "interval"],
            "properties": {
                "end_time": {**POSITIVE, "description": "simulated time [s]"},
                "interval": {**POSITIVE, "description": "snapshot interval [s]"},
                "log_every": {"type": "integer", "minimum": 1},
                "fields": {"type": "array", "uniqueItems": True,
                           "items": {"enum": ["nu", "strain_rate", "conc", "frozen", "dudx",
                                              "dudz", "dwdx", "dwdz", "wall_y", "ax", "az"]},
                           "description": "state arrays written in every snapshot besides "
                                          "the standard ones (io/snapshots.py, EXTRA_UNITS)"},
                "snapshot_windows": {
                    "type": "array", "description": "extra snapshots, denser than interval",
                    "items": {"type": "object", "additionalProperties": False,
                              "required": ["from", "to", "interval"],
                              "properties": {"from": NUMBER, "to": NUMBER,
                                             "interval": POSITIVE}}},
                "checkpoint_every_s": {**POSITIVE, "description": "wall-clock seconds "
                                       "between checkpoints (default 300)"},
                "progress_every_s": {**POSITIVE, "description": "wall-clock seconds between "
                                     "progress lines when not on a terminal (default 5)"},
                "bed": {
                    "type": "object", "additionalProperties": False,
                    "required": ["interval", "x_range", "z_range"],
                    "description": "bed profile record z_b(x, t) (sediment fraction 0.5) and "
                                   "scour metrics, written to records.h5",
                    "properties": {
                        "interval": {**POSITIVE, "description": "[s]"},
                        "x_range": {**POINT, "description": "[x_min, x_max] of the record [m]"},
                        "z_range": {**POINT, "description": "[z_min, z_max] of the record [m]"},
                        "z_ref": {**NUMBER, "description": "original bed level [m] (default 0)"},
                        "x_origin": {**NUMBER, "description": "sill position x_s is measured "
                                                              "from [m] (default 0)"},
                        "scour_x_range": {**POINT, "description": "[x_min, x_max] of the part "
                                          "of the record in which z_s, x_s, l_s and the "
                                          "volume are taken [m] (default x_range)"},
                    }},
                "probes": {
                    "type": "object", "additionalProperties": False,
                    "required": ["x", "z", "from_time", "interval"],
                    "description": "u, w, k at the points of the grid x times z, written to "
                                   "records.h5 (Shepard kernel average of the water)",
                    "properties": {
                        "x": {"type": "array", "items": NUMBER, "minItems": 1},
                        "z": {"type": "array", "items": NUMBER, "minItems": 1},
                        "from_time": {**NUMBER, "description": "[s]"},
                        "interval": {**POSITIVE, "description": "[s]"},
                    }},
            },
        },
    },
}

NUMERICS_DEFAULTS = {
    "method": "paper",
    "integrator": "two_stage",
    "courant": 0.25,
    "xsph": 0.01,
    "particle_shifting": 0.0,
    "shifting_velocity": "taylor",
    "wall_roughness": 0.0,
    "bed_roughness": 0.0,
    "density_diffusion": 0.1,
    "density_diffusion_interface": "same_phase",
    "pressure_term": "monaghan",
    "continuity": "mass",
    "bed_continuity": "full",
    "bed_normal_from": "held",
    "interface_viscosity": "harmonic",
    "artificial_viscosity": 0.0,
    "wall_slip": "no_slip",
    "viscous_operator": "laplacian",
    "wall_pressure": "push_only",
    "wall_repulsion": 0.01,
    "wall_contact": "normal",
    "pair_contact": 0.0,
    "renormalization": True,
    "sort_every": 20,
    "dt_collapse_fraction": 0.01,
}
