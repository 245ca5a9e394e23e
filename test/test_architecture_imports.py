"""The package's layers (docs/architecture.md): imports only go down, and the physics stays free of ROS, YAML and
the environment."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "ship_sim_ros"
LAYERS = {  # a module may import its own layer and those below it (a smaller number)
    "physics.common": 0, "physics.sea": 1, "physics.geometry": 2, "physics.vessel": 3, "physics.hydrodynamics": 4,
    "physics.roll_damping": 5, "physics.manoeuvring": 5, "physics.control": 6, "physics.dynamics": 7,
    "io": 8, "simulation": 9, "analysis": 10, "recording": 10, "runtime": 10, "nodes": 11, "launch": 12,
    "bench": 12, "precompile": 12, "cli": 13,
}
"""Folders of one rank (roll_damping and manoeuvring; analysis, recording and runtime) do not import each other."""


def _layer(module: str) -> str | None:
    name = module.removeprefix("ship_sim_ros.")
    for layer in sorted(LAYERS, key=len, reverse=True):
        if name == layer or name.startswith(layer + "."):
            return layer
    return None


def _modules() -> dict[str, ast.Module]:
    trees = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        trees[name] = (ast.parse(path.read_text()), path.name == "__init__.py")
    return trees


def _imports(name: str, tree: ast.Module, is_package: bool) -> set[str]:
    """Every module ``name`` imports, at the top or inside functions, as absolute names."""
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".") if is_package else name.split(".")[:-1]
                base = base[: len(base) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            found.add(module)
            found.update(f"{module}.{alias.name}" for alias in node.names)
    return found


def test_imports_only_go_down_the_layers():
    upward = []
    for name, (tree, is_package) in _modules().items():
        own = _layer(name)
        if own is None:
            continue
        for imported in _imports(name, tree, is_package):
            other = _layer(imported) if imported.startswith("ship_sim_ros.") else None
            if other is None or other == own:
                continue
            if LAYERS[other] >= LAYERS[own]:
                upward.append(f"{name} imports {imported} ({other} is not below {own})")
    assert not upward, "\n".join(sorted(set(upward)))


def test_physics_imports_no_ros_no_yaml_and_reads_no_environment():
    offenders = []
    for name, (tree, is_package) in _modules().items():
        if not name.startswith("ship_sim_ros.physics"):
            continue
        for imported in _imports(name, tree, is_package):
            if imported.split(".")[0] in ("rclpy", "yaml") or imported.startswith("ship_sim_ros.io"):
                offenders.append(f"{name} imports {imported}")
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr in ("environ", "getenv") \
                    and isinstance(node.value, ast.Name) and node.value.id == "os":
                offenders.append(f"{name} reads os.{node.attr} (line {node.lineno})")
    assert not offenders, "\n".join(offenders)
