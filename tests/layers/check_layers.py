#!/usr/bin/env python3
"""check_layers.py: the project's layering, checked from the source tree (ctest, label unit).

    check_layers.py includes      every #include of a module points down the layer table
                                  (or inside its own module), never up or sideways
    check_layers.py names         no registered plant's name and no plant output column is
                                  spelled in a string literal of the core or of study
    check_layers.py architecture  ARCHITECTURE.md's module table names, for each module, the
                                  same wallpush modules its CMake target links

Each check prints one line per fault (file:line and what it breaks) and a closing
'N passed, N failed' line; exit 1 on a fault. SOURCE_DIR defaults to the repository root.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]

# module -> (folder, CMake target, the modules it may include and link), bottom layer first.
# A module's tests may also use the modules of its layer and those below (LAYER).
MODULES = {
    "core": ("src", "wallpush_core", set()),
    "sliding": ("sliding", "wallpush_sliding", {"core"}),
    "sim2d": ("sim2d", "wallpush_sim2d", {"core", "sliding"}),
    "multibody": ("multibody", "wallpush_multibody", {"core"}),
    "spring3d": ("spring3d", "wallpush_spring3d", {"core", "multibody", "sliding"}),
    "logs": ("logs", "wallpush_logs", {"core"}),
    "sensors": ("sensors", "wallpush_sensors", {"core", "logs"}),
    "fit": ("fit", "wallpush_fit", {"core", "logs", "multibody"}),
    "study": ("study", "wallpush_study", {"core"}),
    "modules": ("modules", "wallpush_modules", {"core", "sliding", "sim2d", "multibody", "spring3d"}),
    "commands": ("commands", "wallpush_commands", {"core", "logs", "sensors", "fit", "study", "modules"}),
}
LIBRARIES = set(MODULES)
# What a module's tests may use beyond its layer: the logs' tests read back what the sensor
# model writes.
TEST_EXTRA = {"logs": {"sensors"}}
LAYER = {"core": 0, "sliding": 1, "sim2d": 2, "multibody": 1, "logs": 1, "study": 1, "spring3d": 2, "sensors": 2, "fit": 2,
         "modules": 3, "commands": 4}
# The top: the program and the Python package may use every library.
TOP = {"app": "app", "python": "python"}

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](wallpush/[^>"]+)[>"]')


def module_of_header(path: str):
    """The module a `wallpush/...` include belongs to: wallpush/<module>/... or the core."""
    parts = path.split("/")
    if len(parts) > 2 and parts[1] in LIBRARIES and parts[1] != "core":
        return parts[1]
    if len(parts) == 2 and parts[1].removesuffix(".hpp") in LIBRARIES:  # a module's umbrella header
        return parts[1].removesuffix(".hpp")
    return "core"


def module_of_file(rel: pathlib.Path):
    first = rel.parts[0]
    if first == "src":
        return "core"
    if first in LIBRARIES or first in TOP:
        return first
    if first == "tests" and len(rel.parts) > 2 and rel.parts[1] in LIBRARIES:
        return "tests/" + rel.parts[1]
    return None


def sources(root: pathlib.Path):
    for folder in [m[0] for m in MODULES.values()] + list(TOP.values()) + ["tests"]:
        base = root / folder
        for p in sorted(base.rglob("*")):
            if p.suffix in (".cpp", ".hpp", ".h", ".in") and "build" not in p.relative_to(root).parts[:1]:
                yield p


def check_includes(root: pathlib.Path):
    faults, files = [], 0
    for path in sources(root):
        rel = path.relative_to(root)
        owner = module_of_file(rel)
        if owner is None or owner in TOP:
            continue
        # A module's tests may use the module, what it may use, and the registered module list.
        if owner.startswith("tests/"):
            mod = owner.split("/")[1]
            allowed = ({m for m in MODULES if LAYER[m] <= LAYER[mod]} | {"modules"} | MODULES["modules"][2]
                       | TEST_EXTRA.get(mod, set()))
        else:
            mod = owner
            allowed = MODULES[mod][2] | {mod}
        files += 1
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = module_of_header(m.group(1))
            if target not in allowed:
                faults.append(f"{rel}:{n}: {owner} includes {m.group(1)} of module {target} "
                              f"(allowed: {', '.join(sorted(allowed))})")
    return files, faults


def string_literals(text: str):
    """(line, offset, literal) of every string literal outside comments (C++ sources)."""
    out, line, i, n = [], 1, 0, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            line += text.count("\n", i, j)
            i = j
        elif c == "'" and i + 2 < n and text[i - 1:i].isalnum() is False:
            j = i + 1
            while j < n and text[j] != "'":
                j += 2 if text[j] == "\\" else 1
            i = j + 1
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append((line, i, text[i + 1:j]))
            line += text.count("\n", i, j)
            i = j + 1
        else:
            i += 1
    return out


def plant_vocabulary(root: pathlib.Path):
    """Names of the plants registered outside the core, and the output columns and summary
    metrics they declare (the first string of each OutputSpec of their kExtraColumns and
    Metrics::kOutputs), read from the plant modules' sources."""
    names, columns = set(), set()
    for mod in ("sim2d", "multibody", "spring3d"):
        for p in (root / MODULES[mod][0]).rglob("*.[ch]pp"):
            text = p.read_text(errors="replace")
            for m in re.finditer(r'\bm\.name\s*=\s*"([a-z0-9_]+)"', text):
                names.add(m.group(1))
            for m in re.finditer(r'\b(?:kExtraColumns|kOutputs)\s*\{(.*?)\}\};', text, re.S):
                columns.update(re.findall(r'\{\s*"([a-z_0-9]+)"', m.group(1)))
    return names, columns


