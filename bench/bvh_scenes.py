#!/usr/bin/env python3
"""Benchmark scenes for the BVH (issue 14), kept out of the shipped variant matrix.

bench/bvh_scenes.py OUT_DIR writes, for each scene, NAME-flat.json ("acceleration": "none"),
NAME-bvh.json ("acceleration": "bvh", "geometry": "code": the hierarchy in constants) and
NAME-tex.json ("geometry": "texture": the hierarchy and the tables in a data texture):
  lattice100, lattice400, lattice1000  10x10 lattices of spheres 1, 4 and 10 high (diffuse,
                                       mirror, glass) on a plane
  ico80, ico1280, ico5120              an icosahedron subdivided 1, 3 and 4 times (triangles)
  soup100k                             100,000 seeded random small triangles (tex only: the
                                       code cannot carry them)
The scenes are the same on every run (no randomness), so results compare across runs.
"""
import json
import math
import random
import sys
from pathlib import Path

MATERIALS = {
    "red": {"type": "diffuse", "color": [0.8, 0.2, 0.15]},
    "blue": {"type": "diffuse", "color": [0.2, 0.3, 0.8]},
    "mirror": {"type": "mirror", "color": [0.9, 0.9, 0.92]},
    "glass": {"type": "glass", "ior": 1.5, "color": [0.96, 0.98, 1.0]},
    "floor": {"type": "diffuse", "color": [0.5, 0.55, 0.6]},
}
LIGHTS = [{"position": [10, 15, 10], "color": [0.8, 0.8, 0.8]},
          {"position": [-10, 12, 6], "color": [0.35, 0.3, 0.25]}]
SETTINGS = {"max_depth": {"value": 3}, "glow": {"value": False}}
FLOOR = {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}


def scene(name, objects, camera):
    return {"name": name, "camera": camera, "settings": SETTINGS, "materials": MATERIALS,
            "lights": LIGHTS, "objects": objects + [FLOOR]}


def lattice(height):
    kinds = ["red", "mirror", "blue", "glass"]
    objects = []
    for y in range(height):
        for x in range(10):
            for z in range(10):
                objects.append({"type": "sphere", "centre": [x - 4.5, 0.5 + y, z - 4.5],
                                "radius": 0.4, "material": kinds[(x + y + z) % 4]})
    eye = [9.0, 4.0 + height * 0.6, 12.0]
    return objects, {"position": eye, "target": [0, height * 0.4, 0]}


def icosphere(subdivisions):
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    norm = lambda v: tuple(c / math.sqrt(sum(x * x for x in v)) for c in v)
    tris = [tuple(norm(verts[i]) for i in f) for f in faces]
    for _ in range(subdivisions):
        out = []
        for a, b, c in tris:
            ab, bc, ca = (norm(tuple((p + q) / 2 for p, q in zip(u, v)))
                          for u, v in ((a, b), (b, c), (c, a)))
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = out
    objects = []
    for i, tri in enumerate(tris):
        vertices = [[round(2 * p[0], 6), round(2 * p[1] + 2.2, 6), round(2 * p[2], 6)] for p in tri]
        objects.append({"type": "triangle", "vertices": vertices,
                        "material": "red" if i % 2 else "blue"})
    return objects, {"position": [0, 3, 8], "target": [0, 2, 0]}


def soup(count, seed):
    rng = random.Random(seed)
    objects = []
    for i in range(count):
        x, y, z = rng.uniform(-6, 6), rng.uniform(0.2, 4.5), rng.uniform(-6, 6)
        s = rng.uniform(0.05, 0.25)
        objects.append({"type": "triangle",
                        "vertices": [[round(x, 4), round(y, 4), round(z, 4)],
                                     [round(x + s, 4), round(y, 4), round(z, 4)],
                                     [round(x, 4), round(y + s, 4), round(z + s, 4)]],
                        "material": ("red", "blue", "mirror")[i % 3]})
    return objects, {"position": [0, 3, 12], "target": [0, 2, 0]}


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        sys.exit("usage: bench/bvh_scenes.py OUT_DIR")
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    scenes = {f"lattice{100 * h}": lattice(h) for h in (1, 4, 10)}
    scenes.update({f"ico{20 * 4 ** k}": icosphere(k) for k in (1, 3, 4)})
    for name, (objects, camera) in scenes.items():
        for mode, accel, geometry in (("flat", "none", "code"), ("bvh", "bvh", "code"),
                                      ("tex", "bvh", "texture")):
            s = scene(f"{name}-{mode}", objects, camera)
            s["acceleration"] = accel
            s["geometry"] = geometry
            (out / f"{name}-{mode}.json").write_text(json.dumps(s) + "\n")
    objects, camera = soup(100000, 14)
    s = scene("soup100k-tex", objects, camera)
    s["geometry"] = "texture"
    (out / "soup100k-tex.json").write_text(json.dumps(s) + "\n")


if __name__ == "__main__":
    main()
