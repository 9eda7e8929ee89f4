"""Shared figure style and the provenance footer every figure carries."""
import json
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .. import __version__  # noqa: E402

plt.rcParams.update({"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9})


FOOTER_POINTS = 6.5               # the footer's font size [pt]
FOOTER_CHARACTERS_PER_INCH = 20    # its characters per inch of figure width, wrapped below that


def add_provenance(fig, scene: str, config: str, note: str = "") -> int:
    """Footer: scene, config and package version (and an optional note, e.g. missing data),
    each line wrapped to the figure's width so that none runs off its edge. Returns the
    number of footer lines."""
    text = f"scene: {scene} | config: {config} | scoursph {__version__}"
    if note:
        text += f" | {note}"
    width = max(int(fig.get_figwidth() * FOOTER_CHARACTERS_PER_INCH), 20)
    lines = [wrapped for line in text.split("\n")
             for wrapped in (textwrap.wrap(line, width) or [""])]
    fig.text(0.01, 0.005, "\n".join(lines), fontsize=FOOTER_POINTS, color="0.35", ha="left",
             va="bottom")
    return len(lines)


def scene_names(prov: dict) -> str:
    """The 'name:' of each scene in a provenance record, comma separated."""
    names = [line.split(":", 1)[1].strip() for part in prov.get("scene", "").split("\n---\n")
             for line in part.splitlines() if line.startswith("name:")]
    return ", ".join(dict.fromkeys(names)) or "unknown scene"


def figure(params: dict, rows: int = 1, cols: int = 1, height_in: float = 3.2, **kwargs):
    """A figure of the configured width (style 'width_in' [in]) and ``height_in`` per row."""
    return plt.subplots(rows, cols, figsize=(params.get("width_in", 7.0), height_in * rows),
                        squeeze=False, **kwargs)


def save_figure(fig, outputs: dict, prov: dict, params: dict, note: str = "") -> None:
    """Footer (scene, profile, version, note), profile label at the top right, then PNG and PDF
    with the provenance (scene, config, package version, git revision) in their metadata."""
    label = params.get("profile_label", "")
    if label:
        fig.text(0.995, 0.995, label, ha="right", va="top", fontsize=7.5, color="C3",
                 weight="bold")
    lines = add_provenance(fig, scene_names(prov), params.get("profile", ""),
                           f"git {prov.get('git_revision', '') or 'unknown'}"
                           + (f"\n{note}" if note else ""))
    # room for the footer: its lines at 1.3 times the font size, and a little margin [in]
    footer_in = lines * 1.3 * FOOTER_POINTS / 72.0 + 0.04
    fig.tight_layout(rect=(0, min(footer_in / fig.get_figheight(), 0.4), 1, 0.97))
    text = {k: str(v) for k, v in prov.items()}
    png_meta = {"Title": params.get("figure", ""), "Software": f"scoursph {__version__}", **text}
    fig.savefig(outputs["png"], dpi=params.get("dpi", 150), metadata=png_meta)
    if "pdf" in outputs:
        fig.savefig(outputs["pdf"], metadata={"Title": params.get("figure", ""),
                                              "Subject": label,
                                              "Keywords": json.dumps(text),
                                              "Creator": f"scoursph {__version__}"})
    plt.close(fig)


MISSING_MEASUREMENTS = ("laboratory data of Ben Meftah & Mossa (2006) not bundled: "
                        "simulation only")
