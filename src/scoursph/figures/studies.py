"""Figures of the three studies: speed against accuracy, where methods fail, model cost."""
import numpy as np
import pandas as pd

from .style import figure, save_figure

CLASS_STYLE = {"stable": ("o", "C2"), "inaccurate": ("s", "C1"), "failed": ("X", "C3")}


def _speed_panel(ax, dam, error, title):
    for variant, group in dam.groupby("variant", sort=False):
        group = group.sort_values("wall_time_s")
        style = "o-" if group["a_over_dx"].nunique() > 1 else "o"
        ax.plot(group["wall_time_s"], 100 * group[error], style, label=variant)
        for _, r in group.iterrows():
            ax.annotate(f"a/{r['a_over_dx']:g}", (r["wall_time_s"], 100 * r[error]),
                        fontsize=6, xytext=(3, 3), textcoords="offset points")
    front = dam[dam[f"pareto_{error.split('front_rms_')[1]}"]].sort_values("wall_time_s")
    ax.plot(front["wall_time_s"], 100 * front[error], "k:", lw=0.9, label="Pareto front")
    ax.set(xscale="log", yscale="log", xlabel="wall time [s]", ylabel="front RMS error [%]")
    ax.set_title(title, fontsize=8)


def _peer_points(ax, peers, error):
    if not len(peers):
        return
    done = peers[peers["status"] == "complete"].sort_values("wall_time_s")
    ax.plot(done["wall_time_s"], 100 * done[error], "k^--", mfc="none", label="PySPH WCSPH")
    for _, r in done.iterrows():
        ax.annotate(f"a/{r['a_over_dx']:g}", (r["wall_time_s"], 100 * r[error]), fontsize=6,
                    xytext=(3, -8), textcoords="offset points")


def plot_speed_accuracy(dam, peers, t21, outputs, prov, params):
    cols = 3 if len(t21) else 2
    fig, axes = figure(params, 1, cols, height_in=3.6)
    for ax, error, title in ((axes[0, 0], "front_rms_interfoam",
                              "dam break vs interFoam (T 0.5-2.5)"),
                             (axes[0, 1], "front_rms_martin_moyce",
                              "dam break vs Martin & Moyce (T <= 2.5)")):
        _speed_panel(ax, dam, error, title)
        _peer_points(ax, peers, error)
    axes[0, 1].legend(fontsize=6, loc="lower right")
    note = "" if len(peers) else "PySPH switched off in this profile (studies.speed_accuracy.pysph)"
    if len(t21):
        ax = axes[0, 2]
        coarse = t21[~t21["is_reference"]]
        ax.plot(coarse["wall_time_s"], 1e3 * coarse["z_s_rms_diff_m"], "o", label="z_s(t)")
        ax.plot(coarse["wall_time_s"], 1e3 * coarse["bed_rms_diff_m"], "s", label="bed z_b(x)")
        for _, r in coarse.iterrows():
            ax.annotate(f"dx {1e3 * r['dx_m']:g} mm", (r["wall_time_s"], 1e3 * r["z_s_rms_diff_m"]),
                        fontsize=6, xytext=(3, 3), textcoords="offset points")
        ref = t21[t21["is_reference"]].iloc[0]
        ax.set(xscale="log", xlabel="wall time [s]", ylabel="RMS difference [mm]")
        ax.set_title(f"T21 vs dx {1e3 * ref['dx_m']:g} mm "
                     f"({ref['wall_time_s']:.0f} s)", fontsize=8)
        ax.legend(fontsize=6)
    save_figure(fig, outputs, prov, params, note)


def _noise_panel(ax, table, x, xlabel, title):
    """Far-wall pressure noise against one setting; says so where the sensor was not hit."""
    table = table.sort_values(x)
    finite = table["wall_pressure_noise_rho_g_H"].notna()
    ax.plot(table[x][finite], table["wall_pressure_noise_rho_g_H"][finite], "o-")
    if not finite.any():
        ax.text(0.5, 0.5, "sensor not reached\nby the surge", ha="center", va="center",
                transform=ax.transAxes, fontsize=8, color="0.4")
    ax.set(xlabel=xlabel, ylabel="pressure noise / (rho g 2a)")
    ax.set_title(title, fontsize=8)


