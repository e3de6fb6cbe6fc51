#!/usr/bin/env python3
"""The field self-test end to end, through the CLI (ctest -L field).

  field_test.py SHADERBAKE SOURCE_DIR hosts     each native host writes a record; report --field
                                                merges them into >= 4 renderer rows
  field_test.py SHADERBAKE SOURCE_DIR broken    a shader edited after the build and one the driver
                                                rejects are failure entries, not crashes
  field_test.py SHADERBAKE SOURCE_DIR records   hostile records are refused by report --field
"""
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile

EXE, SRC, WHAT = sys.argv[1], sys.argv[2], sys.argv[3]
SCHEMA = os.path.join(SRC, "schema", "field-record.schema.json")
AJV = os.path.join(SRC, "tests", "data", "runtime", "validate_manifest.js")


def run(args, env=None, ok=True):
    full = dict(os.environ)
    full.update(env or {})
    p = subprocess.run([EXE] + args, env=full, capture_output=True, text=True, timeout=300)
    if ok and p.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s%s" % (args, p.returncode, p.stdout, p.stderr))
    return p


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)
    print("ok: " + what)


def build(work):
    out = os.path.join(work, "v")
    # Mesa checks each variant in the self-test itself: the build skips its own check.
    run(["build", "lite", "-o", out, "-j", "2", "--references", "--no-driver-check"])
    return out


def schema_valid(files):
    """The records against the JSON Schema, where ajv is installed (npm ci in tests/data/runtime)."""
    if shutil.which("node") is None or subprocess.run(["node", AJV, "--probe"]).returncode != 0:
        print("note: ajv not installed; the C++ check (report --field) alone checks the records")
        return
    p = subprocess.run(["node", AJV, SCHEMA] + files, capture_output=True, text=True)
    check(p.returncode == 0, "every record is valid under schema/field-record.schema.json\n" +
          p.stdout + p.stderr)


# (file, --host, environment): each a host of its own on this machine.
HOSTS = [
    ("llvmpipe.json", "osmesa", {}),
    ("softpipe.json", "osmesa", {"GALLIUM_DRIVER": "softpipe"}),
    ("gl21.json", "osmesa", {"MESA_GL_VERSION_OVERRIDE": "2.1", "MESA_GLSL_VERSION_OVERRIDE": "120"}),
    ("gles3.json", "egl", {}),
    ("gles2.json", "egl", {"MESA_GLES_VERSION_OVERRIDE": "2.0"}),
]


def hosts(work):
    variants = build(work)
    records = os.path.join(work, "records")
    os.mkdir(records)
    for name, host, env in HOSTS:
        frames = "1" if "GALLIUM_DRIVER" in env else "3"  # softpipe: ~0.2 s a frame
        run(["selftest", variants, "--host", host, "--frames", frames, "-o",
             os.path.join(records, name)], env)
    # zink on lavapipe renders here through EGL only (OSMesa with zink crashes inside Mesa).
    xdg = os.path.join(work, "xdg")
    os.mkdir(xdg, 0o700)
    zink = run(["selftest", variants, "--host", "egl", "--frames", "1", "-o",
                os.path.join(records, "zink.json")],
               {"GALLIUM_DRIVER": "zink", "LIBGL_ALWAYS_SOFTWARE": "1", "XDG_RUNTIME_DIR": xdg},
               ok=False)
    print("zink: " + ("rendered" if zink.returncode == 0 else "no context: " + zink.stderr.strip()))
    files = sorted(os.path.join(records, f) for f in os.listdir(records))
    schema_valid(files)
    by_name = {os.path.basename(f): json.load(open(f)) for f in files}
    for name, record in by_name.items():
        ran = [v for v in record["variants"] if v["status"] == "ran"]
        check(len(ran) >= 1, name + ": at least one variant ran")
        check(all(v["status"] != "failed" for v in record["variants"]), name + ": nothing failed")
        for v in ran:
            check(len(v["views"]) == 6 and all("psnr_db" in view for view in v["views"]),
                  name + ": " + v["name"] + " has an error at each of lite's 6 views")
    # llvmpipe draws every target exactly like the raw master (docs/fidelity.md): its own pixels
    # against the references, on both APIs.
    for name in ("llvmpipe.json", "gles3.json", "gl21.json", "gles2.json"):
        for v in by_name[name]["variants"]:
            if v["status"] == "ran":
                check(all(view["max_diff"] == 0 for view in v["views"]),
                      name + ": " + v["name"] + " matches the reference exactly")
    # softpipe is not llvmpipe: its error is its own, measured, and small.
    soft = [v for v in by_name["softpipe.json"]["variants"] if v["status"] == "ran"]
    check(all(0 < view["max_diff"] <= 8 for v in soft for view in v["views"]),
          "softpipe's pixels differ from llvmpipe's reference, by at most 8/255")
    check(by_name["gles2.json"]["host"]["fragment_highp"]["precision_bits"] == 23,
          "GLES records carry the fragment precision formats")
    report = os.path.join(work, "report")
    run(["report", "--field", records, "--field-only", "-o", report])
    md = open(os.path.join(report, "report.md")).read()
    print(md)
    table = md.split("### lite on each renderer")[1]
    rows = [l for l in table.splitlines() if l.startswith("| ") and not l.startswith("| renderer")]
    # A row is a renderer at a context version (the label, less the record count).
    check(len(set(r.split(" |")[0][2:].rsplit(" (", 1)[0] for r in rows)) >= 4,
          ">= 4 distinct renderer rows")
    renderers = set(r["host"]["renderer"] for r in by_name.values())
    check(len(renderers) >= (3 if zink.returncode == 0 else 2),
          "distinct GL_RENDERER strings: " + ", ".join(sorted(renderers)))
    soft_row = [r for r in rows if r.startswith("| softpipe")][0]
    check(" dB, max " in soft_row, "softpipe's error column comes from its own pixels")
    html = open(os.path.join(report, "index.html")).read()
    check("<svg" in html and "lite on each renderer" in html, "the page has the plot and tables")


