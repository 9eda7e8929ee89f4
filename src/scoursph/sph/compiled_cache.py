"""Keep numba's on-disk cache of the solver consistent with its source.

numba invalidates a cached function when its own source file changes, but not when a
function it inlines or calls from another file changes (``inline="always"`` helpers such as
``turbulence.turbulence_rates`` are compiled into ``forces.force_sweep``). A cache written
before such a change then runs the old code. Measured: a rigid k-epsilon channel
(``channel_rigid_loglaw_start.yaml``, dx = 12.5 mm, 2 000 steps) had k = 8.0e-4 m^2/s^2 at
the first row with the cache of a working copy and 2.58e-2 m^2/s^2 with every function
compiled anew; its dk had lost the production term. The cache written by a clean compile
gives the clean result in the next process too.

So the cache of every compiled function of the project is one unit: ``clear_if_stale``
hashes every source file of the packages that hold them (``sph`` and ``post``, whose grid
and probe sums inline the kernel) and, where the hash differs from the one stored beside a
package's cache, deletes that package's cached functions (``*.nbi``, ``*.nbc``) and stores
the new hash. A process that finds them gone compiles anew (about a minute) and refills the
cache.
"""
import hashlib
import os
from pathlib import Path

STAMP_NAME = "scoursph_compiled_source.sha1"
PACKAGES = (Path(__file__).resolve().parent, Path(__file__).resolve().parents[1] / "post")


def source_hash(packages=PACKAGES) -> str:
    """SHA-1 of the names and contents of the packages' .py files."""
    digest = hashlib.sha1()
    for package in packages:
        for path in sorted(package.glob("*.py")):
            digest.update(f"{package.name}/{path.name}".encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()


def cache_directory(package: Path) -> Path | None:
    """Where numba caches this package's functions: the first of its cache locators that
    applies to a file of the package, as numba itself chooses (None if none does)."""
    from numba.core import caching

    def probe():
        pass

    for locator_class in caching.CacheImpl._locator_classes:
        locator = locator_class.from_function(probe, str(package / "__init__.py"))
        if locator is not None:
            return Path(locator.get_cache_path())
    return None


def clear_if_stale(packages=PACKAGES) -> list:
    """Delete the cached functions of each package unless the stamp beside its cache holds
    the packages' source hash; returns the cache directories it cleared. Never fails: a
    cache that cannot be read or written is left to numba."""
    cleared = []
    try:
        current = source_hash(packages)
        for package in packages:
            directory = cache_directory(package)
            if directory is not None and clear_directory(directory, current):
                cleared.append(directory)
    except (OSError, ImportError, AttributeError):
        pass
    return cleared


def clear_directory(directory: Path, current: str) -> bool:
    """Delete the ``*.nbi`` and ``*.nbc`` files in ``directory`` and store ``current`` as
    its stamp, unless the stamp already holds it; True if it deleted."""
    stamp = directory / STAMP_NAME
    if stamp.exists() and stamp.read_text().strip() == current:
        return False
    directory.mkdir(parents=True, exist_ok=True)
    for cached in list(directory.glob("*.nbi")) + list(directory.glob("*.nbc")):
        cached.unlink(missing_ok=True)
    temporary = directory / f"{STAMP_NAME}.{os.getpid()}"
    temporary.write_text(current + "\n")
    os.replace(temporary, stamp)
    return True
