"""run_scene: scene -> particles -> time loop -> run directory. The one orchestration that
both the CLI and the pipeline's run_sph rule call.

A run writes particles.h5 (snapshots), records.h5 (bed profile, scour metrics, probes; see
``io.records``) and log.jsonl, each as a partial file until it completes. Every
``output.checkpoint_every_s`` of wall time, and when SIGINT or SIGTERM arrives, it writes a
checkpoint (``io.checkpoints``); ``resume=True`` continues from the newest one and takes the
same steps as an uninterrupted run. An interrupted run ends with status "interrupted" and
never looks complete; a run that goes unstable keeps its last good checkpoint.
"""
import json
import math
import signal
import sys
import time as clock
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from .io import RunLog, SnapshotWriter
from .io.checkpoints import newest_checkpoint, read_checkpoint, write_checkpoint
from .io.provenance import code_version
from .io.records import RunRecords
from .post.bed import bed_from_particles, scour_metrics_or_nan
from .post.grid import GridSpec
from .post.probes import probe_averages
from .scene import Scene
from .scene.initial import initial_columns
from .sph.model import Model, UnstableRun, build_components, state_from_columns
from .sph.neighbours import NeighbourOverflow
from .sph.state import KIND_FLUID, KIND_NAMES, KIND_WALL, PHASE_SEDIMENT, PHASE_WATER, ParticleState

SNAPSHOT_FIELDS = ("x", "z", "u", "w", "rho", "p", "mass", "phase", "kind", "pid", "k", "eps")
DEFAULT_CHECKPOINT_EVERY_S = 300.0
DEFAULT_PROGRESS_EVERY_S = 5.0


@dataclass
class RunSummary:
    status: str          # "complete", "unstable" or "interrupted"
    steps: int
    time: float          # simulated time reached [s]
    wall_time_s: float
    particles: int
    message: str = ""


def provenance(scene: Scene) -> dict:
    """Attributes that every output of a run carries: the scene and the code version
    (``io.provenance.code_version``: package version, git revision, source hash)."""
    return {
        "scene": yaml.safe_dump(scene.config, sort_keys=False),
        "config": json.dumps(scene.config),
        **code_version(),
        "solver_options": json.dumps({"h": scene.h, "sound_speed": scene.sound_speed,
                                      **scene.numerics}),
    }


def log_record(step: int, t: float, dt: float, limit: str, s: ParticleState, wall: float) -> dict:
    kind = s.live("kind")
    fluid = kind == KIND_FLUID
    mass = s.live("mass")[fluid]
    speed2 = s.live("u")[fluid] ** 2 + s.live("w")[fluid] ** 2
    counts = {f"n_{name}": int(np.count_nonzero(kind == code)) for code, name in KIND_NAMES.items()}
    moving = kind != KIND_WALL
    sediment = moving & (s.live("phase") == PHASE_SEDIMENT)
    return {"step": step, "t": t, "dt": dt, "limit": limit, **counts, "n_removed": 0,
            "n_particles": s.n,
            "fluid_mass_kg_per_m": float(mass.sum()),
            "stored_mass_kg_per_m": float(s.live("mass")[moving].sum()),
            "sediment_mass_kg_per_m": float(s.live("mass")[sediment].sum()),
            "kinetic_energy_J_per_m": float(0.5 * np.dot(mass, speed2)),
            "wall_time_s": wall}


def prepare(scene: Scene):
    """Initial particle state (scene lattice plus buffer particles, with spare capacity for
    open boundaries) and the model of a scene, ready to step."""
    components = build_components(scene)
    columns = initial_columns(scene)
    extra = [part for c in components if hasattr(c, "initial_particles")
             for part in c.initial_particles()]
    if extra:
        columns = {key: np.concatenate([columns[key], *(part[key] for part in extra)])
                   for key in columns}
    capacity = len(columns["x"]) + sum(c.extra_capacity(scene) for c in components
                                       if hasattr(c, "extra_capacity"))
    state = state_from_columns(columns, capacity)
    model = Model(scene, capacity, components)
    model.initialise(state)
    return state, model


def snapshot_schedule(output: dict) -> np.ndarray:
    """Output times [s] after t = 0: every ``interval`` and every window's interval inside it."""
    end = output["end_time"]
    times = [np.arange(1, int(math.floor(end / output["interval"] + 1e-9)) + 1)
             * output["interval"]]
    for window in output.get("snapshot_windows", []):
        count = int(math.floor((window["to"] - window["from"]) / window["interval"] + 1e-9))
        times.append(window["from"] + np.arange(count + 1) * window["interval"])
    times = np.unique(np.round(np.concatenate(times), 9))
    return times[(times > 0.0) & (times <= end + 1e-9)]


