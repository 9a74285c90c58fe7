"""The harness's import rules (harness/README.md): each folder imports only the folders below it, the four
consumers (evals, benches, figures, demo) never one another; no import cycles; no product module named like a
test."""
import ast

from amb_harness.support.paths import ROOT

PACKAGE = ROOT / "harness" / "amb_harness"
PRESENTATION = ("evals", "benches", "figures", "demo")
# The folders of harness/README.md's table, lowest first: a module imports only its own folder and lower ones.
LAYERS = {"support": 0, "sim": 1, "fixtures": 2, "runs": 3, "metrics": 4, "drawing": 5,
          **{name: 6 for name in PRESENTATION}, "commands": 7, "cli": 7, "__main__": 7}


def module_name(path):
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in PACKAGE.rglob("*.py")}


def imports_of(path):
    """Every amb_harness module the file imports, at its top or inside a function."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("amb_harness"):
            found.add(node.module)
            found.update(f"{node.module}.{a.name}" for a in node.names if f"{node.module}.{a.name}" in MODULES)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("amb_harness"))
    return {name for name in found if name in MODULES}


GRAPH = {name: imports_of(path) - {name} for name, path in MODULES.items()}


def presentation_package(name):
    parts = name.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in PRESENTATION else None


def test_presentation_packages_import_none_of_one_another():
    crossing = sorted(f"{name} imports {target}" for name, targets in GRAPH.items() for target in targets
                      if presentation_package(name) and presentation_package(target)
                      and presentation_package(target) != presentation_package(name))
    assert not crossing, "\n".join(crossing)


def layer(name):
    parts = name.split(".")
    return LAYERS[parts[1]] if len(parts) > 1 else -1


def test_each_folder_imports_only_its_own_and_the_folders_below_it():
    upward = sorted(f"{name} imports {target}" for name, targets in GRAPH.items() for target in targets
                    if layer(name) >= 0 and layer(target) > layer(name))
    assert not upward, "\n".join(upward)
    assert all(len(name.split(".")) == 1 or name.split(".")[1] in LAYERS for name in GRAPH), "a folder the table lacks"


def test_there_are_no_import_cycles():
    state, cycles = {}, []

    def visit(name, stack):
        state[name] = "open"
        stack.append(name)
        for target in sorted(GRAPH[name]):
            if state.get(target) == "open":
                cycles.append(" -> ".join(stack[stack.index(target):] + [target]))
            elif target not in state:
                visit(target, stack)
        stack.pop()
        state[name] = "done"

    for name in sorted(GRAPH):
        if name not in state:
            visit(name, [])
    assert not cycles, "\n".join(cycles)


def test_no_product_module_is_named_like_a_test():
    named = sorted(str(p.relative_to(PACKAGE)) for p in MODULES.values()
                   if p.stem.startswith("test_") or p.stem.endswith("_test"))
    assert not named, named


def test_the_rules_see_the_harness():
    # The checks above are only as good as the graph: it must hold the layers and their imports.
    assert {"amb_harness.evals.chain", "amb_harness.runs.chain", "amb_harness.support.executor"} <= set(GRAPH)
    assert "amb_harness.runs.chain" in GRAPH["amb_harness.evals.chain"]
