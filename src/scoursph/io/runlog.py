"""``log.jsonl``: one JSON object per logged step (t, dt, limiting constraint, counts, energy)."""
import json
from pathlib import Path

import pandas as pd


class RunLog:
    def __init__(self, run_dir: Path, resume_after_step: int | None = None):
        """A new log; or, with ``resume_after_step``, the existing one with the lines after
        that step (and any end-of-run event) dropped."""
        self.path = Path(run_dir) / "log.jsonl"
        kept = []
        if resume_after_step is not None and self.path.exists():
            for line in self.path.read_text(encoding="utf-8").splitlines():
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:
                    break                       # a line cut by the kill
                if "event" in record or record.get("step", 0) > resume_after_step:
                    break
                kept.append(line + "\n")
        self.file = open(self.path, "w", encoding="utf-8")
        self.file.writelines(kept)

    def write(self, record: dict) -> None:
        self.file.write(json.dumps(record) + "\n")
        self.file.flush()

    def close(self) -> None:
        self.file.close()


def read_log(run) -> pd.DataFrame:
    """The log of a run directory as a DataFrame (one row per logged step)."""
    path = Path(run)
    path = path / "log.jsonl" if path.is_dir() else path
    return pd.read_json(path, lines=True)
