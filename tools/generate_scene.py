#!/usr/bin/env python3
"""Deterministic large test scenes: a forest of analytic trees on a triangle terrain.

    tools/generate_scene.py SIZE OUT_FOLDER [--form json|bulk|both] [--seed N]

SIZE is one of
    S, M, L, XL   about 10^3, 10^5, 10^6, 10^7 primitives: a heightfield terrain of triangles
                  (a fifth of the budget) and trees of five analytic primitives each (a cylinder
                  trunk, two cones of foliage, a sphere and a disk beside it), on ~2-unit spacing;
    XL-I          the M forest as one prototype placed 10^4 times on a 100 x 100 grid
                  (instance_set): >= 10^9 primitives seen through instances;
    cones-L       10^6 capped cones alone (the load-and-build benchmark of issue 10).
Forms: `json` writes OUT_FOLDER/SIZE-json.json with one JSON object per analytic primitive;
`bulk` writes OUT_FOLDER/SIZE-bulk.json with cone_set, cylinder_set, sphere_set and disk_set
columns (.npy) in OUT_FOLDER/SIZE-columns/; both share the terrain mesh OUT_FOLDER/SIZE-terrain.obj.
The two forms describe the same primitives (float32 values written with 9 significant digits, so
they parse to the very same floats) and render identically. Everything is a function of --seed
(default 1): the same command writes the same bytes.

Needs numpy (tools/large_scene_bench.sh sets up .venv-tools with it).
"""
import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bulk  # noqa: E402  (tools/bulk.py: the .npy writer)

SIZES = {"S": 1_000, "M": 100_000, "L": 1_000_000, "XL": 10_000_000}
PRIMITIVES_PER_TREE = 5

MATERIALS = {
    "ground": {"type": "matte", "color": [0.36, 0.42, 0.25]},
    "bark": {"type": "matte", "color": {"texture": "wood", "scale": 8, "ring_frequency": 4,
                                        "colors": [[0.42, 0.28, 0.15], [0.25, 0.15, 0.08]]}},
    "leaves": {"type": "matte", "color": {"texture": "marble", "scale": 3, "turbulence": 0.7,
                                          "colors": [[0.18, 0.45, 0.15], [0.08, 0.25, 0.06]]}},
    "fruit": {"type": "plastic", "color": [0.7, 0.15, 0.1], "specular": 0.15, "exponent": 30},
    "litter": {"type": "matte", "color": [0.45, 0.35, 0.2]},
}


def height(x, z):
    """The terrain's height field (the mesh samples it; trees stand on it)."""
    return 0.6 * np.sin(0.11 * x) * np.cos(0.07 * z) + 0.25 * np.sin(0.37 * x + 0.5) * np.sin(0.29 * z)


def f32(a):
    """Values as the renderer will hold them, so both forms carry the same floats."""
    return np.asarray(a, dtype=np.float32)


def terrain(path, side, cells):
    """A cells x cells grid of quads (two triangles each) over [-side/2, side/2]^2, as OBJ."""
    xs = np.linspace(-side / 2, side / 2, cells + 1)
    x, z = np.meshgrid(xs, xs)
    y = height(x, z)
    vertices = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    i, j = np.meshgrid(np.arange(cells), np.arange(cells))
    a = (j * (cells + 1) + i).ravel() + 1  # OBJ counts from 1
    # Counter-clockwise seen from above (+y), so the outside faces up.
    faces = np.concatenate([np.stack([a, a + cells + 1, a + 1], 1), np.stack([a + 1, a + cells + 1, a + cells + 2], 1)])
    with open(path, "w") as out:
        out.write(f"# terrain: {cells}x{cells} cells, {len(faces)} triangles (tools/generate_scene.py)\n")
        np.savetxt(out, f32(vertices), fmt="v %.9g %.9g %.9g")
        np.savetxt(out, faces, fmt="f %d %d %d")
    return len(faces)


def forest(rng, trees, side):
    """Columns of every analytic primitive of `trees` trees scattered over the square."""
    x = rng.uniform(-side / 2, side / 2, trees)
    z = rng.uniform(-side / 2, side / 2, trees)
    s = rng.uniform(0.7, 1.3, trees)
    g = height(x, z) - 0.05  # a little into the ground, so no tree floats over a facet
    def at(dy, dx=0.0, dz=0.0):
        return np.stack([x + dx * s, g + dy * s, z + dz * s], axis=1)
    lean = rng.uniform(-0.15, 0.15, (trees, 2))
    sets = {
        "cylinder": {"base": at(0), "top": at(0.9), "radius": 0.08 * s},
        "cone": {"base": np.concatenate([at(0.5), at(1.1)]),
                 "top": np.concatenate([at(1.8, lean[:, 0], lean[:, 1]), at(2.5, lean[:, 0], lean[:, 1])]),
                 "base_radius": np.concatenate([0.65 * s, 0.48 * s]), "top_radius": np.zeros(2 * trees)},
        "sphere": {"center": at(0.2, 0.55, 0.2), "radius": 0.16 * s},
        "disk": {"center": at(0.06, -0.4, -0.3),
                 "normal": np.stack([lean[:, 0], np.ones(trees), lean[:, 1]], axis=1), "radius": 0.35 * s},
    }
    return {shape: {k: f32(v) for k, v in columns.items()} for shape, columns in sets.items()}


MATERIAL_OF = {"cylinder": "bark", "cone": "leaves", "sphere": "fruit", "disk": "litter"}


