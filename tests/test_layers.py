"""The package layers, checked on the source with ``ast`` (nothing is imported or run).

The layers (DESIGN.md, "The four packages and the flow of data"):

- ``dotfe`` imports nothing of ``cell``, ``coils`` or ``controller``;
- ``coils`` imports nothing of ``dotfe``, ``cell`` or ``controller``;
- ``cell`` may import ``coils`` and, of ``dotfe``, only the data modules (``DOTFE_DATA_MODULES``:
  the design, the surface and its file format, and units), never the FE solver;
- ``controller`` may import everything.

``dotfe.units`` holds the house rules of a configuration section (units, range checks, the
unit-tagged mapping) for dotfe, cell and controller; coils, which may import none of them, keeps
its own copy of the two small helpers its sections need (``coils.config``).

Every import counts: module level and inside function bodies, ``import x.y`` and
``from x import y``, relative imports resolved against the importing module. A second rule: no
private name (``_name``) is taken from another package, neither by ``from pkg.mod import _name``
nor by attribute access ``pkg.mod._name`` / ``alias._name`` on an imported module of another
package. Each violation is reported as ``file:line: message``.

The checker is proved on small fake trees with planted violations (each must be reported, and a
clean tree must report nothing), then run on the real tree.
"""
import ast
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("dotfe", "cell", "coils", "controller")
DOTFE_DATA_MODULES = ("dotfe.units", "dotfe.design", "dotfe.surface", "dotfe.surface_file")
# what each package may import of the OTHER packages (None: everything)
ALLOWED = {
    "dotfe": (),
    "coils": (),
    "cell": ("coils",) + DOTFE_DATA_MODULES,
    "controller": None,
}


def _private(name):
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _within(module, prefix):
    return module == prefix or module.startswith(prefix + ".")


def layer_allows(source_package, target_module):
    """Whether a module of ``source_package`` may import ``target_module`` (dotted)."""
    top = target_module.split(".")[0]
    if top not in PACKAGES or top == source_package:
        return True
    allowed = ALLOWED[source_package]
    return allowed is None or any(_within(target_module, a) for a in allowed)


def resolve_relative(module, is_package, level, name):
    """The absolute module of ``from <level dots><name> import ...`` inside ``module``."""
    if level == 0:
        return name
    parts = module.split(".")
    base = parts if is_package else parts[:-1]
    if level - 1 > len(base) - 1:
        raise ValueError(f"relative import beyond the top-level package in {module}")
    base = base[:len(base) - (level - 1)]
    return ".".join(base + ([name] if name else []))


def _modules(root):
    """(module name, is_package, path) of every .py file of the four packages under root."""
    for package in PACKAGES:
        for path in sorted((root / package).rglob("*.py")):
            parts = list(path.relative_to(root).with_suffix("").parts)
            is_package = parts[-1] == "__init__"
            if is_package:
                parts = parts[:-1]
            yield ".".join(parts), is_package, path


