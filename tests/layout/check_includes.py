#!/usr/bin/env python3
"""The floors of tool/ and runtime/: no include runs back up, and none forms a loop.

The rules are the "may use" column of the tree table in docs/architecture.md (the one place
they are written): a file in folder A may include a header of folder B only when B is A itself,
is named in A's "may use" cell, or is one such folder may use (the floors below, all the way
down). The allowed arrows between folders must form no loop, and
inside each folder no two files may use each other (foo.h/foo.cpp count as one file, so
"a.cpp includes b.h, b.cpp includes a.h" is a loop too).

Usage: check_includes.py ROOT      checks the tree at ROOT; errors as file:line: error: ...
       check_includes.py --self-test   checks that a back-up include and a loop are caught
"""
import os
import re
import sys
import tempfile

CODE_ROOTS = ("tool", "runtime")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
ROW = re.compile(r"^\|\s*`([a-z_/]+/)`\s*\|(.*)\|\s*$")

# Arrows that still run the wrong way, each with what removes it. An entry whose arrow is gone
# is an error too, so the list only shrinks.
KNOWN = set()


def folder_rules(root):
    """{folder: set of folders it may use} from docs/architecture.md's tree table."""
    rules = {}
    with open(os.path.join(root, "docs", "architecture.md"), encoding="utf-8") as f:
        for line in f:
            m = ROW.match(line)
            if not m:
                continue
            folder = m.group(1).rstrip("/")
            if not folder.startswith(CODE_ROOTS):
                continue
            cells = [c.strip() for c in m.group(2).split("|")]
            rules[folder] = {w.strip().strip("`") for w in cells[-1].split(",") if w.strip()}
    # "may use" names folders by their last part (core, scene, hosts) beside libraries (GLM):
    # the names that are not folders of the table are libraries.
    by_name = {f.split("/")[-1]: f for f in rules}
    return {f: {by_name[n] for n in uses if n in by_name} for f, uses in rules.items()}


def below(rules, folder):
    """Every folder `folder` may use: its "may use" cell and theirs, all the way down."""
    seen, todo = set(), list(rules.get(folder, ()))
    while todo:
        f = todo.pop()
        if f not in seen:
            seen.add(f)
            todo.extend(rules.get(f, ()))
    return seen


def code_files(root):
    for top in CODE_ROOTS:
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if name.endswith((".h", ".cpp", ".h.in")):
                    yield os.path.relpath(os.path.join(dirpath, name), root)


def include_target(include):
    """The repository path of `#include "include"` (headers are included by folder)."""
    return include if include.startswith("runtime/") else "tool/" + include


def find_loop(graph):
    """One loop of graph ({node: set of nodes}) as a list of nodes, or None."""
    state = {}

    def visit(node, path):
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state:
                loop = visit(nxt, path)
                if loop:
                    return loop
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            loop = visit(node, [])
            if loop:
                return loop
    return None


def check(root):
    errors = []
    rules = folder_rules(root)
    loop = find_loop(rules)
    if loop:
        errors.append("docs/architecture.md: error: the 'may use' rules form a loop: " +
                      " -> ".join(loop))
    stems = {}  # folder -> {stem: set of stems it includes}
    seen_known = set()
    for path in code_files(root):
        folder = os.path.dirname(path)
        if folder not in rules:
            errors.append(f"{path}:1: error: folder {folder}/ has no row in docs/architecture.md")
            continue
        allowed = below(rules, folder)
        stem = os.path.basename(path).split(".")[0]
        stems.setdefault(folder, {}).setdefault(stem, set())
        with open(os.path.join(root, path), encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m or "/" not in m.group(1):
                    continue
                target = include_target(m.group(1))
                to = os.path.dirname(target)
                if to == folder:
                    other = os.path.basename(target).split(".")[0]
                    if other != stem:
                        stems[folder][stem].add(other)
                elif to not in allowed:
                    if (path, m.group(1)) in KNOWN:
                        seen_known.add((path, m.group(1)))
                        continue
                    errors.append(f"{path}:{number}: error: {folder}/ may not use {to}/ "
                                  f"(#include \"{m.group(1)}\"; docs/architecture.md)")
    for path, include in sorted(KNOWN - seen_known):
        errors.append(f"{path}:1: error: the known back-up include \"{include}\" is gone: "
                      "take it off KNOWN in tests/layout/check_includes.py")
    for folder, graph in sorted(stems.items()):
        loop = find_loop(graph)
        if loop:
            errors.append(f"{folder}/: error: files use each other: " + " -> ".join(loop))
    return errors


def self_test():
    """A tree with one back-up include and one loop: both must be reported."""
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs"))
        with open(os.path.join(root, "docs", "architecture.md"), "w") as f:
            f.write("| folder | what | library | may use |\n|---|---|---|---|\n"
                    "| `runtime/` | x | y | GLM |\n| `tool/core/` | x | y | runtime |\n"
                    "| `tool/scene/` | x | y | core, runtime |\n")
        files = {
            "runtime/a.h": "",
            "tool/core/x.h": '#include "scene/s.h"\n',
            "tool/scene/s.h": '#include "core/x.h"\n#include "scene/t.h"\n',
            "tool/scene/t.cpp": '#include "scene/s.h"\n#include "runtime/a.h"\n',
        }
        for name, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(name)), exist_ok=True)
            with open(os.path.join(root, name), "w") as f:
                f.write(text)
        errors = [e for e in check(root) if "known back-up include" not in e]
    wanted = ["tool/core/x.h:1: error: tool/core/ may not use tool/scene/",
              "tool/scene/: error: files use each other: s -> t -> s"]
    for w in wanted:
        if not any(e.startswith(w) for e in errors):
            print(f"self-test: not reported: {w}\ngot: {errors}")
            return 1
    if len(errors) != len(wanted):
        print(f"self-test: unexpected errors: {errors}")
        return 1
    print("self-test: the back-up include and the loop were reported")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    errors = check(argv[1])
    for e in errors:
        print(e)
    if not errors:
        print("no include runs back up or forms a loop in tool/ and runtime/")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
