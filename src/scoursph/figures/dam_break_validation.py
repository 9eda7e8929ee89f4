"""Dam-break surge front and residual column height against the experiments."""
from pathlib import Path

import pandas as pd

from .style import add_provenance, plt

FRONT_DATA = (("martin_moyce_1952_surge_front_table2.csv", "o", "Martin & Moyce 1952"),
              ("koshizuka_oka_1996_surge_front.csv", "s", "Koshizuka & Oka 1996"))
HEIGHT_DATA = "martin_moyce_1952_residual_height_table6.csv"


def plot_dam_break_validation(series: pd.DataFrame, reference_dir: Path, path: Path,
                              label: str, scene: str, config: str, metadata=None) -> None:
    """series: columns T, Z, tau, H (see ``scoursph.post.surge.dam_break_series``); metadata:
    PNG text chunks (the provenance)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    left.plot(series["T"], series["Z"], "-", label=label)
    for name, marker, source in FRONT_DATA:
        d = pd.read_csv(Path(reference_dir) / name, comment="#")
        left.plot(d["T"], d["Z"], marker, mfc="none", label=source)
    left.set(xlabel="T = t sqrt(2g/a) [-]", ylabel="Z = x_front / a [-]", title="surge front")
    left.legend()
    d = pd.read_csv(Path(reference_dir) / HEIGHT_DATA, comment="#")
    right.plot(series["tau"], series["H"], "-", label=label)
    right.plot(d["tau"], d["H"], "o", mfc="none", label="Martin & Moyce 1952")
    right.set(xlabel="tau = t sqrt(g/a) [-]", ylabel="H = eta / 2a [-]",
              title="water height at the back wall")
    right.legend()
    add_provenance(fig, scene, config)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(path, metadata=metadata)
    plt.close(fig)
