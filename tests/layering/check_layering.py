#!/usr/bin/python3
"""The layering rules of docs/ARCHITECTURE.md, checked on every #include of the source tree.

check_layering.py ROOT: exit 0 when every include respects the rules, 1 (listing each violation as
file:line) otherwise. The rules:
  - dependencies point one way: core <- render <- grasp <- viewer <- app; python/ (the Python
    module) may use every library and nothing includes it;
  - a physics engine's headers are included only in its backend folder core/physics/<engine>/
    (and in bench/); a backend includes nothing of another backend; nothing outside a backend
    includes the backend's own headers (engines are leaves behind core/physics/physics_engine.h).
"""
import pathlib
import re
import sys

LAYERS = ["core", "render", "grasp", "viewer", "app"]
ENGINES = {  # backend folder -> the engine library's include prefixes
    "bullet": ("btBulletDynamicsCommon.h", "btBulletCollisionCommon.h", "BulletDynamics/", "BulletCollision/", "LinearMath/"),
    "ode": ("ode/",),
    "mujoco": ("mujoco/",),
}
SOURCE_SUFFIXES = {".h", ".hpp", ".cc", ".cpp"}
# The fixture tree's files end in .fixture (e.g. uses_grasp.cc.fixture), so tools that scan the
# real sources for forbidden includes do not trip over its planted violations.
FIXTURE_SUFFIX = ".fixture"
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def backend_of(rel):
    parts = rel.parts
    if len(parts) >= 3 and parts[0] == "core" and parts[1] == "physics" and parts[2] in ENGINES:
        return parts[2]
    return None


def violations(root, rel, included):
    top = rel.parts[0]
    if top in LAYERS:
        head = included.split("/")[0]
        if head in LAYERS and LAYERS.index(head) > LAYERS.index(top):
            yield f"{top}/ may not include {head}/ (dependencies point core <- render <- grasp <- viewer <- app)"
    # python/ (the Python module) sits on top like app/: no library, and not app/, includes it.
    if included.startswith("python/") and top in LAYERS:
        yield "includes the Python module: python/ sits on top of every library, like app/"
    own = backend_of(rel)
    for engine, prefixes in ENGINES.items():
        if included.startswith(prefixes) and own != engine and top != "bench":
            yield f"engine header <{included}> outside core/physics/{engine}/ (and bench/)"
        # Tests of a backend may include its own files; nothing else may.
        if included.startswith(f"core/physics/{engine}/") and own != engine and top not in ("bench", "tests"):
            yield f"includes backend file {included}: engines are leaves, reached through the engine registry"


def is_source(p):
    name = p.name[: -len(FIXTURE_SUFFIX)] if p.name.endswith(FIXTURE_SUFFIX) else p.name
    return pathlib.Path(name).suffix in SOURCE_SUFFIXES


def source_files(root):
    fixture = root / "tests" / "layering" / "fixture"  # this checker's own test tree, full of violations
    for top in LAYERS + ["bench", "tests", "python"]:
        base = root / top
        if base.is_dir():
            for p in sorted(base.rglob("*")):
                if is_source(p) and p.is_file() and fixture not in p.parents:
                    yield p


def main(argv):
    root = pathlib.Path(argv[0] if argv else ".").resolve()
    found, checked = [], 0
    for path in source_files(root):
        rel = path.relative_to(root)
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            checked += 1
            found += [f"{rel}:{number}: {v}" for v in violations(root, rel, m.group(1))]
    for f in found:
        print(f)
    print(f"check_layering: {checked} includes checked, {len(found)} violations")
    return 1 if found or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
