"""Command line: ``scoursph run SCENE.yaml --out DIR [--set key=value ...]`` and ``scoursph info``.

Exit codes: 0 success, 2 invalid scene or arguments, 3 the run went unstable, 4 interrupted
by SIGINT or SIGTERM (a checkpoint was written: rerun with --resume).
"""
import argparse
import os
import platform
import sys

from . import __version__

EXIT_CODES = {"complete": 0, "unstable": 3, "interrupted": 4}


def _info() -> int:
    import h5py
    import numba
    import numpy
    import xarray

    print(f"scoursph {__version__}")
    print(f"python {platform.python_version()} on {platform.platform()}")
    print(f"numpy {numpy.__version__}, numba {numba.__version__}, h5py {h5py.__version__}, "
          f"xarray {xarray.__version__}")
    print(f"numba threads: {numba.get_num_threads()} (set NUMBA_NUM_THREADS to change), "
          f"cpus: {os.cpu_count()}")
    return 0


def _run(args) -> int:
    from .io.checkpoints import CheckpointError
    from .run import run_scene
    from .scene import SceneError, load_scene

    try:
        scene = load_scene(args.scene, args.set or ())
    except SceneError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.threads:
        import numba
        numba.set_num_threads(args.threads)
    try:
        summary = run_scene(scene, args.out, progress=not args.quiet,
                            checkpoint_dir=args.checkpoint_dir, resume=args.resume)
    except CheckpointError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if summary.status != "complete":
        print(f"{'stopped' if summary.status == 'interrupted' else 'error'}: {summary.message}; "
              f"partial output kept in {args.out}", file=sys.stderr)
        return EXIT_CODES[summary.status]
    rate = summary.steps * summary.particles / max(summary.wall_time_s, 1e-9)
    print(f"{scene.name}: {summary.steps} steps to t = {summary.time:.4g} s in "
          f"{summary.wall_time_s:.1f} s wall ({rate / 1e6:.2f} M particle-steps/s), "
          f"output in {args.out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="scoursph", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"scoursph {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a scene file")
    run.add_argument("scene", help="scene YAML file (see config/scenes/)")
    run.add_argument("--out", required=True, help="run directory to write")
    run.add_argument("--set", action="append", metavar="KEY=VALUE",
                     help="override a scene key, e.g. --set resolution.dx=0.005 (repeatable)")
    run.add_argument("--threads", type=int, default=0, help="numba threads (default: all)")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument("--checkpoint-dir", default=None,
                     help="where checkpoints go (default: OUT/checkpoints)")
    run.add_argument("--resume", action="store_true",
                     help="continue from the newest checkpoint, if there is one")
    sub.add_parser("info", help="versions and threads")
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "info":
        return _info()
    return _run(args)


if __name__ == "__main__":
    sys.exit(main())
