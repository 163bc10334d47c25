"""The packages import one another in one direction only (DESIGN.md, data flow).

base (imports neither YADE nor dolfinx) <- capillary_law <- yade_scripts <- postprocess, and the
collapse solver isph_fenicsx beside capillary_law, on base alone. A module may import its own
package and the packages below it, never one above or beside it.
"""
import ast

from tests.conftest import ROOT

LAYERS = {"base": set(), "capillary_law": {"base"}, "isph_fenicsx": {"base"},
          "yade_scripts": {"base", "capillary_law"},
          "postprocess": {"base", "capillary_law", "yade_scripts"}}
SIMULATORS = ("yade", "dolfinx", "mpi4py", "petsc4py", "ufl")


def imported_modules(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module


def test_every_import_points_down():
    upward = []
    for package, allowed in LAYERS.items():
        for path in sorted((ROOT / package).rglob("*.py")):
            for module in imported_modules(path):
                top = module.split(".")[0]
                if top in LAYERS and top != package and top not in allowed:
                    upward.append(f"{path.relative_to(ROOT)} imports {module}")
    assert not upward, "\n".join(upward)


def test_the_bottom_package_imports_no_simulator():
    found = [f"{path.relative_to(ROOT)} imports {module}"
             for path in sorted((ROOT / "base").rglob("*.py"))
             for module in imported_modules(path) if module.split(".")[0] in SIMULATORS]
    assert not found, "\n".join(found)
