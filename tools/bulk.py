#!/usr/bin/env python3
"""Bulk primitive sets for Penumbra scenes: NumPy .npy columns, one row per shape.

As a module:
    import bulk
    bulk.write_set("forest", "cone", base=B, top=T, base_radius=RB, top_radius=RT,
                   materials=["bark", "leaf"], material_index=I)   # returns the scene object
    M = bulk.instance_matrices(translate=P, linear=bulk.rotation([0, 1, 0], yaw) * s[:, None, None])
    bulk.write_instances("forest", "tree", M)                      # an instance_set object
As a tool:
    tools/bulk.py from-json SCENE.json OUT_FOLDER
        rewrites SCENE.json with every cone, cylinder, sphere and disk object turned into one
        <shape>_set per shape type and every instance given by a matrix into one instance_set
        per prototype (columns in OUT_FOLDER, the scene as OUT_FOLDER/scene.json; mesh paths
        made absolute). The set renders bit-identically to the objects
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


def rotation(axis, degrees):
    """Rotation matrices (N, 3, 3) by `degrees` (N,) about `axis` (3,) or (N, 3), right-handed,
    as the scene format's transform.rotate (Rodrigues' formula)."""
    degrees = np.atleast_1d(np.asarray(degrees, dtype=np.float64))
    axis = np.broadcast_to(np.asarray(axis, dtype=np.float64), degrees.shape + (3,))
    k = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    theta = np.radians(degrees)[:, None, None]
    K = np.zeros(degrees.shape + (3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)


def instance_matrices(translate, linear=None):
    """The (N, 12) rows (M | t) of an instance_set from translations (N, 3) and linear parts
    (N, 3, 3) (identity when None)."""
    t = np.asarray(translate, dtype=np.float64).reshape(-1, 3)
    m = np.broadcast_to(np.eye(3), (len(t), 3, 3)) if linear is None else np.asarray(linear, dtype=np.float64)
    if m.shape != (len(t), 3, 3):
        raise ValueError(f"linear parts of shape {m.shape}, wanted {(len(t), 3, 3)}")
    return np.concatenate([m, t[:, :, None]], axis=2).reshape(-1, 12)


def write_instances(folder, prototype, matrices, prefix=None):
    """Writes the (N, 12) float32 matrix column of an instance_set of `prototype` into `folder`
    and returns its scene object (path relative to the folder's parent)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{prefix or prototype}_matrix.npy"
    np.save(path, np.ascontiguousarray(np.asarray(matrices).reshape(-1, 12), dtype="<f4"))
    return {"type": "instance_set", "prototype": prototype, "matrix": os.path.join(folder.name, path.name)}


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
    kept, groups, placements = [], {}, {}
    for obj in scene.get("objects", []):
        shape = obj.get("type")
        # One set per shape type and cap setting, one instance_set per prototype (of instances
        # given by matrix, whose floats the set keeps exactly); other objects stay as they are.
        if shape in COLUMNS and set(obj) <= set(COLUMNS[shape]) | {"type", "material", "caps"}:
            groups.setdefault((shape, obj.get("caps", True)), []).append(obj)
        elif shape == "instance" and set(obj) <= {"type", "prototype", "matrix"}:
            placements.setdefault(obj["prototype"], []).append(obj.get("matrix", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]))
        else:
            kept.append(obj)
    def absolute(obj):
        return dict(obj, file=str((base / obj["file"]).resolve())) if obj.get("type") == "mesh" else obj
    kept = [absolute(o) for o in kept]
    for prototype in scene.get("prototypes", {}).values():
        prototype["objects"] = [absolute(o) for o in prototype.get("objects", [])]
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
    for i, (prototype, rows) in enumerate(placements.items()):
        sets.append(write_instances(out / "columns", prototype, rows, prefix=f"instances{i}"))
    scene["objects"] = kept + sets
    (out / "scene.json").write_text(json.dumps(scene, indent=1))
    return out / "scene.json"


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] != "from-json":
        sys.exit(__doc__)
    print(from_json(sys.argv[2], sys.argv[3]))