def objects_of(sets):
    """The primitives as one JSON object each (numbers as the float32 values, %.9g: exact)."""
    for shape, columns in sets.items():
        n = len(next(iter(columns.values())))
        keys = list(columns)
        for i in range(n):
            obj = {"type": shape}
            for k in keys:
                v = columns[k][i]
                obj[k] = [float(f"{c:.9g}") for c in v] if np.ndim(v) else float(f"{v:.9g}")
            obj["material"] = MATERIAL_OF[shape]
            yield obj


def scene_header(side, output):
    eye = side / 2
    return {
        "film": {"width": 640, "height": 360},
        "camera": {"position": [-0.32 * eye, 6.0, -0.32 * eye], "look_at": [0, 0.5, 0], "vfov": 50},
        "render": {"spp": 4},
        "output": {"path": output},
        "materials": MATERIALS,
        "lights": [
            {"type": "quad", "corner": [-0.25 * eye - 4, 60, -0.25 * eye - 4], "edge_u": [16, 0, 0], "edge_v": [0, 0, 16],
             "radiance": [30, 29, 26]},
        ],
    }


def write_json(path, header, objects):
    """A scene file written element by element (a 10^7-object file never sits in memory)."""
    with open(path, "w") as out:
        body = json.dumps(header, indent=1)[:-2]  # drop the closing "\n}"
        out.write(body + ',\n "objects": [\n')
        first = True
        for obj in objects:
            out.write(("  " if first else ",\n  ") + json.dumps(obj, separators=(",", ":")))
            first = False
        out.write("\n ]\n}\n")


def generate(size, folder, form, seed):
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    written = []
    if size == "cones-L":
        n = 1_000_000
        side = 2.0 * np.sqrt(n)
        x, z = rng.uniform(-side / 2, side / 2, n), rng.uniform(-side / 2, side / 2, n)
        r = rng.uniform(0.3, 0.8, n)
        sets = {"cone": {"base": f32(np.stack([x, np.zeros(n), z], 1)), "top": f32(np.stack([x, 1.5 + r, z], 1)),
                         "base_radius": f32(r), "top_radius": f32(0.3 * r)}}
        header = scene_header(side, "out/cones-L.exr")
        extra = [{"type": "quad", "corner": [-side / 2, 0, -side / 2], "edge_u": [0, 0, side], "edge_v": [side, 0, 0],
                  "material": "ground"}]
    else:
        base = "M" if size == "XL-I" else size
        total = SIZES[base]
        cells = max(4, int(np.sqrt(total / 5 / 2)))
        trees = max(1, (total - 2 * cells * cells) // PRIMITIVES_PER_TREE)
        side = 2.0 * np.sqrt(trees)
        sets = forest(rng, trees, side)
        mesh = f"{size}-terrain.obj"
        terrain(folder / mesh, side, cells)
        header = scene_header(side, f"out/{size}.exr")
        extra = [{"type": "mesh", "file": mesh, "material": "ground"}]
    if size == "XL-I":
        # The M forest is one tile; 100 x 100 tiles side by side (each its own copy, rotated by
        # quarter turns so neighbours differ).
        tile = side
        turns = rng.integers(0, 4, 10_000)
        ij = np.stack(np.meshgrid(np.arange(100), np.arange(100)), -1).reshape(-1, 2)
        translate = np.stack([(ij[:, 0] - 49.5) * tile, np.zeros(len(ij)), (ij[:, 1] - 49.5) * tile], 1)
        matrices = bulk.instance_matrices(translate, bulk.rotation([0, 1, 0], 90.0 * turns))
        columns = folder / f"{size}-columns"
        proto = list(extra)
        for shape, cols in sets.items():
            proto.append(bulk.write_set(columns, shape, material=MATERIAL_OF[shape], prefix=f"{size}-{shape}", **cols))
        header["camera"] = {"position": [-30.0, 25.0, -30.0], "look_at": [200.0, 0.0, 200.0], "vfov": 50}
        header["lights"][0]["corner"] = [-40, 200, -40]
        header["lights"][0]["edge_u"] = [80, 0, 0]
        header["lights"][0]["edge_v"] = [0, 0, 80]
        scene = dict(header, prototypes={"tile": {"objects": proto}},
                     objects=[bulk.write_instances(columns, "tile", matrices, prefix=f"{size}-tile")])
        path = folder / f"{size}-bulk.json"
        path.write_text(json.dumps(scene, indent=1))
        return [path]
    if form in ("json", "both"):
        path = folder / f"{size}-json.json"
        write_json(path, header, iter_chain(extra, objects_of(sets)))
        written.append(path)
    if form in ("bulk", "both"):
        columns = folder / f"{size}-columns"
        objs = list(extra)
        for shape, cols in sets.items():
            objs.append(bulk.write_set(columns, shape, material=MATERIAL_OF[shape], prefix=f"{size}-{shape}", **cols))
        path = folder / f"{size}-bulk.json"
        path.write_text(json.dumps(dict(header, objects=objs), indent=1))
        written.append(path)
    return written


def iter_chain(first, rest):
    yield from first
    yield from rest


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("size", choices=list(SIZES) + ["XL-I", "cones-L"])
    parser.add_argument("folder")
    parser.add_argument("--form", choices=["json", "bulk", "both"], default="both")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    for path in generate(args.size, args.folder, args.form, args.seed):
        print(path)


if __name__ == "__main__":
    main()
