"""The import direction of DESIGN.md Sect. 1: the solver (``sph``) imports neither ``io``,
``post``, ``figures`` nor ``steps``. Reference: the rule itself; every import statement of every
module under src/scoursph/sph is read with ast, and the count of offending imports must be 0."""
import ast
from pathlib import Path

import scoursph

FORBIDDEN = ("io", "post", "figures", "steps")
SPH = Path(scoursph.__file__).parent / "sph"


def imported_packages(path: Path):
    """(line, top-level scoursph package) of each import in the module at path."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level == 2:                   # from ..post.depth import ...
                yield node.lineno, module.split(".")[0]
            elif node.level == 0 and module.startswith("scoursph."):
                yield node.lineno, module.split(".")[1]
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("scoursph."):
                    yield node.lineno, alias.name.split(".")[1]


def test_solver_imports_nothing_downstream_of_it():
    offending = [f"{path.name}:{line} imports scoursph.{package}"
                 for path in sorted(SPH.glob("*.py"))
                 for line, package in imported_packages(path) if package in FORBIDDEN]
    assert len(offending) == 0, offending