class Recorder:
    """The bed record every ``output.bed.interval`` and probe samples every
    ``output.probes.interval`` from ``from_time`` (both optional)."""

    def __init__(self, scene: Scene):
        self.h = scene.h
        self.dx = scene.dx
        bed = scene.output.get("bed")
        probes = scene.output.get("probes")
        self.bed_interval = float(bed["interval"]) if bed else math.inf
        self.probe_interval = float(probes["interval"]) if probes else math.inf
        self.probe_start = float(probes["from_time"]) if probes else math.inf
        if bed:
            self.grid = GridSpec.from_spacing(*bed["x_range"], *bed["z_range"], 0.5 * scene.dx)
        px, pz = (np.meshgrid(probes["x"], probes["z"], indexing="ij") if probes
                  else (np.zeros(0), np.zeros(0)))
        self.records = RunRecords(self.grid.x if bed else None,
                                  bed.get("z_ref", 0.0) if bed else 0.0,
                                  bed.get("x_origin", 0.0) if bed else 0.0,
                                  px.ravel(), pz.ravel(),
                                  bed.get("scour_x_range") if bed else None)
        x_lo, x_hi = self.records.scour_x_range
        self.scour_columns = (self.records.bed_x >= x_lo) & (self.records.bed_x <= x_hi)
        self.next_bed = 0.0 if bed else math.inf
        self.next_probe = self.probe_start

    def record(self, t: float, s: ParticleState) -> None:
        if t >= self.next_bed - 1e-12:
            self._record_bed(t, s)
            self.next_bed = (math.floor(t / self.bed_interval + 1e-9) + 1) * self.bed_interval
        if t >= self.next_probe - 1e-12:
            self._record_probes(t, s)
            steps = math.floor((t - self.probe_start) / self.probe_interval + 1e-9) + 1
            self.next_probe = self.probe_start + steps * self.probe_interval

    def _record_bed(self, t, s):
        n = s.n
        material = s.kind[:n] != KIND_WALL
        x, z = s.x[:n][material], s.z[:n][material]
        volume = s.mass[:n][material] / s.rho[:n][material]
        z_b = bed_from_particles(x, z, volume, s.phase[:n][material], self.h, self.grid,
                                 dx=self.dx)
        r = self.records
        window = self.scour_columns
        r.add_bed(t, z_b, scour_metrics_or_nan(r.bed_x[window], z_b[window], r.z_ref,
                                               r.x_origin))

    def _record_probes(self, t, s):
        n = s.n
        water = (s.kind[:n] != KIND_WALL) & (s.phase[:n] == PHASE_WATER)
        fields = {name: s.arrays[name][:n][water] for name in ("u", "w", "k")}
        self.records.add_probes(t, probe_averages(
            self.records.probe_x, self.records.probe_z, s.x[:n][water], s.z[:n][water],
            s.mass[:n][water] / s.rho[:n][water], fields, self.h))


class StopRequest:
    """SIGINT / SIGTERM set a flag that the time loop reads after each step."""

    def __init__(self):
        self.signal_name = None

    def __call__(self, signum, frame):
        self.signal_name = signal.Signals(signum).name

    @contextmanager
    def installed(self):
        previous = {sig: signal.signal(sig, self) for sig in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield self
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)


class Progress:
    """tqdm on a terminal; elsewhere (a pipeline log) one line every ``every_s`` seconds."""

    def __init__(self, end_time: float, t0: float, enabled: bool, every_s: float):
        self.end_time = end_time
        self.terminal = enabled and sys.stderr.isatty()
        self.lines = enabled and not self.terminal
        self.every_s = every_s
        self.last_line = -math.inf
        self.bar = tqdm(total=end_time, initial=t0, unit="s(sim)", disable=not self.terminal,
                        mininterval=1.0, bar_format="{l_bar}{bar}| {n:.3f}/{total:.3f} s "
                                                    "[{elapsed}<{remaining}{postfix}]")
        self.start_wall, self.start_t, self.steps = clock.perf_counter(), t0, 0

    def update(self, t: float, dt: float, limit: str, scour_depth: float) -> None:
        self.steps += 1
        self.bar.update(min(dt, self.end_time - self.bar.n))
        now = clock.perf_counter()
        if now - self.last_line < self.every_s:
            return
        self.last_line = now
        elapsed = max(now - self.start_wall, 1e-9)
        rate = self.steps / elapsed
        eta = (self.end_time - t) * elapsed / max(t - self.start_t, 1e-12)
        scour = "" if math.isnan(scour_depth) else f", z_s = {scour_depth:.4f} m"
        text = f"{rate:.0f} steps/s, dt = {dt:.2e} s ({limit}){scour}"
        if self.terminal:
            self.bar.set_postfix_str(text)
        elif self.lines:
            print(f"t = {t:.3f} / {self.end_time:g} s, {text}, ETA {eta / 60:.1f} min",
                  flush=True)

    def close(self):
        self.bar.close()


