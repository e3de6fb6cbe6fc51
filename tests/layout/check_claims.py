#!/usr/bin/env python3
"""Every test the README and docs/ name exists, and every absolute they state names a test.

The docs hold the tool to its word by naming, beside each claim, the test that asserts it
(`Suite.Name`, `Suite.*`, `Prefix/Suite.Name/param`, `.Name` after a `Suite.` in the same
paragraph, `tests/web/viewer.test.mjs` and a "quoted test name" after it, a ctest name such as
`cmake_consumer.*` or `layout.includes`). This check reads README.md, docs/*.md and
bench/results/claims.md (the audit table: its names only) and fails, at file:line, on a name no
test has:

  - gtest names from TEST/TEST_F/TEST_P/TYPED_TEST(Suite, Name) in tests/**/*.cpp, with
    INSTANTIATE_TEST_SUITE_P(Prefix, Suite, ...) for the Prefix/ form; a /param tail must
    occur somewhere in tests/ (a data file's name, a literal in a test source);
  - ctest names from add_test(NAME ...) in the CMake lists (a ${var} of a foreach expanded);
  - web tests from test('...') / describe('...') in tests/web/*.mjs (${...} and "..." match
    anything);
  - a backticked path under tests/ or bench/ must exist (globs allowed).

A paragraph or bullet that states an absolute ("identical", "exactly", "bit for bit", "byte for
byte", "no pixel", "maximum difference 0") but names no test and is not marked *measured* is a
failure too; one that says "every", "at most", "within" or "never" without either is printed as
a warning (those words are often not a claim about output).

Usage: check_claims.py ROOT          checks the docs of the tree at ROOT
       check_claims.py --self-test   checks that a wrong name and a bare absolute are caught
"""
import fnmatch
import glob
import os
import re
import sys
import tempfile

DOCS = ("README.md", "docs/*.md", "bench/results/claims.md")
NAMES_ONLY = {"bench/results/claims.md"}  # quotes the claims: its names are checked, not its words
TEST_MACRO = re.compile(
    r"\b(?:TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)")
INSTANTIATE = re.compile(r"\bINSTANTIATE_(?:TEST_SUITE_P|TYPED_TEST_SUITE_P)\s*\(\s*(\w+)\s*,\s*(\w+)")
ADD_TEST = re.compile(r"add_test\s*\(\s*NAME\s+(\S+)")
LABELS = re.compile(r"\bLABELS\s+\"?([\w;]+)")
CTEST_LABEL = re.compile(r"^ctest (?:[^`]* )?-L (\w+)")
FOREACH = re.compile(r"foreach\s*\(\s*(\w+)\s+([^)]*)\)")
# test('a' + 'b', ...): the name is the literals joined by +.
LITERAL = r"""(?:'(?:\\.|[^'\\])*'|"(?:\\.|[^"\\])*"|`(?:\\.|[^`\\])*`)"""
WEB_TEST = re.compile(r"\b(?:test|describe)\s*\(\s*(%s(?:\s*\+\s*%s)*)" % (LITERAL, LITERAL))
BACKTICK = re.compile(r"`([^`\n]+)`")
QUOTED = re.compile(r'"([^"\n]{4,})"')

# A gtest name: [Prefix/]Suite.Name[/param], Suite and Name CamelCase (globs allowed), or a
# suite glob (HostileServe*), or a continuation (.Name) of the paragraph's last suite.
GTEST = re.compile(r"^(?:([A-Z]\w*)/)?([A-Z][a-z][\w*]*)\.([A-Z*][\w*]*)(?:/([\w*]+))?$")
SUITE_GLOB = re.compile(r"^([A-Z][a-z][A-Za-z0-9]*\*)$")
CONTINUATION = re.compile(r"^\.([A-Z][\w*]*)$")
# A ctest name: lower-case words and a dot (layout.includes, cmake_consumer.*), not a file.
CTEST = re.compile(r"^[a-z][a-z0-9_]*(?:\.[a-z0-9_*]+)?$")
FILE_EXT = {"md", "json", "html", "js", "mjs", "frag", "vert", "png", "cpp", "h", "glsl", "sh",
            "py", "txt", "pfm", "f32", "entry", "direct", "file", "tmp", "in", "cmake", "spv"}
PATH = re.compile(r"^(tests|bench)/[\w./*-]*$")

HARD = re.compile(r"\b(identical|identically|exactly|bit for bit|bit-identical\w*|byte for byte|"
                  r"no pixel|maximum difference 0)\b", re.I)
SOFT = re.compile(r"\b(every|at most|within|never)\b", re.I)
MEASURED = re.compile(r"\*measured\*|bench/results/")


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def source_files(root, exts):
    for dirpath, dirs, names in os.walk(os.path.join(root, "tests")):
        dirs[:] = [d for d in dirs if d != "node_modules"]
        for name in sorted(names):
            if name.endswith(exts):
                yield os.path.join(dirpath, name)


