#!/usr/bin/env python3
"""Export a Penumbra scene (format v1, scenes/README.md) to a pbrt-v3 scene file.

pbrt-v3 is not part of Penumbra and is not packaged for Debian 12: this file only writes its
scene format (pbrt-v3's documented text format), for the pbrt-v3 strategies of
tools/convergence.py ("renderer": "pbrt"; README, "Against pbrt-v3").

    python3 tools/export_pbrt.py SCENE.json OUT.pbrt [--spp N] [--image X.pfm] [--analytic-cones]

then `pbrt --nthreads 2 --quiet OUT.pbrt`. pbrt-v3 writes .exr as half floats; give it a .pfm
image (32-bit floats, read back by `read_pfm`). Radiometric units are the same in both
renderers, so a scene exported here has the same expected image in both.

Mapping (Penumbra → pbrt-v3):
  camera      `Scale -1 1 1` + `LookAt` + `Camera "perspective"`: pbrt-v3's LookAt frame is
              left-handed, the mirror puts Penumbra's right on the image's right. pbrt's "fov"
              is the angle of the shorter image axis: vfov for landscape, 2·atan(tan(vfov/2)·w/h)
              for portrait. Raster conventions agree (pixel (x, y) covers [x, x+1) × [y, y+1)).
  film        "image" film, box filter of radius 0.5 (Penumbra's one-pixel box); crop_window →
              "cropwindow" (the same ceil rule); pixel_bounds → the cropwindow half a pixel below
              each bound (the same pixels, robust to rounding).
  render      spp → "stratified" sampler with Penumbra's grid, nx = ⌊√spp⌋, ny = ⌈spp/nx⌉,
              jittered; max_depth D (specular bounces) → "whitted" integrator, maxdepth D + 1
              (pbrt-v3's Whitted recurses while depth + 1 < maxdepth). pbrt-v3 takes one light
              sample per light per hit (two per quad light: one per triangle); Penumbra's shadow
              sampling keys have no counterpart and do not change the expected image.
  matte       "matte" Kd (sigma 0: Lambertian).   mirror: "mirror" Kr (no Fresnel, as Penumbra).
  glass       "glass" index, Kr = Kt = 1: in Whitted separate specular reflection and
              transmission with exact dielectric Fresnel, as Penumbra's.
  quad light  "diffuse" area light (one-sided, on the side of edge_u × edge_v) on two
              counter-clockwise triangles with a black matte (its back renders black).
  point light "point" light.
  sphere, disk  pbrt's sphere; disk in a frame whose z is the normal.   quad: two triangles.
  cylinder    pbrt's open cylinder in a frame at the base (z toward top), plus two disks when
              caps is true.
  cone        its side as a smooth triangle mesh (tools/export_mitsuba.py's, CONE_SEGMENTS
              around, analytic vertex normals), caps as disks. pbrt-v3's analytic cone shadows
              itself near its silhouette and apex (its root error bound is not conservative,
              tools/reports/pbrt_cone.md), which would bias the comparison; --analytic-cones
              writes pointed cones as pbrt's "cone" anyway, to show that bias.

Cannot be exported (an error naming the key): plastic and whitted materials, textures, bump
mapping, glass absorption, meshes, instances and bulk sets, lights other than quad and point.
Differences that remain: pbrt's area lights block shadow rays towards other lights (Penumbra's
lights cast no shadows; a warning with several lights), and pbrt never prunes specular paths
(Penumbra stops below render.throughput_cutoff; a warning when it is not 0 and the scene has
mirror or glass).
"""
import argparse
import math
import sys

import numpy as np

import export_mitsuba as geometry  # scene reading, frames and the cone's mesh, shared

RENDER_DEFAULTS = {"spp": 16, "max_depth": 8, "throughput_cutoff": 0.001}
CONE_SEGMENTS = 2048  # around a cone's side mesh, as tools/export_mitsuba.py's


