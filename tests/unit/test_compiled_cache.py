"""sph.compiled_cache: a source change anywhere in the compiled packages clears their numba
cache; an unchanged source keeps it."""
from scoursph.sph.compiled_cache import STAMP_NAME, cache_directory, clear_if_stale


def test_a_source_change_clears_the_cache_and_nothing_else_does(tmp_path):
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "helper.py").write_text("SCALE = 1.0\n")
    cache = cache_directory(package)
    assert cache == package / "__pycache__"          # numba's in-tree cache for this file
    assert clear_if_stale([package]) == [cache]      # no stamp yet: cleared, stamp written
    cached = [cache / "f-1.py311.nbi", cache / "f-1.py311.1.nbc"]
    for path in cached:
        path.write_bytes(b"compiled")
    assert clear_if_stale([package]) == []           # same source: the cache stays
    assert all(path.exists() for path in cached)
    # a change in a file without any compiled function (a constant read by compiled code)
    (package / "helper.py").write_text("SCALE = 2.0\n")
    assert clear_if_stale([package]) == [cache]
    assert not any(path.exists() for path in cached)
    assert (cache / STAMP_NAME).exists()
