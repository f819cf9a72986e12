#!/usr/bin/env python3
"""Export a Penumbra scene (format v1, scenes/README.md) to a Mitsuba 3 scene.

Penumbra and Mitsuba use the same radiometric units, so a matte scene exported here has the
same expected image in both renderers; tools/compare_mitsuba.py checks that per pixel.

    python3 tools/export_mitsuba.py SCENE.json OUT.xml [--spp N] [--seed N]

writes OUT.xml (Mitsuba 3 XML, for `mitsuba OUT.xml` and for the record) and, beside it, a
PLY file per cone (the side's mesh). In Python, `mitsuba_dict(scene_path, out_dir)` returns
the same scene as a dictionary for `mi.load_dict` (a Mitsuba variant must be set first).

The conversion first builds a neutral tree of plugin dictionaries whose values are plain
Python numbers, strings, nested plugins or the small value classes below; `write_xml` and
`to_load_dict` turn that one tree into XML or a load_dict dictionary, so both stay identical.

Mapping (Penumbra → Mitsuba):
  camera       perspective sensor, fov_axis "y", to_world from Mitsuba's look-at frame (its
               camera looks along +z with +x to the left, which puts Penumbra's right on
               the image's right: the image is not mirrored)
  film         hdrfilm, box rfilter (radius 0.5: Penumbra's one-pixel box), rgb float32;
               crop_window / pixel_bounds become Mitsuba's crop window
  matte        twosided(diffuse): Penumbra shades both sides of every surface
  quad         rectangle; Mitsuba's [-1,1]² z=0 rectangle (normal +z) mapped onto the quad
  quad light   rectangle with an area emitter (one-sided, on the side of edge_u × edge_v) and
               a black BSDF (Penumbra's lights do not reflect)
  point light  point emitter
  sphere       sphere;  disk: disk;  cylinder: open cylinder plus two disks when caps is true
  cone         side: a triangle mesh (PLY beside the XML, `cone_segments` = 2048 around, cut
               along the axis into rings, analytic vertex normals); caps: disks (exact)
  mesh         obj with the same transform; face_normals unless every face has normals
  render       direct integrator (emitter and BSDF sampling combined by MIS: the same
               expectation as Penumbra's direct lighting), independent sampler

Differences that remain: in Penumbra lights cast no shadows, in Mitsuba an emitter's
rectangle is an occluder. That matters only with several lights: in scenes/default.json the
quad light's rectangle shadows the point light on the wall in Mitsuba (about 1 % of the pixels
differ); with the point light removed the scene agrees. Only matte materials without textures
or bump mapping can be exported (anything else is an error).
"""
import argparse
import json
import math
import os
import sys
from xml.sax.saxutils import escape

import numpy as np

CAMERA_DEFAULTS = {"position": [0, 1.5, -6], "look_at": [0, 1, 0], "up": [0, 1, 0], "vfov": 40}
FILM_DEFAULTS = {"width": 640, "height": 480}
DEFAULT_MATERIAL = {"type": "matte", "color": 0.5}  # objects without "material"
DEFAULT_MATERIAL_ID = "mat__default"

# XML element of each Mitsuba plugin type the exporter emits.
PLUGIN_TAGS = {
    "scene": "scene", "direct": "integrator", "perspective": "sensor", "hdrfilm": "film",
    "box": "rfilter", "independent": "sampler", "twosided": "bsdf", "diffuse": "bsdf",
    "area": "emitter", "point": "emitter", "rectangle": "shape", "sphere": "shape",
    "cylinder": "shape", "disk": "shape", "obj": "shape", "ply": "shape",
}


class Rgb:
    """An RGB colour value."""

    def __init__(self, value):
        self.value = [float(c) for c in value]


class Point:
    """A 3D point value."""

    def __init__(self, value):
        self.value = [float(c) for c in value]


