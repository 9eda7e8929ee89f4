"""Rule run_sph: run one scene variant into its run directory, resuming a killed run.

    python -m scoursph.steps.run_sph SCENE.yaml OUT_DIR [--set key=value ...]
        [--checkpoint-dir DIR] [--resume]

Checkpoints go to DIR (the rule passes results/checkpoints/<scene>/<variant>, outside its
declared outputs, which Snakemake deletes when a job fails). A progress line goes to stdout
every few seconds of wall time. Exit status as ``scoursph run`` (0, 2, 3, 4).
"""
import argparse
import sys

from ..cli import EXIT_CODES
from ..io.checkpoints import CheckpointError
from ..run import run_scene
from ..scene import SceneError, load_scene


def run(scene_path, out_dir, overrides=(), progress=True, checkpoint_dir=None, resume=False):
    scene = load_scene(scene_path, overrides)
    return run_scene(scene, out_dir, progress=progress, checkpoint_dir=checkpoint_dir,
                     resume=resume)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("out_dir")
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--checkpoint-dir", default=None)
    parser.add_argument("--resume", action="store_true")
    args = parser.parse_args(argv)
    try:
        summary = run(args.scene, args.out_dir, args.set, checkpoint_dir=args.checkpoint_dir,
                      resume=args.resume)
    except (SceneError, CheckpointError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(summary)
    return EXIT_CODES[summary.status]


if __name__ == "__main__":
    sys.exit(main())
