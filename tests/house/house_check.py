#!/usr/bin/env python3
"""The house's rules, checked on the source tree (docs/house.md).

  house_check.py SOURCE_DIR RULE     RULE: sizes | comments | headers | arrows | rooms

sizes:    no .cpp or .h under src/, include/ or web/ over 400 lines.
comments: no block of consecutive // comment lines over 10 lines there.
headers:  a header under include/phonglab/ is included from outside its own library (or by a
          public header); one beside its source is not (tests aside: they may include their room's
          private headers).
arrows:   every #include between libraries points down the order of docs/house.md.
rooms:    src/program is gone, and every file whose name says bench is in the bench's room.
self-test: each rule above, on a small tree made with one breach of it, finds that breach.
Prints each breach with its file and line; exits 1 if there is any, 0 if none.
"""
import os
import re
import sys

MAX_LINES = 400
MAX_COMMENT_LINES = 10
# The libraries and programs from the bottom up: a target may include the headers of its own rank
# and below, never above (src/CMakeLists.txt links them in this order).
RANK = {
    "phonglab_core": 0,
    "phonglab_gl": 1,
    "phonglab_controller": 1,
    "phonglab_headless": 2,
    "phonglab_viewer": 3,
    "phonglab_command_line": 3,
    "phonglab_bench": 4,
    "phonglab": 5,
    "phonglab_mesh_bench": 5,
    "phonglab_outline_band_bench": 5,
    "phonglab_web": 5,
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def sources(root):
    for top in ("src", "include", "web"):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if name.endswith((".cpp", ".h")):
                    yield os.path.relpath(os.path.join(folder, name), root)


def read_lines(root, path):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        return f.read().split("\n")


def targets(root):
    """Source file (from the root) -> the CMake target that compiles it, from the CMakeLists'
    add_library/add_executable/target_sources calls."""
    owner = {}
    call = re.compile(r"\b(add_library|add_executable|target_sources)\(\s*(\w+)([^)]*)\)", re.S)
    for cmake, base in (("src/CMakeLists.txt", "src"), ("web/CMakeLists.txt", "web")):
        text = re.sub(r"#[^\n]*", "", open(os.path.join(root, cmake), encoding="utf-8").read())
        for _, target, rest in call.findall(text):
            for word in rest.split():
                if word.endswith(".cpp"):
                    owner[os.path.normpath(os.path.join(base, word))] = target
    return owner


def header_source_folder(header):
    """include/phonglab/a/b/x.h -> src/a/b; src/a/b/x.h -> src/a/b; web/x.h -> web."""
    parts = header.split("/")
    if parts[0] == "include":
        return "/".join(["src"] + parts[2:-1])
    return "/".join(parts[:-1])


def library_of(path, owner):
    """The target a file belongs to: its own for a .cpp, the one of the .cpp of the same stem
    beside it for a header, else the one most of its folder's .cpp files belong to."""
    if path.endswith(".cpp"):
        return owner.get(path)
    folder = header_source_folder(path)
    stem = os.path.splitext(os.path.basename(path))[0]
    if os.path.join(folder, stem + ".cpp") in owner:
        return owner[os.path.join(folder, stem + ".cpp")]
    counts = {}
    for source, target in owner.items():
        if os.path.dirname(source) == folder:
            counts[target] = counts.get(target, 0) + 1
    return max(counts, key=counts.get) if counts else None


def resolve(root, includer, name):
    """Where a quoted include lands: beside the includer, from include/, or from src/."""
    for base in (os.path.dirname(includer), "include", "src"):
        candidate = os.path.normpath(os.path.join(base, name))
        if os.path.isfile(os.path.join(root, candidate)):
            return candidate
    return None


def includes(root, files):
    """(includer, line number, the header it includes) for every quoted include of a project header."""
    for path in files:
        for number, line in enumerate(read_lines(root, path), 1):
            match = INCLUDE.match(line)
            if match:
                header = resolve(root, path, match.group(1))
                if header and header.startswith(("src/", "include/", "web/")):
                    yield path, number, header


def check_sizes(root):
    for path in sources(root):
        count = len(read_lines(root, path)) - 1
        if count > MAX_LINES:
            yield f"{path}: {count} lines, over {MAX_LINES}"


def check_comments(root):
    for path in sources(root):
        run = 0
        for number, line in enumerate(read_lines(root, path) + [""], 1):
            if line.lstrip().startswith("//"):
                run += 1
                continue
            if run > MAX_COMMENT_LINES:
                yield f"{path}:{number - run}: a comment block of {run} lines, over {MAX_COMMENT_LINES}"
            run = 0


def check_headers(root):
    owner = targets(root)
    files = list(sources(root))
    tests = [os.path.relpath(os.path.join(f, n), root) for f, _, ns in os.walk(os.path.join(root, "tests"))
             for n in ns if n.endswith((".cpp", ".h"))]
    edges = list(includes(root, files))
    outside = {}  # header -> an includer in another library, or a public header that needs it
    for includer, number, header in edges:
        if library_of(includer, owner) != library_of(header, owner):
            outside.setdefault(header, f"{includer}:{number}")
    grown = True
    while grown:  # what a public header includes is public too: its includers see it
        grown = False
        for includer, number, header in edges:
            if includer in outside and includer.startswith("include/") and header not in outside:
                outside[header] = f"{includer}:{number}"
                grown = True
    for header in files:
        if not header.endswith(".h") or header.startswith("web/"):
            continue
        if header.startswith("include/") and header not in outside:
            used_by_tests = any(h == header for t in tests for _, _, h in includes(root, [t]))
            where = "only its tests include it" if used_by_tests else "nothing includes it"
            yield (f"{header}: public, but no other library includes it ({where}): "
                   f"it belongs beside its source in {header_source_folder(header)}/")
        if header.startswith("src/") and header in outside:
            yield (f"{header}: private, but {outside[header]} ({library_of(outside[header].split(':')[0], owner)}) "
                   f"includes it: it belongs in include/phonglab/{header_source_folder(header)[4:]}/")


def check_arrows(root):
    owner = targets(root)
    for includer, number, header in includes(root, list(sources(root))):
        mine, theirs = library_of(includer, owner), library_of(header, owner)
        if mine in RANK and theirs in RANK and RANK[theirs] > RANK[mine]:
            yield f"{includer}:{number}: {mine} includes {header} of {theirs}, above it"


def check_rooms(root):
    if os.path.exists(os.path.join(root, "src/program")):
        yield "src/program: still there"
    bench_rooms = ("src/app/cli/bench/", "include/phonglab/app/cli/bench/", "tests/app/cli/bench/")
    for folder, _, names in os.walk(root):
        rel = os.path.relpath(folder, root)
        if rel.startswith(("build", ".git")):
            continue
        for name in names:
            path = os.path.normpath(os.path.join(rel, name))
            if "bench" in name and name.endswith((".cpp", ".h")) and not path.startswith(bench_rooms):
                yield f"{path}: the bench's, outside its room (src/app/cli/bench/)"


def make_tree(root):
    """A tree with one breach of each rule: a long file, a long comment, a public header no one
    else includes, a private one another library includes, gl including the bench, a bench file
    in gl, and src/program."""
    files = {
        "src/CMakeLists.txt": "add_library(phonglab_core STATIC core/a.cpp)\n"
                              "add_library(phonglab_gl STATIC gl/g.cpp gl/bench_x.cpp)\n"
                              "add_library(phonglab_bench STATIC app/cli/bench/b.cpp)\n",
        "web/CMakeLists.txt": "",
        "src/core/a.cpp": "#include \"core/hidden.h\"\n" + "int a;\n" * (MAX_LINES + 1),
        "src/core/hidden.h": "// " * 1 + "\n",
        "include/phonglab/core/lonely.h": "\n".join(["// why"] * (MAX_COMMENT_LINES + 1)) + "\n",
        "src/gl/g.cpp": "#include \"core/hidden.h\"\n#include \"phonglab/app/cli/bench/b.h\"\n",
        "src/gl/bench_x.cpp": "",
        "src/app/cli/bench/b.cpp": "",
        "include/phonglab/app/cli/bench/b.h": "",
        "src/program/p.cpp": "",
    }
    for path, text in files.items():
        os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
        with open(os.path.join(root, path), "w", encoding="utf-8") as f:
            f.write(text)


def check_self_test(_root):
    import tempfile
    expected = {
        "sizes": "src/core/a.cpp: 402 lines",
        "comments": "include/phonglab/core/lonely.h:1: a comment block of 11 lines",
        "headers": "src/core/hidden.h: private, but src/gl/g.cpp:1",
        "arrows": "src/gl/g.cpp:2: phonglab_gl includes include/phonglab/app/cli/bench/b.h of phonglab_bench",
        "rooms": "src/gl/bench_x.cpp: the bench's, outside its room",
    }
    with tempfile.TemporaryDirectory() as root:
        make_tree(root)
        for rule, breach in expected.items():
            found = list(globals()["check_" + rule](root))
            if not any(line.startswith(breach) for line in found):
                yield f"self-test: {rule} did not find \"{breach}\" (it found: {found})"
        if not any("src/program" in line for line in check_rooms(root)):
            yield "self-test: rooms did not find src/program"


def main():
    rules = ("sizes", "comments", "headers", "arrows", "rooms", "self-test")
    if len(sys.argv) != 3 or sys.argv[2] not in rules:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root, rule = sys.argv[1], sys.argv[2]
    breaches = list(globals()["check_" + rule.replace("-", "_")](root))
    for breach in breaches:
        print(breach)
    print(f"house {rule}: {len(breaches)} breaches")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