class Matrix:
    """A 4×4 to_world matrix (column vectors: p' = M·p)."""

    def __init__(self, value):
        self.value = np.asarray(value, dtype=float)


class File:
    """An absolute file path; XML stores it relative to the XML file's folder."""

    def __init__(self, path):
        self.path = os.path.abspath(path)


class Ref:
    """A reference to a top-level plugin by id."""

    def __init__(self, id_):
        self.id = id_


# ---------------------------------------------------------------------------------------------
# Reading Penumbra scenes


def strip_json_comments(text):
    """Remove // and /* */ comments outside JSON strings; keeps newlines (line numbers)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise ValueError("unterminated /* comment")
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j + 2]))
            i = j + 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def read_scene(path):
    """Parse a Penumbra scene file (JSON with comments) into a dictionary."""
    with open(path, encoding="utf-8") as f:
        return json.loads(strip_json_comments(f.read()))


# ---------------------------------------------------------------------------------------------
# Geometry helpers (numpy, double precision)


def normalize(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def orthonormal_frame(n):
    """A right-handed orthonormal basis (e1, e2, n̂) with n̂ = normalize(n)."""
    n = normalize(n)
    helper = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = normalize(np.cross(helper, n))
    return e1, np.cross(n, e1), n


def columns_matrix(x, y, z, origin):
    """The affine matrix whose columns map local x, y, z and the origin."""
    m = np.identity(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, z, origin
    return m


def scale_matrix(s):
    s = [s] * 3 if isinstance(s, (int, float)) else s
    return np.diag([float(s[0]), float(s[1]), float(s[2]), 1.0])


def rotation_matrix(axis, degrees):
    """Right-handed rotation about axis (Rodrigues), as Penumbra's Transform::rotate."""
    a = normalize(axis)
    t = math.radians(degrees)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    m = np.identity(4)
    m[:3, :3] = np.identity(3) * math.cos(t) + math.sin(t) * k + (1 - math.cos(t)) * np.outer(a, a)
    return m


def translation_matrix(t):
    m = np.identity(4)
    m[:3, 3] = t
    return m


def penumbra_transform(desc):
    """translate · rotate(s) · scale, as Penumbra's parseTransform."""
    rotation = np.identity(4)
    rotations = desc.get("rotate", [])
    for r in rotations if isinstance(rotations, list) else [rotations]:
        rotation = rotation_matrix(r["axis"], r["degrees"]) @ rotation
    return (translation_matrix(desc.get("translate", [0, 0, 0])) @ rotation
            @ scale_matrix(desc.get("scale", 1.0)))


def look_at_matrix(position, target, up):
    """Mitsuba's look_at frame: columns left = up × dir, up' = dir × left, dir, position."""
    d = normalize(np.subtract(target, position))
    left = normalize(np.cross(up, d))
    return columns_matrix(left, np.cross(d, left), d, position)


def parallelogram_matrix(corner, edge_u, edge_v):
    """Maps Mitsuba's rectangle [-1,1]², z=0 (normal +z) onto corner + [0,1]·edge_u + [0,1]·edge_v.

    The third column is normalize(edge_u × edge_v), so the rectangle's normal (transformed
    as a normal, by the inverse transpose) points along edge_u × edge_v.
    """
    u, v = np.asarray(edge_u, float), np.asarray(edge_v, float)
    return columns_matrix(u / 2, v / 2, normalize(np.cross(u, v)), np.asarray(corner, float) + (u + v) / 2)


def disk_matrix(center, normal, radius):
    """Maps Mitsuba's unit disk (z=0, normal +z) to the disk at center with that normal."""
    e1, e2, n = orthonormal_frame(normal)
    return columns_matrix(radius * e1, radius * e2, radius * n, center)


# ---------------------------------------------------------------------------------------------
# Cone frustum mesh