def _class_map(ax, grid, title):
    """Courant number x c0/U_max, one marker per class, failure times beside failed runs."""
    ratios = sorted(grid["sound_speed_ratio"].unique())
    for label, (marker, colour) in CLASS_STYLE.items():
        part = grid[grid["class"] == label]
        ax.scatter(part["sound_speed_ratio"], part["courant"], marker=marker, c=colour, s=60,
                   label=label)
    for _, r in grid[grid["class"] == "failed"].iterrows():
        ax.annotate(f"t = {r['failure_time_s']:.3f} s", (r["sound_speed_ratio"], r["courant"]),
                    fontsize=6, xytext=(4, -8), textcoords="offset points")
    ax.set(xscale="log", xlabel="c0 / U_max", ylabel="Courant number")
    ax.set_xticks(ratios, [f"{v:g}" for v in ratios])
    ax.minorticks_off()
    ax.set_title(title, fontsize=8)
    ax.legend(fontsize=7)


def _bed_panel(ax, t21):
    """The T21 bed's pressure scatter of each case that ran to the end."""
    done = t21[t21["class"] != "failed"].reset_index(drop=True)
    labels = [r["case"] for _, r in done.iterrows()]
    ax.bar(range(len(done)), done["bed_pressure_scatter_Pa"], color="C0")
    for k, value in enumerate(done["bed_pressure_scatter_Pa"]):
        ax.annotate(f"{value:.3g}", (k, value), ha="center", va="bottom", fontsize=6)
    ax.set_xticks(range(len(done)), labels, rotation=60, ha="right", fontsize=6)
    ax.set(ylabel="bed pressure scatter [Pa]", yscale="log")
    ax.set_title("T21 bed: scatter about a line in z (submerged weight at 0.1 m: 971 Pa)",
                 fontsize=8)


def plot_stability(table, t21, outputs, prov, params):
    rows = 2 if len(t21) else 1
    fig, axes = figure(params, rows, 3, height_in=3.6)
    grid = table[table["study_axis"] == "grid"]
    _class_map(axes[0, 0], grid, "dam break: stable, inaccurate, failed")
    at = grid[grid["courant"] == params["noise_courant"]]
    _noise_panel(axes[0, 1], at, "sound_speed_ratio", "c0 / U_max",
                 f"noise vs sound speed (Courant {params['noise_courant']:g})")
    diffusion = table[table["study_axis"] == "density_diffusion"]
    base = at[at["sound_speed_ratio"] == params["noise_sound_speed_ratio"]].assign(
        value=params["grid_density_diffusion"])
    _noise_panel(axes[0, 2], pd.concat([diffusion, base]), "value",
                 "density diffusion delta", "noise vs density diffusion")
    if len(t21):
        _class_map(axes[1, 0], t21[t21["study_axis"] == "grid"],
                   "T21: failed by the solver's checks, or not")
        gs = axes[1, 1].get_gridspec()
        axes[1, 1].remove()
        axes[1, 2].remove()
        _bed_panel(fig.add_subplot(gs[1, 1:]), t21)
    save_figure(fig, outputs, prov, params)


# the parts of a step, for the bar chart (the CSV keeps every sweep and hook)
COST_GROUPS = (("neighbour list", ("neighbour list",)),
               ("walls, equation of state", ("walls", "equation of state")),
               ("geometry (renormalization, grad v)", ("geometry",)),
               ("forces (continuity, momentum, XSPH)", ("forces",)),
               ("k-epsilon", ("KEpsilonTurbulence",)),
               ("granular phase", ("GranularPhase",)),
               ("inflow and outflow buffers", ("InflowBuffer", "OutflowBuffer")))


def cost_group(sweep: str) -> str:
    for group, prefixes in COST_GROUPS:
        if sweep.startswith(prefixes):
            return group
    return "other"


def plot_model_cost(table, outputs, prov, params):
    table = table[table["built"].fillna(False).astype(bool)].assign(
        group=lambda d: d["sweep"].map(cost_group))
    scenes = list(dict.fromkeys(table["scene"]))
    fig, axes = figure(params, 1, 1, height_in=3.8)
    ax = axes[0, 0]
    bottom = np.zeros(len(scenes))
    for group, _ in COST_GROUPS:
        values = np.array([table[(table["scene"] == s) & (table["group"] == group)]
                           ["ns_per_particle_step"].sum() for s in scenes])
        if values.any():
            ax.bar(scenes, values, bottom=bottom, label=group, width=0.6)
            bottom += values
    steps = [table[table["scene"] == s]["ns_per_particle_step_of_step"].iloc[0] for s in scenes]
    ax.plot(scenes, steps, "k_", ms=30, mew=2, label="whole step (measured)")
    ax.set(ylabel="ns per particle-step (one thread)")
    ax.set_title("what each scene runs, and what it costs", fontsize=8)
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.01, 0.5))
    save_figure(fig, outputs, prov, params)