def set_file(variants, name, text):
    """Replaces a variant's fragment shader and, unlike an edit after the build, its manifest
    entry too: the driver, not the hash check, meets it."""
    path = os.path.join(variants, name)
    open(path, "w").write(text)
    manifest = os.path.join(variants, "manifest.json")
    doc = json.load(open(manifest))
    for v in doc["variants"]:
        if v["files"]["fragment"]["path"] == name:
            v["files"]["fragment"]["sha256"] = hashlib.sha256(text.encode()).hexdigest()
            v["files"]["fragment"]["bytes"] = len(text.encode())
    open(manifest, "w").write(json.dumps(doc, indent=2))


def broken(work):
    variants = build(work)
    with open(os.path.join(variants, "lite-glsl330.frag"), "a") as f:
        f.write("// edited after the build\n")
    set_file(variants, "lite-glsl120.frag",
             "#version 120\nvoid main() { gl_FragColor = undefined_thing; }\n")
    out = os.path.join(work, "broken.json")
    p = run(["selftest", variants, "--frames", "1", "-o", out])
    record = json.load(open(out))
    v = {x["name"]: x for x in record["variants"]}
    check(v["lite-glsl330"]["status"] == "failed" and
          v["lite-glsl330"]["failure"]["stage"] == "files" and
          "the manifest says" in v["lite-glsl330"]["failure"]["log"],
          "a shader edited after the build is a files failure saying what changed")
    check(v["lite-glsl120"]["status"] == "failed" and
          v["lite-glsl120"]["failure"]["stage"] == "compile" and
          "undefined_thing" in v["lite-glsl120"]["failure"]["log"],
          "a shader the driver rejects is a compile failure with the driver's log")
    check("lite-glsl120: failed at compile" in p.stderr, "the summary names the failures")
    schema_valid([out])
    records = os.path.join(work, "records")
    os.mkdir(records)
    shutil.copy(out, records)
    # A reference image changed after the build: the manifest is refused, as a texture would be.
    with open(os.path.join(variants, "references", "lite-front.png"), "ab") as f:
        f.write(b"x")
    p = run(["selftest", variants, "--frames", "1"], ok=False)
    check(p.returncode != 0 and "/references/" in p.stderr and not p.stdout,
          "a changed reference image is an error at its manifest entry: " + p.stderr.strip()[:200])
    report = os.path.join(work, "report")
    run(["report", "--field", records, "--field-only", "-o", report])
    md = open(os.path.join(report, "report.md")).read()
    check("**failed: files**" in md and "**failed: compile**" in md, "both show as failure cells")


