"""Which code wrote an output: package version, git revision and a hash of the sources.

The package version comes from the installed metadata and the git revision from the
repository around the sources; neither says whether the sources that actually run differ
from a release or a commit (an editable install may carry another version's metadata, a
working tree uncommitted changes, an installed copy no git at all). The SHA-256 of the
package's own ``.py`` files (those of the ``scoursph`` package that is imported, in path
order, each as its relative path and its bytes) does: it is the same for the same sources
wherever they sit and changes with any edit, committed or not. Compiled caches
(``__pycache__``, numba's) and package data are not hashed.
"""
import hashlib
import subprocess
from functools import cache
from pathlib import Path

from .. import __version__

PACKAGE_ROOT = Path(__file__).resolve().parents[1]      # src/scoursph
HASH_DIGITS = 12                                          # of the source hash, in messages


def git_revision() -> str:
    """Short git revision of the repository around the package sources; "" outside git."""
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, cwd=PACKAGE_ROOT, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def source_hash(root=PACKAGE_ROOT) -> str:
    """SHA-256 (hex) of the ``.py`` files under root: relative path and bytes of each, in
    path order, each field preceded by its length (so that no two trees give the same
    stream)."""
    root = Path(root)
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        for field in (path.relative_to(root).as_posix().encode(), path.read_bytes()):
            digest.update(len(field).to_bytes(8, "little"))
            digest.update(field)
    return digest.hexdigest()


@cache
def code_version() -> dict:
    """The code of this process: package_version, git_revision, source_sha256. Taken once,
    at the first call: the code a process runs is the code it loaded."""
    return {"package_version": __version__, "git_revision": git_revision(),
            "source_sha256": source_hash()}


def describe_code_version(version: dict) -> str:
    """One line naming a ``code_version``: version, git revision, start of the source hash."""
    return (f"scoursph {version.get('package_version', '?')} "
            f"(git {version.get('git_revision') or 'unknown'}, "
            f"sources {version.get('source_sha256', '?')[:HASH_DIGITS]})")