def frustum_side_mesh(base, top, base_radius, top_radius, segments, stacks):
    """The side of a cone frustum as triangles: (positions, normals, faces), counter-clockwise
    seen from outside, with analytic vertex normals (h·ρ̂ + (r_b − r_t)·â).

    The side is cut into `stacks` rings along the axis so that no triangle is a sliver
    spanning the whole height (their bounding boxes would overlap and slow every ray down);
    a triangle with an edge at a zero radius (the apex) is left out.
    """
    base, top = np.asarray(base, float), np.asarray(top, float)
    height = np.linalg.norm(top - base)
    e1, e2, axis = orthonormal_frame(top - base)
    theta = 2 * math.pi * np.arange(segments) / segments
    radial = np.outer(np.cos(theta), e1) + np.outer(np.sin(theta), e2)
    normal = normalize_rows(height * radial + (base_radius - top_radius) * axis)
    t = np.linspace(0.0, 1.0, stacks + 1)
    radius = base_radius + t * (top_radius - base_radius)
    positions = (base + t[:, None, None] * (top - base) + radius[:, None, None] * radial).reshape(-1, 3)
    normals = np.tile(normal, (stacks + 1, 1))
    i = np.arange(segments)
    faces = []
    for k in range(stacks):
        b0, b1 = k * segments + i, k * segments + (i + 1) % segments
        t0, t1 = b0 + segments, b1 + segments
        if radius[k] > 0:
            faces.append(np.stack([b0, b1, t1], axis=1))
        if radius[k + 1] > 0:
            faces.append(np.stack([b0, t1, t0], axis=1))
    return positions, normals, np.concatenate(faces)


def normalize_rows(a):
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def write_ply(path, positions, normals, faces):
    """A binary little-endian PLY with float positions and normals and int triangle indices."""
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(positions)}\n"
              "property float x\nproperty float y\nproperty float z\n"
              "property float nx\nproperty float ny\nproperty float nz\n"
              f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
    vertices = np.hstack([positions, normals]).astype("<f4")
    face_records = np.zeros(len(faces), dtype=[("n", "u1"), ("i", "<i4", 3)])
    face_records["n"], face_records["i"] = 3, faces
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(vertices.tobytes())
        f.write(face_records.tobytes())


# ---------------------------------------------------------------------------------------------
# Penumbra scene → neutral plugin tree


def rgb(color):
    if isinstance(color, dict):
        raise ValueError("textured colours cannot be exported")
    return Rgb([color] * 3 if isinstance(color, (int, float)) else color)


def material_plugin(name, desc):
    unsupported = set(desc) - {"type", "color"}
    if desc.get("type") != "matte" or unsupported:
        raise ValueError(f'material "{name}": only matte without bump mapping can be exported')
    return {"type": "twosided", "material": {"type": "diffuse", "reflectance": rgb(desc.get("color", 0.5))}}


def obj_has_all_normals(path):
    """True when every face of the OBJ gives a normal index for every vertex (v//n, v/t/n)."""
    with open(path, encoding="utf-8") as f:
        faces = [line.split()[1:] for line in f if line.startswith("f ")]
    return bool(faces) and all(len(tok.split("/")) == 3 and tok.split("/")[2] for face in faces for tok in face)


def cylinder_plugins(desc, bsdf):
    base, top, radius = desc["base"], desc["top"], float(desc["radius"])
    shapes = [{"type": "cylinder", "p0": Point(base), "p1": Point(top), "radius": radius, "bsdf": bsdf}]
    if desc.get("caps", True):
        axis = np.subtract(top, base)
        shapes += [{"type": "disk", "to_world": Matrix(disk_matrix(base, -axis, radius)), "bsdf": bsdf},
                   {"type": "disk", "to_world": Matrix(disk_matrix(top, axis, radius)), "bsdf": bsdf}]
    return shapes


