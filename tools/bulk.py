#!/usr/bin/env python3
"""Bulk primitive sets for Penumbra scenes: NumPy .npy columns, one row per shape.

As a module:
    import bulk
    bulk.write_set("forest", "cone", base=B, top=T, base_radius=RB, top_radius=RT,
                   materials=["bark", "leaf"], material_index=I)   # returns the scene object
As a tool:
    tools/bulk.py from-json SCENE.json OUT_FOLDER
        rewrites SCENE.json with every cone, cylinder, sphere and disk object turned into one
        <shape>_set per shape type (columns in OUT_FOLDER, the scene as OUT_FOLDER/scene.json;
        mesh paths made absolute). The set renders bit-identically to the objects
        (tools/test_bulk_sets.sh checks it).

Columns: float32 where the renderer uses floats (the scene file's numbers become floats too,
so a number written in JSON and the same number in a float32 column are one value); shapes
(N, 3) for points and vectors, (N,) for numbers; material_index as uint32.
"""
import json
import os
import sys
from pathlib import Path

import numpy as np

# The columns of each set, as scenes/README.md documents them: name -> numbers per row.
COLUMNS = {
    "cone": {"base": 3, "top": 3, "base_radius": 1, "top_radius": 1},
    "cylinder": {"base": 3, "top": 3, "radius": 1},
    "sphere": {"center": 3, "radius": 1},
    "disk": {"center": 3, "normal": 3, "radius": 1},
}


def write_set(folder, shape, materials=None, material_index=None, material=None, caps=None, prefix=None, **columns):
    """Writes the .npy columns of a <shape>_set into `folder` and returns its scene object
    (paths relative to the folder's parent, i.e. for a scene file written beside `folder`)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    prefix = prefix or shape
    wanted = COLUMNS[shape]
    if set(columns) != set(wanted):
        raise ValueError(f"{shape}_set needs the columns {sorted(wanted)}, got {sorted(columns)}")
    rows = None
    obj = {"type": f"{shape}_set"}
    for name, width in wanted.items():
        a = np.ascontiguousarray(columns[name], dtype="<f4")
        a = a.reshape(-1, 3) if width == 3 else a.reshape(-1)
        if rows is not None and len(a) != rows:
            raise ValueError(f"column {name} has {len(a)} rows, the others {rows}")
        rows = len(a)
        path = folder / f"{prefix}_{name}.npy"
        np.save(path, a)
        obj[name] = os.path.join(folder.name, path.name)
    if materials is not None:
        path = folder / f"{prefix}_material_index.npy"
        np.save(path, np.ascontiguousarray(material_index, dtype="<u4").reshape(-1))
        obj["materials"] = list(materials)
        obj["material_index"] = os.path.join(folder.name, path.name)
    elif material is not None:
        obj["material"] = material
    if caps is not None:
        obj["caps"] = bool(caps)
    return obj


def read_scene(path):
    """A scene file as JSON (comments removed, strings kept)."""
    text, out, i = Path(path).read_text(), [], 0
    while i < len(text):
        c = text[i]
        if c == '"':
            j = i + 1
            while text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            i = text.find("\n", i) if text.find("\n", i) >= 0 else len(text)
        elif text.startswith("/*", i):
            i = text.index("*/", i) + 2
        else:
            out.append(c)
            i += 1
    return json.loads("".join(out))


def from_json(scene_path, out):
    scene = read_scene(scene_path)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    base = Path(scene_path).resolve().parent
    kept, groups = [], {}
    for obj in scene.get("objects", []):
        shape = obj.get("type")
        # One set per shape type and cap setting; objects the sets cannot take stay as they are.
        if shape in COLUMNS and set(obj) <= set(COLUMNS[shape]) | {"type", "material", "caps"}:
            groups.setdefault((shape, obj.get("caps", True)), []).append(obj)
        else:
            if obj.get("type") == "mesh":
                obj = dict(obj, file=str((base / obj["file"]).resolve()))
            kept.append(obj)
    sets = []
    for (shape, caps), objs in groups.items():
        names = sorted({o.get("material", "") for o in objs})
        columns = {k: [o[k] for o in objs] for k in COLUMNS[shape]}
        if names == [""]:
            material = {}
        elif "" in names:
            raise SystemExit(f"{scene_path}: {shape} objects with and without a material cannot share a set")
        else:
            material = {"materials": names, "material_index": [names.index(o["material"]) for o in objs]}
        capped = shape in ("cone", "cylinder")
        prefix = f"{shape}_{'caps' if caps else 'open'}" if capped else shape
        sets.append(write_set(out / "columns", shape, prefix=prefix, caps=caps if capped else None, **material, **columns))
    scene["objects"] = kept + sets
    (out / "scene.json").write_text(json.dumps(scene, indent=1))
    return out / "scene.json"


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] != "from-json":
        sys.exit(__doc__)
    print(from_json(sys.argv[2], sys.argv[3]))