class ExportError(ValueError):
    """A scene feature pbrt-v3 cannot be given; the message names the key."""


def numbers(values):
    return " ".join(f"{float(v):.9g}" for v in values)


def rgb(color, key):
    if isinstance(color, dict):
        raise ExportError(f"{key}: textures cannot be exported")
    return [float(color)] * 3 if isinstance(color, (int, float)) else [float(c) for c in color]


def stratified_grid(spp):
    """Penumbra's camera-sample grid (render.spp): nx = ⌊√spp⌋, ny = ⌈spp/nx⌉."""
    nx = math.isqrt(spp)
    return nx, -(-spp // nx)


def pbrt_fov(vfov, width, height):
    """pbrt-v3's "fov" (the shorter image axis' angle) for Penumbra's vertical one, degrees."""
    if width >= height:
        return vfov
    return math.degrees(2 * math.atan(math.tan(math.radians(vfov) / 2) * width / height))


def crop_window(film):
    """pbrt's cropwindow [x0, x1, y0, y1] in NDC for the film's crop, or None."""
    if film.get("crop_window") is not None:
        return list(film["crop_window"])
    if film.get("pixel_bounds") is not None:
        # pbrt renders the pixels ceil(w·x0) … ceil(w·x1) − 1: half a pixel below each bound.
        x0, x1, y0, y1 = film["pixel_bounds"]
        w, h = film["width"], film["height"]
        return [(x0 - 0.5) / w, (x1 - 0.5) / w, (y0 - 0.5) / h, (y1 - 0.5) / h]
    return None


def frame_transform(z, origin):
    """ConcatTransform of a right-handed frame with the given z axis, at origin (pbrt lists the
    4×4 matrix column by column)."""
    e1, e2, axis = geometry.orthonormal_frame(z)
    return "ConcatTransform [ " + numbers(geometry.columns_matrix(e1, e2, axis, origin).T.ravel()) + " ]"


def triangle_mesh(positions, faces, normals=None):
    lines = ['Shape "trianglemesh"',
             '  "integer indices" [ ' + " ".join(str(int(i)) for i in np.ravel(faces)) + " ]",
             '  "point P" [ ' + numbers(np.ravel(positions)) + " ]"]
    if normals is not None:
        lines.append('  "normal N" [ ' + numbers(np.ravel(normals)) + " ]")
    return lines


def parallelogram(corner, edge_u, edge_v):
    """Two counter-clockwise triangles seen from the side of edge_u × edge_v (pbrt's normal)."""
    c, u, v = (np.asarray(x, float) for x in (corner, edge_u, edge_v))
    return triangle_mesh([c, c + u, c + u + v, c + v], [0, 1, 2, 0, 2, 3])


def disk(center, outward, radius):
    return ["AttributeBegin", "  " + frame_transform(outward, center),
            f'  Shape "disk" "float radius" [ {radius:.9g} ]', "AttributeEnd"]


def material(name, desc):
    key = f"materials.{name}"
    kind = desc.get("type")
    allowed = {"matte": {"type", "color"}, "mirror": {"type", "color"},
               "glass": {"type", "ior", "absorption", "density"}}
    if kind not in allowed:
        raise ExportError(f"{key}: material type {kind!r} cannot be exported (matte, mirror, glass)")
    extra = sorted(set(desc) - allowed[kind])
    if extra:
        raise ExportError(f"{key}.{extra[0]}: cannot be exported")
    if kind == "matte":
        return f'Material "matte" "rgb Kd" [ {numbers(rgb(desc.get("color", 0.5), key + ".color"))} ]'
    if kind == "mirror":
        return f'Material "mirror" "rgb Kr" [ {numbers(rgb(desc.get("color", 0.9), key + ".color"))} ]'
    ior = desc.get("ior", 1.5)
    if not isinstance(ior, (int, float)):
        raise ExportError(f"{key}.ior: a textured index of refraction cannot be exported")
    if rgb(desc.get("absorption", 1), key + ".absorption") != [1.0] * 3 and desc.get("density", 1) != 0:
        raise ExportError(f"{key}.absorption: glass absorption cannot be exported")
    return f'Material "glass" "float index" [ {float(ior):.9g} ] "rgb Kr" [ 1 1 1 ] "rgb Kt" [ 1 1 1 ]'


def cone(desc, cone_segments, analytic):
    base, top = np.asarray(desc["base"], float), np.asarray(desc["top"], float)
    r_base, r_top = float(desc["base_radius"]), float(desc["top_radius"])
    axis = top - base
    lines = []
    if analytic and (r_base == 0) != (r_top == 0):
        # pbrt's cone: radius r at z = 0, apex at z = height.
        wide, apex, radius = (base, top, r_base) if r_top == 0 else (top, base, r_top)
        lines += ["AttributeBegin", "  " + frame_transform(apex - wide, wide),
                  f'  Shape "cone" "float radius" [ {radius:.9g} ] "float height" '
                  f'[ {np.linalg.norm(apex - wide):.9g} ]', "AttributeEnd"]
    else:
        stacks = geometry.side_stacks(base, top, r_base, r_top, cone_segments)
        positions, normals, faces = geometry.frustum_side_mesh(base, top, r_base, r_top, cone_segments, stacks)
        lines += triangle_mesh(positions, faces, normals)
    if desc.get("caps", True):
        lines += [line for center, outward, radius in ((base, -axis, r_base), (top, axis, r_top)) if radius > 0
                  for line in disk(center, outward, radius)]
    return lines


def shape(index, desc, cone_segments, analytic_cones):
    """The pbrt lines of objects[index]'s geometry."""
    kind = desc["type"]
    if kind == "sphere":
        return [f'Translate {numbers(desc["center"])}', f'Shape "sphere" "float radius" [ {float(desc["radius"]):.9g} ]']
    if kind == "disk":
        return disk(desc["center"], desc["normal"], float(desc["radius"]))
    if kind == "quad":
        return parallelogram(desc["corner"], desc["edge_u"], desc["edge_v"])
    if kind == "cylinder":
        base, top, radius = np.asarray(desc["base"], float), np.asarray(desc["top"], float), float(desc["radius"])
        lines = ["AttributeBegin", "  " + frame_transform(top - base, base),
                 f'  Shape "cylinder" "float radius" [ {radius:.9g} ] "float zmin" [ 0 ] '
                 f'"float zmax" [ {np.linalg.norm(top - base):.9g} ]', "AttributeEnd"]
        if desc.get("caps", True):
            lines += disk(base, base - top, radius) + disk(top, top - base, radius)
        return lines
    if kind == "cone":
        return cone(desc, cone_segments, analytic_cones)
    raise ExportError(f"objects.{index}: object type {kind!r} cannot be exported "
                      "(sphere, disk, quad, cylinder, cone)")


def light(index, desc):
    kind = desc["type"]
    if kind == "quad":
        return (["AttributeBegin", '  Material "matte" "rgb Kd" [ 0 0 0 ]',
                 f'  AreaLightSource "diffuse" "rgb L" [ {numbers(rgb(desc["radiance"], f"lights.{index}.radiance"))} ]']
                + ["  " + line for line in parallelogram(desc["corner"], desc["edge_u"], desc["edge_v"])]
                + ["AttributeEnd"])
    if kind == "point":
        return [f'LightSource "point" "point from" [ {numbers(desc["position"])} ] '
                f'"rgb I" [ {numbers(rgb(desc["intensity"], f"lights.{index}.intensity"))} ]']
    raise ExportError(f"lights.{index}: light type {kind!r} cannot be exported (quad, point)")


def pbrt_scene(scene, image, spp=None, cone_segments=CONE_SEGMENTS, analytic_cones=False, warn=None):
    """The pbrt-v3 scene text of a parsed Penumbra scene; pbrt writes `image`. spp defaults to
    render.spp. warn(message) hears the differences that remain (see the module's docstring)."""
    warn = warn or (lambda message: None)
    if scene.get("prototypes"):
        raise ExportError("prototypes: instancing cannot be exported")
    camera = {**geometry.CAMERA_DEFAULTS, **scene.get("camera", {})}
    film = {**geometry.FILM_DEFAULTS, **scene.get("film", {})}
    render = {**RENDER_DEFAULTS, **scene.get("render", {})}
    spp = render["spp"] if spp is None else spp
    materials = scene.get("materials", {})
    lights, objects = scene.get("lights", []), scene.get("objects", [])
    if len(lights) > 1 and any(l["type"] == "quad" for l in lights):
        warn("pbrt's area lights block shadow rays towards the other lights; Penumbra's do not")
    if render["throughput_cutoff"] > 0 and any(m.get("type") in ("mirror", "glass") for m in materials.values()):
        warn(f"Penumbra stops specular paths below render.throughput_cutoff = {render['throughput_cutoff']:g}, "
             "pbrt-v3 never does: the converged images differ slightly (set it to 0)")

    nx, ny = stratified_grid(spp)
    crop = crop_window(film)
    lines = ["# pbrt-v3 scene exported by tools/export_pbrt.py", "Scale -1 1 1",
             f'LookAt {numbers(camera["position"])}  {numbers(camera["look_at"])}  {numbers(camera["up"])}',
             f'Camera "perspective" "float fov" [ {pbrt_fov(float(camera["vfov"]), film["width"], film["height"]):.9g} ]',
             f'Film "image" "integer xresolution" [ {film["width"]} ] "integer yresolution" [ {film["height"]} ] '
             f'"string filename" "{image}"' + ("" if crop is None else f' "float cropwindow" [ {numbers(crop)} ]'),
             'PixelFilter "box"',
             f'Sampler "stratified" "integer xsamples" [ {nx} ] "integer ysamples" [ {ny} ] "bool jitter" "true"',
             f'Integrator "whitted" "integer maxdepth" [ {render["max_depth"] + 1} ]',
             "WorldBegin"]
    for index, desc in enumerate(lights):
        lines += light(index, desc)
    for index, desc in enumerate(objects):
        name = desc.get("material")
        if name is not None and name not in materials:
            raise ExportError(f"objects.{index}.material: {name!r} is not in materials")
        lines += ["AttributeBegin", "  " + material(name or "(default)", materials.get(name, {"type": "matte"}))]
        lines += ["  " + line for line in shape(index, desc, cone_segments, analytic_cones)]
        lines.append("AttributeEnd")
    lines.append("WorldEnd")
    return "\n".join(lines) + "\n"


def read_pfm(path):
    """An RGB PFM image as a float64 (height, width, 3) array, top row first (PFM stores the
    bottom row first)."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"PF":
            raise ValueError(f"{path}: not an RGB PFM")
        width, height = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4", count=width * height * 3)
    return data.reshape(height, width, 3)[::-1].astype(np.float64)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene")
    p.add_argument("output", help="the pbrt-v3 scene file to write")
    p.add_argument("--image", default="pbrt.pfm", help="the image pbrt writes (relative to its working directory)")
    p.add_argument("--spp", type=int, help="camera samples per pixel (default: render.spp)")
    p.add_argument("--analytic-cones", action="store_true", help="pointed cones as pbrt-v3's own (biased) cone")
    args = p.parse_args(argv)
    scene = geometry.read_scene(args.scene)
    try:
        text = pbrt_scene(scene, args.image, args.spp, analytic_cones=args.analytic_cones,
                          warn=lambda message: print(f"export_pbrt: warning: {message}", file=sys.stderr))
    except ExportError as e:
        sys.exit(f"export_pbrt: {args.scene}: {e}")
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(text)


if __name__ == "__main__":
    main()