def cone_plugins(desc, bsdf, ply_path, segments):
    """A cone frustum: its side as a PLY triangle mesh, its caps as (exact) disks."""
    base, top = np.asarray(desc["base"], float), np.asarray(desc["top"], float)
    base_radius, top_radius = float(desc["base_radius"]), float(desc["top_radius"])
    write_ply(ply_path, *frustum_side_mesh(base, top, base_radius, top_radius, segments,
                                           side_stacks(base, top, base_radius, top_radius, segments)))
    shapes = [{"type": "ply", "filename": File(ply_path), "face_normals": False, "bsdf": bsdf}]
    if desc.get("caps", True):
        axis = top - base
        shapes += [{"type": "disk", "to_world": Matrix(disk_matrix(center, normal, radius)), "bsdf": bsdf}
                   for center, normal, radius in ((base, -axis, base_radius), (top, axis, top_radius)) if radius > 0]
    return shapes


def side_stacks(base, top, base_radius, top_radius, segments, max_aspect=64, max_stacks=256):
    """Rings along a frustum's side so that its triangles are at most max_aspect times longer
    (along the side) than wide (around it)."""
    slant = math.hypot(np.linalg.norm(top - base), base_radius - top_radius)
    width = 2 * math.pi * max(base_radius, top_radius) / segments
    return int(min(max_stacks, max(1, math.ceil(slant / (max_aspect * width)))))


def object_plugins(index, desc, bsdf, scene_dir, mesh_stem, segments):
    """The Mitsuba shapes of one Penumbra object."""
    kind = desc["type"]
    if kind == "quad":
        return [{"type": "rectangle", "to_world": Matrix(parallelogram_matrix(desc["corner"], desc["edge_u"],
                                                                              desc["edge_v"])), "bsdf": bsdf}]
    if kind == "sphere":
        return [{"type": "sphere", "center": Point(desc["center"]), "radius": float(desc["radius"]), "bsdf": bsdf}]
    if kind == "disk":
        return [{"type": "disk", "to_world": Matrix(disk_matrix(desc["center"], desc["normal"], float(desc["radius"]))),
                 "bsdf": bsdf}]
    if kind == "cylinder":
        return cylinder_plugins(desc, bsdf)
    if kind == "cone":
        return cone_plugins(desc, bsdf, f"{mesh_stem}_cone{index}.ply", segments)
    if kind == "mesh":
        path = os.path.join(scene_dir, desc["file"])
        return [{"type": "obj", "filename": File(path), "face_normals": not obj_has_all_normals(path),
                 "to_world": Matrix(penumbra_transform(desc.get("transform", {}))), "bsdf": bsdf}]
    raise ValueError(f"object {index}: unknown type {kind!r}")


def light_plugin(index, desc):
    if desc["type"] == "point":
        return {"type": "point", "position": Point(desc["position"]), "intensity": rgb(desc["intensity"])}
    if desc["type"] == "quad":
        return {"type": "rectangle",
                "to_world": Matrix(parallelogram_matrix(desc["corner"], desc["edge_u"], desc["edge_v"])),
                "emitter": {"type": "area", "radiance": rgb(desc["radiance"])},
                "bsdf": {"type": "diffuse", "reflectance": Rgb([0, 0, 0])}}
    raise ValueError(f"light {index}: unknown type {desc['type']!r}")


def film_crop(film):
    """Mitsuba crop properties for Penumbra's crop_window / pixel_bounds (empty if none)."""
    w, h = film["width"], film["height"]
    if film.get("pixel_bounds") is not None:
        x0, x1, y0, y1 = film["pixel_bounds"]
    elif film.get("crop_window") is not None:
        cx0, cx1, cy0, cy1 = film["crop_window"]
        x0, x1, y0, y1 = (math.ceil(w * cx0), math.ceil(w * cx1), math.ceil(h * cy0), math.ceil(h * cy1))
    else:
        return {}
    return {"crop_offset_x": x0, "crop_offset_y": y0, "crop_width": x1 - x0, "crop_height": y1 - y0}