def gtest_names(root):
    """({"Suite.Name"}, {"Prefix/Suite"}, text of every test source for /param tails)."""
    names, prefixed, texts = set(), set(), []
    for path in source_files(root, (".cpp", ".h")):
        text = read(path)
        texts.append(text)
        names.update(f"{s}.{n}" for s, n in TEST_MACRO.findall(text))
        prefixed.update(f"{p}/{s}" for p, s in INSTANTIATE.findall(text))
    return names, prefixed, "\n".join(texts)


def cmake_lists(root):
    """The project's CMakeLists.txt files: not build trees, node_modules or .git."""
    for dirpath, dirs, names in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith(("build", ".", "out"))
                         and d != "node_modules")
        if "CMakeLists.txt" in names:
            yield os.path.join(dirpath, "CMakeLists.txt")


def ctest_names(root):
    """(every add_test NAME in the CMake lists, each ${var} of a foreach expanded; every label)"""
    names, labels = set(), set()
    for path in cmake_lists(root):
        text = read(path)
        for found in LABELS.findall(text):
            labels.update(found.split(";"))
        loops = {v: items.split() for v, items in FOREACH.findall(text)}
        for name in ADD_TEST.findall(text):
            todo = [name]
            for var, items in loops.items():
                todo = [t.replace("${%s}" % var, i) for t in todo for i in items] \
                    if "${%s}" % var in name else todo
            names.update(re.sub(r"\$\{\w+\}", "*", t) for t in todo)
    return names, labels


def web_names(root):
    """{file: [test name patterns]} of tests/web/*.mjs."""
    out = {}
    for path in glob.glob(os.path.join(root, "tests", "web", "*.mjs")):
        pats = []
        for joined in WEB_TEST.findall(read(path)):
            name = "".join(lit[1:-1] for lit in re.findall(LITERAL, joined))
            name = re.sub(r"\$\{[^}]*\}", "\0", name.replace("\\'", "'"))
            pats.append(re.escape(name).replace("\0", ".*").replace("\\\0", ".*"))
        out[os.path.relpath(path, root)] = pats
    return out


def units(text):
    """(first line, [(line number, text)]) of each paragraph, bullet or table row; code skipped."""
    unit, out, fence = [], [], False
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            fence = not fence
            continue
        starts = re.match(r"^\s*(- |\d+\. |\||#)", line)
        if fence or not line.strip() or starts:
            if unit:
                out.append(unit)
            unit = []
        if not fence and line.strip():
            unit.append((number, line))
            if line.lstrip().startswith(("|", "#")):
                out.append(unit)
                unit = []
    if unit:
        out.append(unit)
    return out