def _dotted(node):
    """'a.b.c' for the expression a.b.c (Names and Attributes only), else None."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name):
        return None
    parts.append(node.id)
    return ".".join(reversed(parts))


def check_layers(root):
    """Every layer violation and cross-package private name under root, as 'file:line: msg'."""
    root = Path(root)
    modules = {name for name, _, _ in _modules(root)}
    problems = []
    for module, is_package, path in _modules(root):
        package = module.split(".")[0]
        where = path.relative_to(root).as_posix()
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        bound = {}          # local name -> module of another package it refers to

        def report(node, message):
            problems.append(f"{where}:{node.lineno}: {message}")

        def check_import(node, target):
            if not layer_allows(package, target):
                report(node, f"{package} imports {target} (layers: {package} may not)")

        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    check_import(node, alias.name)
                    if alias.name.split(".")[0] in PACKAGES:
                        if alias.asname:
                            bound[alias.asname] = alias.name
                        else:           # import a.b.c binds a; a.b.c._x is caught by prefix
                            bound[alias.name.split(".")[0]] = alias.name.split(".")[0]
            elif isinstance(node, ast.ImportFrom):
                base = resolve_relative(module, is_package, node.level, node.module or "")
                if base.split(".")[0] not in PACKAGES:
                    continue
                for alias in node.names:
                    sub = f"{base}.{alias.name}"
                    target = sub if sub in modules else base
                    check_import(node, target)
                    other = target.split(".")[0] != package
                    if other and _private(alias.name):
                        report(node, f"private name {alias.name} taken from {base}")
                    if sub in modules:
                        bound[alias.asname or alias.name] = sub
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and _private(node.attr):
                owner = _dotted(node.value)
                if owner is None:
                    continue
                head, _, rest = owner.partition(".")
                if head not in bound:
                    continue
                target = bound[head] + ("." + rest if rest else "")
                if target.split(".")[0] != package:
                    report(node, f"private name {node.attr} taken from {target}")
    return sorted(set(problems), key=lambda p: (p.split(":")[0], int(p.split(":")[1]), p))


def _tree(root, files):
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
    for package in PACKAGES:
        (root / package).mkdir(exist_ok=True)
        (root / package / "__init__.py").touch()
    return root


CLEAN = {
    "dotfe/units.py": "MU0 = 1.0\ndef _check(x):\n    return x\n",
    "dotfe/design.py": "from dotfe.units import MU0\nfrom .units import _check\n",
    "dotfe/model.py": "import numpy as np\nfrom dotfe import design\n",
    "coils/config.py": "MU0 = 1.0\ndef _check(x):\n    return x\n",
    "coils/field.py": "from . import config\nfrom .config import _check\nimport numpy\n",
    "cell/sub/__init__.py": "",
    "cell/sub/deep.py": "from ..line import Line\nfrom .. import line\n",
    "cell/line.py": """\
        from coils.config import MU0
        from dotfe import surface_file, units
        from dotfe.surface import ResponseSurface
        import dotfe.design as design
        class Line:
            def f(self):
                import coils.field
                return coils.field.__name__, design.DotDesign
        """,
    "dotfe/surface.py": "class ResponseSurface:\n    pass\n",
    "dotfe/surface_file.py": "",
    "controller/cli.py": """\
        import dotfe.model
        from cell.line import Line
        from coils import config
        def main():
            from dotfe.design import DotDesign
            return config.MU0
        """,
}


def test_a_clean_fake_tree_reports_nothing(tmp_path):
    """Every import the layers allow, relative ones included: no report (the checker does not
    fail on everything)."""
    assert check_layers(_tree(tmp_path, CLEAN)) == []


def test_planted_upward_imports_are_reported(tmp_path):
    """The proof that the real-tree test can fail: each planted violation is named, file:line."""
    planted = dict(CLEAN)
    planted["dotfe/model.py"] = "import numpy as np\n\ndef f():\n    from cell.line import Line\n"
    planted["dotfe/loading.py"] = "import controller.cli\n"
    planted["coils/drive.py"] = "from dotfe.design import DotDesign\n"
    planted["coils/plots.py"] = "def g():\n    import cell.line as line\n"
    planted["coils/wire.py"] = "from dotfe.units import check\n"     # not even the house rules
    planted["cell/snap.py"] = "from dotfe import model\n"          # the solver: not allowed
    planted["cell/chambers.py"] = "x = 1\nfrom controller.config import load_config\n"
    got = check_layers(_tree(tmp_path, planted))
    assert got == [
        "cell/chambers.py:2: cell imports controller.config (layers: cell may not)",
        "cell/snap.py:1: cell imports dotfe.model (layers: cell may not)",
        "coils/drive.py:1: coils imports dotfe.design (layers: coils may not)",
        "coils/plots.py:2: coils imports cell.line (layers: coils may not)",
        "coils/wire.py:1: coils imports dotfe.units (layers: coils may not)",
        "dotfe/loading.py:1: dotfe imports controller.cli (layers: dotfe may not)",
        "dotfe/model.py:4: dotfe imports cell.line (layers: dotfe may not)",
    ]


def test_private_names_from_another_package_are_reported(tmp_path):
    planted = dict(CLEAN)
    planted["cell/dots.py"] = "from coils.config import _check\n"
    planted["cell/margins.py"] = """\
        import coils.config
        from coils import config as cc
        from dotfe import units

        def f():
            return coils.config._check(1) + cc._check(2) + units._check(3) + cc.__name__
        """
    planted["controller/plant.py"] = "from cell.line import _helper\n"
    got = check_layers(_tree(tmp_path, planted))
    assert got == [
        "cell/dots.py:1: private name _check taken from coils.config",
        "cell/margins.py:6: private name _check taken from coils.config",
        "cell/margins.py:6: private name _check taken from dotfe.units",
        "controller/plant.py:1: private name _helper taken from cell.line",
    ]


@pytest.mark.parametrize("module, is_package, level, name, want", [
    ("cell.sub.deep", False, 2, "line", "cell.line"),
    ("cell.sub.deep", False, 1, "", "cell.sub"),
    ("cell.sub", True, 1, "deep", "cell.sub.deep"),
    ("dotfe.model", False, 0, "cell.line", "cell.line"),
])
def test_relative_imports_resolve_like_python(module, is_package, level, name, want):
    """The same rule as importlib.util.resolve_name (checked against it)."""
    import importlib.util
    assert resolve_relative(module, is_package, level, name) == want
    if level:
        anchor = module if is_package else module.rpartition(".")[0]
        assert importlib.util.resolve_name("." * level + name, anchor) == want


def test_the_real_tree_keeps_its_layers():
    problems = check_layers(ROOT)
    assert not problems, "layer violations:\n" + "\n".join(problems)