def sensor_plugin(scene, spp, seed):
    camera = {**CAMERA_DEFAULTS, **scene.get("camera", {})}
    film = {**FILM_DEFAULTS, **scene.get("film", {})}
    return {
        "type": "perspective", "fov_axis": "y", "fov": float(camera["vfov"]),
        "near_clip": 1e-3, "far_clip": 1e7,
        "to_world": Matrix(look_at_matrix(camera["position"], camera["look_at"], camera["up"])),
        "film": {"type": "hdrfilm", "width": film["width"], "height": film["height"], **film_crop(film),
                 "pixel_format": "rgb", "component_format": "float32", "rfilter": {"type": "box"}},
        "sampler": {"type": "independent", "sample_count": spp, "seed": seed},
    }


def convert(scene_path, out_dir, spp=None, seed=None, emitter_samples=1, bsdf_samples=1, cone_segments=2048,
            scene=None):
    """The neutral plugin tree of a Penumbra scene; writes cone meshes into out_dir.

    spp and seed default to the scene's render.spp and render.seed. scene, when given, is used
    instead of reading scene_path (a caller's changed copy; relative mesh paths still resolve
    against scene_path's folder).
    """
    scene = read_scene(scene_path) if scene is None else scene
    render = scene.get("render", {})
    spp = render.get("spp", 16) if spp is None else spp
    seed = render.get("seed", 0) if seed is None else seed
    os.makedirs(out_dir, exist_ok=True)
    mesh_stem = os.path.join(out_dir, os.path.splitext(os.path.basename(scene_path))[0])
    materials = {**scene.get("materials", {}), DEFAULT_MATERIAL_ID: DEFAULT_MATERIAL}

    tree = {"type": "scene",
            "integrator": {"type": "direct", "emitter_samples": emitter_samples, "bsdf_samples": bsdf_samples},
            "sensor": sensor_plugin(scene, spp, seed)}
    shapes, used = [], set()
    for index, desc in enumerate(scene.get("objects", [])):
        name = desc.get("material")
        material_id = DEFAULT_MATERIAL_ID if name is None else f"mat_{name}"
        used.add((material_id, name or DEFAULT_MATERIAL_ID))
        shapes += object_plugins(index, desc, Ref(material_id), os.path.dirname(scene_path) or ".", mesh_stem,
                                 cone_segments)
    for material_id, name in sorted(used):
        tree[material_id] = material_plugin(name, materials[name])
    for index, desc in enumerate(scene.get("lights", [])):
        tree[f"light_{index}"] = light_plugin(index, desc)
    for index, shape in enumerate(shapes):
        tree[f"shape_{index}"] = shape
    return tree


# ---------------------------------------------------------------------------------------------
# Neutral tree → Mitsuba XML / load_dict dictionary


def format_number(x):
    return repr(float(x))


def attribute(text):
    """Text escaped for a double-quoted XML attribute."""
    return escape(text, {'"': "&quot;"})


def xml_value(name, value, xml_dir, indent):
    """One property or nested plugin as XML lines."""
    pad = " " * indent
    if isinstance(value, dict):
        return xml_plugin(value, xml_dir, indent, name=name)
    if isinstance(value, bool):
        return [f'{pad}<boolean name="{name}" value="{str(value).lower()}"/>']
    if isinstance(value, int):
        return [f'{pad}<integer name="{name}" value="{value}"/>']
    if isinstance(value, float):
        return [f'{pad}<float name="{name}" value="{format_number(value)}"/>']
    if isinstance(value, str):
        return [f'{pad}<string name="{name}" value="{attribute(value)}"/>']
    if isinstance(value, Rgb):
        return [f'{pad}<rgb name="{name}" value="{", ".join(map(format_number, value.value))}"/>']
    if isinstance(value, Point):
        x, y, z = map(format_number, value.value)
        return [f'{pad}<point name="{name}" x="{x}" y="{y}" z="{z}"/>']
    if isinstance(value, Matrix):
        numbers = " ".join(format_number(x) for x in value.value.flatten())
        return [f'{pad}<transform name="{name}">', f'{pad}    <matrix value="{numbers}"/>', f"{pad}</transform>"]
    if isinstance(value, File):
        return [f'{pad}<string name="{name}" value="{attribute(os.path.relpath(value.path, xml_dir))}"/>']
    if isinstance(value, Ref):
        return [f'{pad}<ref name="{name}" id="{attribute(value.id)}"/>']
    raise TypeError(f"{name}: cannot write {type(value).__name__} to XML")