def good_record(work):
    variants = build(work)
    out = os.path.join(work, "good.json")
    run(["selftest", variants, "--frames", "1", "-o", out])
    return json.load(open(out))


def records(work):
    good = good_record(work)
    cases = {
        "malformed": "{\"format\": \"shaderbake-field-record\", ",
        "not an object": "[1, 2, 3]",
        "oversized": json.dumps(dict(good, padding="x" * (1 << 20))),
    }

    def mutate(name, change):
        doc = json.loads(json.dumps(good))
        change(doc)
        cases[name] = json.dumps(doc)

    mutated = []

    def mutate(name, change):
        doc = json.loads(json.dumps(good))
        change(doc)
        cases[name] = json.dumps(doc)
        mutated.append(name)

    mutate("unknown member", lambda d: d.update(extra=1))
    mutate("wrong format", lambda d: d.update(format="something-else"))
    mutate("path in a variant name", lambda d: d["variants"][0].update(name="../../etc/passwd"))
    mutate("path in a scene name", lambda d: d["variants"][0].update(scene="a/b"))
    mutate("dot-dot view name", lambda d: d["variants"][0]["views"][0].update(name=".."))
    mutate("negative time", lambda d: d["variants"][0].update(compile_ms=-1))
    mutate("string time", lambda d: d["variants"][0].update(compile_ms="12"))
    mutate("unknown status", lambda d: d["variants"][0].update(status="great"))
    mutate("share above 1", lambda d: d["variants"][0]["views"][0].update(over_2_255=2))
    mutate("long renderer", lambda d: d["host"].update(renderer="r" * 1000))
    mutate("missing host", lambda d: d.pop("host"))
    mutate("bad extension name", lambda d: d["host"]["extensions"].update({"GL_x<script>": True}))
    mutate("bad sha256", lambda d: d["manifest"].update(sha256="../" * 21 + "a"))
    for name, text in cases.items():
        path = os.path.join(work, "hostile.json")
        open(path, "w").write(text)
        out = os.path.join(work, "out-" + name.replace(" ", "-"))
        p = run(["report", "--field", path, "--field-only", "-o", out], ok=False)
        check(p.returncode != 0 and "hostile.json" in p.stderr and "error" in p.stderr and
              not os.path.exists(os.path.join(out, "report.md")),
              "refused (" + name + "): " + p.stderr.strip().splitlines()[-1][:160])
        if name in mutated and shutil.which("node") is not None and \
                subprocess.run(["node", AJV, "--probe"]).returncode == 0:
            a = subprocess.run(["node", AJV, SCHEMA, path], capture_output=True, text=True)
            check(a.returncode == 1, "the JSON Schema refuses it too (" + name + ")")
    open(os.path.join(work, "good.json"), "w").write(json.dumps(good))
    run(["report", "--field", os.path.join(work, "good.json"), "--field-only", "-o",
         os.path.join(work, "out-good")])
    check(True, "the unchanged record is accepted")
    ship(work, good)


def ship(work, good):
    """The ship choice: the fastest variant whose every view has at most 1% of pixels over
    2/255; one a hair over loses to a slower one that matches."""
    for share, want in ((0.0101, "lite-glsl120"), (0.01, "lite-glsl330")):
        doc = json.loads(json.dumps(good))
        for v in doc["variants"]:
            for view in v.get("views", []):
                view["median_frame_ms"] = 1.0 if v["name"] == "lite-glsl330" else 5.0
                if v["name"] == "lite-glsl330":
                    view["over_2_255"] = share
        path = os.path.join(work, "ship.json")
        open(path, "w").write(json.dumps(doc))
        out = os.path.join(work, "ship-%s" % share)
        run(["report", "--field", path, "--field-only", "-o", out])
        md = open(os.path.join(out, "report.md")).read()
        section = md.split("### Which variant")[1].split("### lite on each renderer")[0]
        row = [l for l in section.splitlines() if l.startswith("| llvmpipe")]
        check(len(row) == 1 and ("| " + want + " |") in row[0],
              "share %.4f over 2/255 ships %s: %s" % (share, want, row))


with tempfile.TemporaryDirectory(prefix="sb-field-") as work:
    {"hosts": hosts, "broken": broken, "records": records}[WHAT](work)
