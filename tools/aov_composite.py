#!/usr/bin/env python3
"""Renders scenes/seed.json, with a blue point light added beside its quad light, with the
compositing AOVs and makes the manual's picture of them (scenes/aovs.png): the beauty, its
light-path split (diffuse, specular, reflection + transmission), its two light groups, the key
light's shadow matte, and a
version relit from the AOVs alone (quad light ×0.6, point light ×2.5, highlights ×4, reflection
and transmission ×0.5), checking on the way that each split sums to the beauty.

    tools/aov_composite.py [--penumbra build/penumbra] [--out scenes/aovs.png]

Needs numpy, OpenEXR and Pillow (.venv-tools has them).
"""
import argparse
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import OpenEXR
from PIL import Image, ImageDraw

ROOT = Path(__file__).resolve().parent.parent
AOVS = "diffuse_direct,specular_direct,reflection,transmission,emission,light_groups,shadow"


def channels(path):
    with OpenEXR.File(str(path), separate_channels=True) as f:
        return {name: np.asarray(ch.pixels, dtype=np.float32) for name, ch in f.channels().items()}


def layer(ch, name):
    return np.stack([ch[f"{name}.{c}"] for c in "RGB"], axis=-1)


def to_srgb(rgb):
    x = np.clip(rgb, 0, 1)
    srgb = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    return (srgb * 255 + 0.5).astype(np.uint8)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--penumbra", default=str(ROOT / "build" / "penumbra"))
    parser.add_argument("--out", default=str(ROOT / "scenes" / "aovs.png"))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        exr = Path(tmp) / "default.exr"
        lights = ('lights=[{"type": "quad", "corner": [-1.4, 4.6, -1.6], "edge_u": [2.8, 0, 0], "edge_v": [0, 0, 1.6], '
                  '"radiance": [7.5, 7.2, 6.6], "group": "key"}, '
                  '{"type": "point", "position": [-4, 2.5, -3], "intensity": [1.5, 2.5, 6], "group": "fill"}]')
        subprocess.run([args.penumbra, str(ROOT / "scenes" / "seed.json"), "-q", "--resolution", "240x180",
                        "--spp", "16", "--set", "output.format=\"float\"", "--set", "output.preview=null",
                        "--set", lights, "--aovs", AOVS, "-o", str(exr)], check=True)
        ch = channels(exr)
    beauty = np.stack([ch[c] for c in "RGB"], axis=-1)
    paths = {n: layer(ch, n) for n in AOVS.split(",")[:5]}
    groups = {n[len("light_"):-2]: layer(ch, n[:-2]) for n in ch if n.startswith("light_") and n.endswith(".R")}
    assert sorted(groups) == ["fill", "key"], sorted(groups)
    for what, parts in (("light paths", paths.values()), ("light groups", groups.values())):
        error = np.abs(sum(parts) - beauty).max()
        print(f"{what}: max |sum - beauty| = {error:.3g} (half channels: 2^-11 relative each)")
    # Relit: each light group scaled, then the highlights and the specular bounces regraded on
    # top (their parts of the groups taken out at the groups' mean gain and put back at another).
    gain = {"key": 0.6, "fill": 2.5}
    relit = sum(gain[g] * v for g, v in groups.items())
    mean_gain = sum(gain[g] * v for g, v in groups.items()) / np.maximum(beauty, 1e-6)
    relit += mean_gain * (3.0 * paths["specular_direct"] - 0.5 * (paths["reflection"] + paths["transmission"]))
    tiles = [("beauty", beauty), ("diffuse_direct", paths["diffuse_direct"]),
             ("specular_direct x4", 4 * paths["specular_direct"]),
             ("reflection + transmission", paths["reflection"] + paths["transmission"]),
             ("light_key", groups["key"]), ("light_fill", groups["fill"]),
             ("shadow_key (matte)", np.repeat(ch["shadow_key.Y"][..., None], 3, axis=-1)),
             ("relit from the AOVs", relit)]
    h, w = beauty.shape[:2]
    sheet = Image.new("RGB", (4 * w, 2 * h))
    for i, (label, rgb) in enumerate(tiles):
        tile = Image.fromarray(to_srgb(rgb))
        ImageDraw.Draw(tile).text((4, 4), label, fill=(255, 255, 255))
        sheet.paste(tile, ((i % 4) * w, (i // 4) * h))
    sheet.save(args.out)
    print(args.out)


if __name__ == "__main__":
    main()
