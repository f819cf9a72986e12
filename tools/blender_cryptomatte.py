"""Blender's compositor as an independent Cryptomatte client (ctest Blender.CryptomatteMatteEqualsIdMask).

Run with .venv-tools/bin/python (PyPI's `bpy` 5.x, numpy, OpenEXR installed):
    blender_cryptomatte.py RENDER.exr --spp N --objects NAME... --check NAME...
--objects lists the scene's object names in file order, so a name's place in it is the object's
index, which Penumbra's object_id.Y writes. For each --check name, Blender's Cryptomatte node
(CompositorNodeCryptomatteV2, source IMAGE) picks the name from the EXR's CryptoObject layer —
Blender maps the name to its id (through the layer's manifest, or MurmurHash3 of the name) and
sums the coverage of the ranked (id, coverage) channels holding that id, as for any Cryptomatte
EXR — and the compositor's render writes its Matte output to a float EXR, compared
with Penumbra's own mask of the object, object_id.Y == its index.
With a box filter and spp camera samples per pixel, the matte is the fraction of the pixel's
samples that hit the object, and object_id is the nearest sample's object, so:
  - every matte value is a multiple of 1/spp (to float rounding, 1e-6);
  - matte == 1 => mask == 1 and matte == 0 => mask == 0 (all or none of the samples hit it);
  - hence at spp 1, matte == mask exactly, pixel for pixel;
  - the object covers pixels at all (a matte of zeros everywhere would pass the rest vacuously).
Exits 0 when all hold for every name, 1 otherwise (printing the offending pixels' count).
"""
import argparse
import os
import sys
import tempfile

import bpy
import numpy as np
import OpenEXR


def read_channel(path, name):
    with OpenEXR.File(path, separate_channels=True) as f:
        channels = f.channels()
        if name not in channels:
            raise SystemExit(f"{path}: no channel {name} (has {sorted(channels)})")
        return np.asarray(channels[name].pixels, dtype=np.float64)


def blender_matte(exr, name, width, height, workdir):
    """Blender 5's compositor (a node group on the scene, its Group Output what a render writes):
    the Matte of a Cryptomatte node picking `name` from the EXR, as a width x height array."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.engine = "CYCLES"  # renders headless on the CPU; the 3D scene is empty and unused
    scene.cycles.samples = 1
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.filepath = os.path.join(workdir, f"matte_{len(os.listdir(workdir))}.exr")
    image = bpy.data.images.load(exr)
    image.colorspace_settings.name = "Non-Color"  # ids and coverages are data: no colour transform
    tree = bpy.data.node_groups.new("PenumbraCryptomatte", "CompositorNodeTree")
    scene.compositing_node_group = tree
    crypto = tree.nodes.new("CompositorNodeCryptomatteV2")
    crypto.source = "IMAGE"
    crypto.image = image
    # layer_name's items are what Blender read from the image's cryptomatte/<key>/name metadata.
    layers = [item.identifier for item in crypto.bl_rna.properties["layer_name"].enum_items
              if item.identifier.endswith("CryptoObject")]
    if not layers:
        raise SystemExit(f"Blender found no CryptoObject layer in {exr}")
    crypto.layer_name = layers[0]
    crypto.matte_id = name
    tree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
    tree.links.new(crypto.outputs["Matte"], tree.nodes.new("NodeGroupOutput").inputs[0])
    bpy.ops.render.render(write_still=True)
    return read_channel(scene.render.filepath, "R")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("exr")
    parser.add_argument("--objects", nargs="+", required=True, help="the scene's object names in file order")
    parser.add_argument("--check", nargs="+", required=True, help="names whose mattes are compared")
    parser.add_argument("--spp", type=int, required=True, help="camera samples per pixel (a square or nx*ny count)")
    args = parser.parse_args()
    exr = os.path.abspath(args.exr)
    object_id = read_channel(exr, "object_id.Y")
    height, width = object_id.shape
    failures = 0
    with tempfile.TemporaryDirectory() as workdir:
        for name in args.check:
            index = args.objects.index(name)
            mask = object_id == index
            matte = blender_matte(exr, name, width, height, workdir)
            if matte.shape != mask.shape:
                raise SystemExit(f"{name}: Blender's matte is {matte.shape}, Penumbra's image {mask.shape}")
            # 1e-6: the float rounding of a sum of at most six coverages k/spp.
            steps = matte * args.spp
            off_grid = np.abs(steps - np.round(steps)) > 1e-6 * args.spp
            full = matte >= 1 - 1e-6
            empty = matte <= 1e-6
            bad = off_grid | (full & ~mask) | (empty & mask)
            print(f"{name}: id {index}, mask {int(mask.sum())} px, matte sum {matte.sum():.2f}, "
                  f"edge (0 < matte < 1) {int((~full & ~empty).sum())} px, disagreeing {int(bad.sum())} px")
            if bad.any() or not mask.any():
                failures += 1
    sys.exit(1 if failures else 0)


main()
