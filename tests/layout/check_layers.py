#!/usr/bin/env python3
"""The solver's folders are its libraries, and their dependencies run one way
(solver/CMakeLists.txt): a file may include only headers of its own folder and of the
folders below it. Checked here from the includes themselves, so that a header that
leaks (io evaluating a law, the scene reader reaching into the engine) fails a test
rather than waiting for a link error. Also: the fuzz target sees only core, model and
scene; and each folder's CMakeLists.txt links only what it may include."""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOLVER = ROOT / "solver"
# What each folder may include (itself and below).
BELOW = {
    "core": {"core"},
    "model": {"core", "model"},
    "scene": {"core", "model", "scene"},
    "engine": {"core", "model", "engine"},
    "analysis": {"core", "model", "engine", "analysis"},
    "io": {"core", "model", "engine", "analysis", "io"},
    "app": {"core", "model", "scene", "engine", "analysis", "io", "app"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def check(path, allowed, problems, local_ok=False):
    for name in INCLUDE.findall(path.read_text()):
        top = name.split("/")[0]
        if "/" not in name and local_ok:
            continue
        if "/" not in name:
            problems.append(f"{path.relative_to(ROOT)}: #include \"{name}\" names no folder")
        elif top in BELOW and top not in allowed:
            problems.append(
                f"{path.relative_to(ROOT)}: includes {name}, but {path.relative_to(SOLVER).parts[0]}"
                f" may include only {', '.join(sorted(allowed))}")


def main():
    problems = []
    folders = [p for p in SOLVER.iterdir() if p.is_dir()]
    unknown = [p.name for p in folders if p.name not in BELOW]
    if unknown:
        problems.append(f"solver/ has folders the layering does not know: {unknown}")
    for folder in folders:
        allowed = BELOW.get(folder.name, set())
        for path in sorted(folder.rglob("*.[ch]pp")):
            check(path, allowed, problems)
    for path in sorted((ROOT / "tests" / "fuzz").rglob("*.[ch]pp")):
        check(path, BELOW["scene"], problems, local_ok=True)
    # The libraries' links follow the same order.
    libs = {f"edem_{k}": k for k in BELOW}
    for folder in folders:
        cmake = folder / "CMakeLists.txt"
        if not cmake.exists():
            continue
        for lib in re.findall(r"\b(edem_[a-z]+)\b", " ".join(
                re.findall(r"target_link_libraries\(([^)]*)\)", cmake.read_text()))):
            if lib in libs and libs[lib] not in BELOW.get(folder.name, set()):
                problems.append(f"{cmake.relative_to(ROOT)} links {lib}, above {folder.name}")
    for p in problems:
        print(p)
    print(f"{len(problems)} layering problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