def xml_plugin(plugin, xml_dir, indent, name=None, id_=None):
    pad = " " * indent
    tag = PLUGIN_TAGS[plugin["type"]]
    attributes = (f' type="{plugin["type"]}"' + (f' id="{attribute(id_)}"' if id_ else "")
                  + (f' name="{name}"' if name else ""))
    lines = [f"{pad}<{tag}{attributes}>"]
    for key, value in plugin.items():
        if key != "type":
            lines += xml_value(key, value, xml_dir, indent + 4)
    return lines + [f"{pad}</{tag}>"]


def write_xml(tree, xml_path):
    """Write the tree as a Mitsuba 3 XML scene; file paths are stored relative to it."""
    xml_dir = os.path.dirname(os.path.abspath(xml_path))
    lines = ['<scene version="3.0.0">']
    for key, plugin in tree.items():
        if key != "type":
            lines += xml_plugin(plugin, xml_dir, 4, id_=key)
    lines.append("</scene>")
    with open(xml_path, "w", encoding="utf-8") as f:
        f.write("<!-- exported from a Penumbra scene by tools/export_mitsuba.py -->\n" + "\n".join(lines) + "\n")


def to_load_dict(value):
    """The tree (or one value of it) for mi.load_dict; needs a Mitsuba variant to be set."""
    import mitsuba as mi

    if isinstance(value, dict):
        return {key: to_load_dict(v) for key, v in value.items()}
    if isinstance(value, Rgb):
        return {"type": "rgb", "value": value.value}
    if isinstance(value, Point):
        return mi.ScalarPoint3f(value.value)
    if isinstance(value, Matrix):
        return mi.ScalarTransform4f(value.value.tolist())
    if isinstance(value, File):
        return value.path
    if isinstance(value, Ref):
        return {"type": "ref", "id": value.id}
    return value


def mitsuba_dict(scene_path, out_dir, **options):
    """The Penumbra scene as a mi.load_dict dictionary (cone meshes are written to out_dir)."""
    return to_load_dict(convert(scene_path, out_dir, **options))


def export_xml(scene_path, xml_path, **options):
    """Write the Penumbra scene as Mitsuba XML (cone meshes beside it); returns the tree."""
    tree = convert(scene_path, os.path.dirname(os.path.abspath(xml_path)), **options)
    write_xml(tree, xml_path)
    return tree


def main(argv=None):
    parser = argparse.ArgumentParser(description="Export a Penumbra scene to Mitsuba 3 XML.")
    parser.add_argument("scene", help="Penumbra scene (JSON)")
    parser.add_argument("xml", help="Mitsuba XML to write (cone meshes go beside it)")
    parser.add_argument("--spp", type=int, help="samples per pixel (default: the scene's render.spp)")
    parser.add_argument("--seed", type=int, help="sampler seed (default: the scene's render.seed)")
    args = parser.parse_args(argv)
    try:
        export_xml(args.scene, args.xml, spp=args.spp, seed=args.seed)
    except KeyError as e:
        print(f"export_mitsuba: {args.scene}: missing key or undefined name {e}", file=sys.stderr)
        return 1
    except (ValueError, OSError) as e:
        print(f"export_mitsuba: {args.scene}: {e}", file=sys.stderr)
        return 1
    print(args.xml)
    return 0


if __name__ == "__main__":
    sys.exit(main())