class Checker:
    def __init__(self, root):
        self.root = root
        self.gtests, self.prefixed, self.sources = gtest_names(root)
        self.ctests, self.labels = ctest_names(root)
        self.web = web_names(root)
        self.data_names = "\n".join(
            name for d, _, names in os.walk(os.path.join(root, "tests")) if "node_modules" not in d
            for name in names)
        self.errors, self.warnings, self.checked = [], [], 0

    def gtest_exists(self, prefix, suite, name, param):
        pattern = f"{suite}.{name}"
        hits = fnmatch.filter(self.gtests, pattern)
        if prefix and hits:
            hits = [h for h in hits if f"{prefix}/{h.split('.')[0]}" in self.prefixed]
        if param and hits and "*" not in param:
            return param in self.sources or param in self.data_names.replace("-", "_")
        return bool(hits)

    def check_token(self, token, suite, where):
        """Checks one backticked token; returns the suite it names (for a later `.Name`)."""
        m = CTEST_LABEL.match(token)
        if m:
            self.checked += 1
            if m.group(1) not in self.labels:
                self.errors.append(f"{where}: error: no ctest label `{m.group(1)}`")
            return suite
        m = GTEST.match(token)
        if m:
            self.checked += 1
            if not self.gtest_exists(*m.groups()):
                self.errors.append(f"{where}: error: no test named `{token}`")
            return m.group(2)
        m = CONTINUATION.match(token)
        if m and suite:
            self.checked += 1
            if not self.gtest_exists(None, suite, m.group(1), None):
                self.errors.append(f"{where}: error: no test named `{suite}{token}`")
            return suite
        if SUITE_GLOB.match(token):
            self.checked += 1
            if not any(fnmatch.fnmatch(t.split(".")[0], token) for t in self.gtests):
                self.errors.append(f"{where}: error: no test suite matches `{token}`")
            return suite
        if CTEST.match(token) and token.split(".")[-1] not in FILE_EXT:
            prefix = token.split(".")[0]
            if "." in token and any(c.split(".")[0] == prefix for c in self.ctests) \
                    or token in self.ctests:
                self.checked += 1
                if not any(fnmatch.fnmatch(c, token) or fnmatch.fnmatch(token, c)
                           for c in self.ctests):
                    self.errors.append(f"{where}: error: no ctest named `{token}`")
            return suite
        if PATH.match(token.rstrip(".,;:")):
            path = token.rstrip(".,;:")
            if not glob.glob(os.path.join(self.root, path)):
                self.errors.append(f"{where}: error: `{path}` does not exist")
        return suite

    def check_web_quotes(self, text, where):
        """A "quoted" name after a tests/web/*.mjs file in the same unit is one of its tests."""
        for m in re.finditer(r"`(tests/web/[\w.]+\.mjs)`", text):
            rest = text[m.end():]
            nxt = re.search(r"`tests/web/", rest)
            rest = rest[:nxt.start()] if nxt else rest
            for quote in QUOTED.findall(rest):
                self.checked += 1
                pat = re.escape(quote).replace(re.escape("..."), ".*")
                if not any(re.search(pat, re.sub(r"\\(.)", r"\1", name)) or
                           re.fullmatch(name, quote) for name in self.web.get(m.group(1), [])):
                    self.errors.append(f'{where}: error: no test "{quote}" in {m.group(1)}')

    def check_file(self, rel):
        for unit in units(read(os.path.join(self.root, rel))):
            suite, names_test = None, False
            for number, line in unit:
                where = f"{rel}:{number}"
                before = self.checked
                for token in BACKTICK.findall(line):
                    suite = self.check_token(token.strip(), suite, where)
                names_test |= self.checked > before
            text = " ".join(line for _, line in unit)
            first = f"{rel}:{unit[0][0]}"
            before = self.checked
            self.check_web_quotes(text, first)
            names_test |= self.checked > before or bool(re.search(r"`tests/\w", text))
            if names_test or MEASURED.search(text) or text.lstrip().startswith("#") or \
                    rel in NAMES_ONLY:
                continue
            for number, line in unit:
                hard, soft = HARD.search(line), SOFT.search(line)
                if hard:
                    self.errors.append(f"{rel}:{number}: error: \"{hard.group(0)}\" names no test "
                                       "in its paragraph (name one, or mark it *measured*)")
                elif soft:
                    self.warnings.append(f"{rel}:{number}: warning: \"{soft.group(0)}\" names no "
                                         "test in its paragraph")

    def run(self):
        for pattern in DOCS:
            for path in sorted(glob.glob(os.path.join(self.root, pattern))):
                self.check_file(os.path.relpath(path, self.root))
        return self


def check(root, quiet_warnings=False):
    c = Checker(root).run()
    for w in c.warnings if not quiet_warnings else ():
        print(w)
    for e in c.errors:
        print(e)
    print(f"check_claims: {c.checked} test names checked, {len(c.errors)} errors, "
          f"{len(c.warnings)} warnings")
    return 1 if c.errors else 0


def self_test():
    """A wrong name, a wrong .continuation, a missing web test and a bare absolute fail."""
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "tests", "unit"))
        os.makedirs(os.path.join(root, "tests", "web"))
        os.makedirs(os.path.join(root, "docs"))
        with open(os.path.join(root, "tests", "unit", "a_test.cpp"), "w") as f:
            f.write("TEST(Suite, Real) {}\nTEST_F(Other,\n  Real) {}\n")
        with open(os.path.join(root, "tests", "web", "v.test.mjs"), "w") as f:
            f.write("test(`WebGL ${v}: draws`, async () => {});\n")
        with open(os.path.join(root, "tests", "CMakeLists.txt"), "w") as f:
            f.write("foreach(m a b)\n add_test(NAME cons.${m} COMMAND x)\nendforeach()\n"
                    "set_tests_properties(cons.a PROPERTIES LABELS \"c;d\")\n")
        good = ("Renders exactly (`Suite.Real`, `.Real`, `Other.*`, `cons.*`, `ctest -L d`).\n\n"
                'Also `tests/web/v.test.mjs`, "WebGL 2: draws".\n')
        cases = {"`Suite.Missing`": 1, "`Suite.Real`, `.Missing`": 1, "`cons.c`": 1, "`ctest -L e`": 1,
                 '`tests/web/v.test.mjs`, "no such"': 1, "`Nope*`": 1, "`tests/nothing.cpp`": 1,
                 "It is bit for bit the same.": 1, "It is the same in every frame.": 0}
        failed = []
        for text, want in [(good, 0)] + list(cases.items()):
            with open(os.path.join(root, "README.md"), "w") as f:
                f.write(text + "\n")
            got = len(Checker(root).run().errors)
            if got != want:
                failed.append(f"{text!r}: {got} errors, expected {want}")
    for f in failed:
        print(f"self-test: error: {f}")
    print("self-test:", "failed" if failed else "passed")
    return 1 if failed else 0


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        sys.exit(self_test())
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(check(sys.argv[1]))
