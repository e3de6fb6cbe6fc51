#!/usr/bin/env python3
"""Lists C++ functions longer than a limit (default 80 lines), longest first.

Usage: scripts/long_functions.py [--limit N] [--top K] [PATH...]   (default: the whole tree)
Exit status 1 when any function is over the limit. A function is a brace block opened after a
")" (with "const", "override", "-> T" and the like allowed between) outside any other function;
its length runs from the line its header starts on to its closing brace. Strings, characters
and comments are skipped, so braces inside them do not count.
"""
import os
import re
import sys

DIRS = ("tool", "runtime", "tests", "bench", "fuzz")
SKIP = ("tests/data", "tests/web/node_modules", "build")
NS = re.compile(r"\b(namespace|extern\s+\"C\")\b")
TYPE = re.compile(r"\b(class|struct|union|enum)\b[^()]*$")


def strip(text):
    """The text with comments, strings and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(first line, last line, header) of every outermost function in the file."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip(f.read())
    stack, found = [], []
    header_start, line = 0, 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        if c in ";{}":
            header = text[header_start:i]
            if c == "{":
                in_func = any(kind == "func" for kind, _ in stack)
                h = header.strip()
                lead = len(header) - len(header.lstrip())
                first = line - text[header_start + lead:i].count("\n")
                if in_func:
                    kind = "block"
                elif NS.search(h):
                    kind = "ns"
                elif TYPE.search(h):
                    kind = "type"
                elif ")" in h and "=" not in h.split(")")[-1]:
                    kind = "func"
                else:
                    kind = "block"
                stack.append((kind, (first, h)))
            elif c == "}" and stack:
                kind, (first, h) = stack.pop()
                if kind == "func":
                    found.append((first, line, " ".join(h.split())[:90]))
            header_start = i + 1
    return found


def sources(paths):
    for top in paths:
        if os.path.isfile(top):
            yield top
            continue
        for dirpath, dirnames, names in os.walk(top):
            dirnames[:] = [d for d in dirnames
                           if not os.path.join(dirpath, d).lstrip("./").startswith(SKIP)]
            for name in sorted(names):
                if name.endswith((".cpp", ".h", ".cc", ".hpp")):
                    yield os.path.join(dirpath, name)


def main(argv):
    limit, top, paths = 80, 20, []
    args = iter(argv[1:])
    for a in args:
        if a == "--limit":
            limit = int(next(args))
        elif a == "--top":
            top = int(next(args))
        else:
            paths.append(a)
    rows = []
    for path in sources(paths or [d for d in DIRS if os.path.isdir(d)]):
        for first, last, header in functions(path):
            rows.append((last - first + 1, f"{path}:{first}", header))
    rows.sort(reverse=True)
    over = [r for r in rows if r[0] > limit]
    for length, where, header in rows[:max(top, len(over))]:
        print(f"{length:5d}  {where}  {header}")
    print(f"{len(over)} functions over {limit} lines (of {len(rows)})")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