def run_scene(scene: Scene, out_dir, progress: bool = True, checkpoint_dir=None,
              resume: bool = False) -> RunSummary:
    """Run a scene to its end time, writing particles.h5, records.h5, particles.xdmf and
    log.jsonl into out_dir, and checkpoints into checkpoint_dir (default out_dir/checkpoints).
    With resume, continue from the newest checkpoint there if there is one."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    checkpoint_dir = Path(checkpoint_dir) if checkpoint_dir else out_dir / "checkpoints"
    output = scene.output
    end_time = output["end_time"]
    checkpoint_every = output.get("checkpoint_every_s", DEFAULT_CHECKPOINT_EVERY_S)
    attrs = provenance(scene)
    schedule = snapshot_schedule(output)
    extra_fields = tuple(output.get("fields", ()))
    fields = SNAPSHOT_FIELDS + extra_fields
    found = newest_checkpoint(checkpoint_dir) if resume else None
    if found:
        saved = read_checkpoint(found, scene.config)
        state, model, recorder = saved["state"], saved["model"], saved["recorder"]
        t, step, next_snapshot = saved["t"], saved["step"], saved["next_snapshot"]
        wall_before = saved["wall_time_s"]
        snapshots = SnapshotWriter(out_dir, attrs, turbulence=bool(scene.config.get("turbulence")),
                                   resume_at=t, extra=extra_fields)
        log = RunLog(out_dir, resume_after_step=step)
        log.write({"step": step, "t": t, "event": "resumed", "checkpoint": found.name})
    else:
        for stale in checkpoint_dir.glob("checkpoint_*.pkl"):    # of an earlier run
            stale.unlink()
        state, model = prepare(scene)
        recorder = Recorder(scene)
        t, step, next_snapshot, wall_before = 0.0, 0, 0, 0.0
        snapshots = SnapshotWriter(out_dir, attrs, turbulence=bool(scene.config.get("turbulence")),
                                   extra=extra_fields)
        log = RunLog(out_dir)
        model.evaluate(state)  # pressures and wall states of the initial condition
        snapshots.write(0.0, 0, {k: state.live(k) for k in fields})
        recorder.record(0.0, state)
    records_partial = out_dir / "records.h5.partial"

    def checkpoint(wall):
        write_checkpoint(checkpoint_dir, step, {
            "scene_config": scene.config, "state": state, "model": model, "recorder": recorder,
            "t": t, "step": step, "next_snapshot": next_snapshot, "wall_time_s": wall})
        recorder.records.write(records_partial, attrs, "running")

    started = clock.perf_counter()
    last_checkpoint = started
    bar = Progress(end_time, t, progress, output.get("progress_every_s",
                                                     DEFAULT_PROGRESS_EVERY_S))
    log_every = output["log_every"]
    status, message = "complete", ""
    with StopRequest().installed() as stop:
        try:
            while t < end_time - 1e-12:
                dt, limit = model.step(state)
                t += dt
                step += 1
                if step % log_every == 0:
                    model.check_health(state)
                    wall = wall_before + clock.perf_counter() - started
                    log.write({**log_record(step, t, dt, limit, state, wall),
                               **model.log_fields(state)})
                if next_snapshot < schedule.size and t >= schedule[next_snapshot] - 1e-12:
                    model.check_health(state)
                    snapshots.write(t, step, {k: state.live(k) for k in fields})
                    while next_snapshot < schedule.size and t >= schedule[next_snapshot] - 1e-12:
                        next_snapshot += 1
                recorder.record(t, state)
                bar.update(t, dt, limit, recorder.records.latest_scour_depth)
                now = clock.perf_counter()
                if stop.signal_name:
                    checkpoint(wall_before + now - started)
                    status = "interrupted"
                    message = (f"interrupted by {stop.signal_name} at t = {t:.6g} s (step "
                               f"{step}); checkpoint written to {checkpoint_dir}, continue "
                               f"with --resume")
                    break
                if now - last_checkpoint >= checkpoint_every:
                    checkpoint(wall_before + now - started)
                    last_checkpoint = now
        except (UnstableRun, NeighbourOverflow) as error:
            status = "unstable"
            message = (f"run unstable at t = {t:.6g} s (step {step}): {error}; the last good "
                       f"checkpoint is kept in {checkpoint_dir}")
        finally:
            bar.close()
            wall = wall_before + clock.perf_counter() - started
            if status != "complete":
                log.write({"step": step, "t": t, "event": status, "message": message})
            log.close()
            snapshots.finish(status, {"wall_time_s": wall, "steps": step, "message": message})
            recorder.records.write(records_partial, {**attrs, "message": message}, status)
            if status == "complete":
                records_partial.replace(out_dir / "records.h5")
    return RunSummary(status, step, t, wall, state.n, message)