# A string literal used to find or compare a value: `== "x"`, `"x" ==`, `!= "x"`, or an argument
# of a lookup (find, rfind, at, count, starts_with, ends_with, a *_metric or *column* helper).
LOOKUP = re.compile(r'(?:[=!]=\s*$)|(?:\b(?:find|rfind|at|count|starts_with|ends_with|\w*metric\w*|\w*column\w*)'
                    r'\s*\((?:[^()]*,)?\s*$)')


def check_names(root: pathlib.Path):
    """A plant's name anywhere in a string literal, or a plant's output looked up or compared by
    its name, in the core or in study."""
    names, columns = plant_vocabulary(root)
    # The core's own module names (its plant and controllers, e.g. the controller "contact")
    # are the core's vocabulary, even where a plant names a column alike.
    for p in (root / "src").rglob("*.cpp"):
        columns -= set(re.findall(r'\bm\.name\s*=\s*"([a-z0-9_]+)"', p.read_text(errors="replace")))
    faults, files = [], 0
    for mod in ("core", "study"):
        for p in sorted((root / MODULES[mod][0]).rglob("*.[ch]pp")):
            files += 1
            text = p.read_text(errors="replace")
            for line, start, lit in string_literals(text):
                for word in re.findall(r"[a-z_0-9]+", lit):
                    if word in names:
                        faults.append(f"{p.relative_to(root)}:{line}: {mod} spells the plant name \"{word}\"")
                if lit in columns:
                    before = text[max(0, start - 80):start].split("\n")[-1]
                    after = text[start + len(lit) + 2:start + len(lit) + 8]
                    if LOOKUP.search(before) or re.match(r"\s*[=!]=", after):
                        faults.append(f"{p.relative_to(root)}:{line}: {mod} looks up the plant output \"{lit}\" by name")
    if not names or not columns:
        faults.append(f"found no plant names ({len(names)}) or outputs ({len(columns)}) to check against")
    return files, faults


def architecture_table(root: pathlib.Path):
    text = (root / "ARCHITECTURE.md").read_text()
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 4 or not line.startswith("|"):
            continue
        target = re.search(r"`wallpush::([a-z0-9]+)`", cells[2])
        if not target:
            continue
        deps = set(re.findall(r"\b(" + "|".join(sorted(LIBRARIES, key=len, reverse=True)) + r")\b", cells[3]))
        rows[target.group(1)] = deps
    return rows


def cmake_links(root: pathlib.Path, mod: str):
    folder, target, _ = MODULES[mod]
    text = (root / folder / "CMakeLists.txt").read_text()
    # wallpush_add_module(<name> ... PUBLIC ... PRIVATE ...) (cmake/wallpushInstall.cmake), or a
    # target_link_libraries of the target.
    m = (re.search(r"wallpush_add_module\(\s*" + target.removeprefix("wallpush_") + r"\b([^)]*)\)", text)
         or re.search(r"target_link_libraries\(\s*" + target + r"\b([^)]*)\)", text))
    if not m:
        return None
    return set(re.findall(r"wallpush::([a-z0-9]+)", m.group(1)))


def check_architecture(root: pathlib.Path):
    table = architecture_table(root)
    faults = []
    for mod, (_, _, allowed) in MODULES.items():
        links = cmake_links(root, mod)
        if links is None:
            faults.append(f"{MODULES[mod][0]}/CMakeLists.txt: no wallpush_add_module({mod} ...)")
            continue
        if not links <= allowed:
            faults.append(f"{MODULES[mod][0]}/CMakeLists.txt: {mod} links {sorted(links - allowed)} above or beside it")
        if mod not in table:
            faults.append(f"ARCHITECTURE.md: the module table has no row for wallpush::{mod}")
        elif table[mod] - {mod} != links:
            faults.append(f"ARCHITECTURE.md: wallpush::{mod} depends on {sorted(table[mod] - {mod})}, "
                          f"its CMake target links {sorted(links)}")
    return len(MODULES), faults


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("includes", "names", "architecture"):
        sys.exit(__doc__)
    root = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT
    checked, faults = {"includes": check_includes, "names": check_names,
                       "architecture": check_architecture}[sys.argv[1]](root)
    for f in faults:
        print(f)
    print(f"{checked - min(checked, len(faults))} passed, {len(faults)} failed")
    sys.exit(1 if faults else 0)


if __name__ == "__main__":
    main()
