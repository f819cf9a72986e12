#!/usr/bin/env python3
"""Render a matte scene with Penumbra and with Mitsuba 3 and check that they agree within noise.

    tools/compare_mitsuba.sh SCENE.json [options]      (sets up .venv-tools/, then runs this)

Each renderer renders the scene K times (--runs) with different seeds; the K images give a
per-pixel mean and, from their spread, its standard error. A pixel is an outlier when the two
means differ by more than --sigma combined standard errors on any channel. The image mean is
compared the same way (per-run image means, Welch t). The scene agrees when

    outlier fraction <= --max-outlier-fraction   and   |t| of the image mean <= --sigma,

and the Mitsuba XML written to disk renders what the in-process dictionary renders.

With K runs the per-pixel statistic has Student-t-like tails: at K = 8 and 5 σ up to about
0.2 % of pixels per channel exceed it by chance, hence the default allowance of 1 %. Measured
on scenes/compare_cones.json (K = 8): as rendered 0.04 % outliers, |t| < 2; Mitsuba's image
mirrored 64 % outliers; shifted by one pixel 13 %; scaled by 0.98 12 % and t ≈ 210; scaled by
0.995 t ≈ 50.

Penumbra renders with the scene's own render settings plus any --penumbra-set overrides. The
comparison scenes use the unbiased defaults; render.estimator "ratio" and render.adaptive are
consistent but not unbiased, so with them a small, real difference can show.

Timing, at the same thread count (--threads) for both: render time per run (Penumbra's
"render" seconds from --stats; Mitsuba's mi.render, the first call — JIT compilation in the
LLVM variant — reported apart), time per sample per pixel, and the time to reach relMSE 1e-3:
relMSE of one run = mean over pixels and channels of Var[pixel] / (ref² + 0.01) (ε = 0.01
keeps dark pixels from dominating), Var from the K runs, ref the mean of both renderers'
means; since both are unbiased (what this script checks), that is the expected relMSE of one
run against the true image. The time to 1e-3 extrapolates with relMSE ∝ 1/spp: exact for
Mitsuba's independent sampler; for Penumbra's stratified sampler (which converges faster) it
overestimates the spp needed above the spp measured and underestimates it below. One Penumbra
sample per pixel carries render.shadow_samples rays per quad light (8 by default), one Mitsuba
sample one emitter and one BSDF sample, so ms/spp compares cost per sample, not per ray; the time to a
relMSE is the fair comparison.

Exit status: 0 agreement, 1 disagreement, 2 usage or setup error.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import OpenEXR

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import export_mitsuba  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RELMSE_EPSILON = 0.01
RELMSE_TARGET = 1e-3
XML_MISMATCH_ALLOWED = 1e-3  # an edge sample may land on the other surface after float rounding
PROBE_SCENE = ("{'type': 'scene', 'integrator': {'type': 'direct'}, 'e': {'type': 'constant'},"
               " 's': {'type': 'sphere'}, 'sensor': {'type': 'perspective',"
               " 'film': {'type': 'hdrfilm', 'width': 8, 'height': 8}}}")


def parse_args(argv):
    p = argparse.ArgumentParser(description="Compare Penumbra and Mitsuba 3 per pixel on a matte scene.")
    p.add_argument("scene", help="Penumbra scene (matte materials only)")
    p.add_argument("--runs", type=int, default=8, help="independent runs per renderer (K, default 8)")
    p.add_argument("--penumbra-spp", type=int, default=16, help="Penumbra spp per run (default 16)")
    p.add_argument("--mitsuba-spp", type=int, default=256, help="Mitsuba spp per run (default 256)")
    p.add_argument("--threads", type=int, default=os.cpu_count(), help="threads for both (default: all cores)")
    p.add_argument("--variant", default="auto", help="Mitsuba variant: auto (llvm_ad_rgb if it runs, "
                                                      "else scalar_rgb) or a variant name")
    p.add_argument("--sigma", type=float, default=5.0, help="outlier threshold in standard errors (default 5)")
    p.add_argument("--max-outlier-fraction", type=float, default=0.01,
                   help="largest fraction of outlier pixels that still agrees (default 0.01)")
    p.add_argument("--penumbra", default=os.path.join(ROOT, "build", "penumbra"), help="Penumbra binary")
    p.add_argument("--penumbra-set", action="append", default=[], metavar="KEY=VALUE",
                   help="a scene override for Penumbra only (its --set), e.g. render.light_sampling=solid_angle")
    p.add_argument("--out-dir", help="working folder (default out/mitsuba/<scene stem>)")
    args = p.parse_args(argv)
    if args.runs < 2:
        p.error("--runs must be at least 2 (the noise estimate needs two runs)")
    stem = os.path.splitext(os.path.basename(args.scene))[0]
    args.out_dir = args.out_dir or os.path.join(ROOT, "out", "mitsuba", stem)
    return args


# ---------------------------------------------------------------------------------------------
# Mitsuba variant


def llvm_probe_error():
    """None when llvm_ad_rgb renders in a fresh process, else why not (an LLVM failure aborts)."""
    code = f"import mitsuba as mi; mi.set_variant('llvm_ad_rgb'); mi.render(mi.load_dict({PROBE_SCENE}), spp=1)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    if result.returncode == 0:
        return None
    lines = (result.stderr or result.stdout).strip().splitlines()
    return lines[-1] if lines else f"exit status {result.returncode}"


def choose_variant(requested):
    """(variant, note): llvm_ad_rgb when it works here, else scalar_rgb (for --variant auto)."""
    if requested != "auto":
        return requested, "as requested"
    error = llvm_probe_error()
    if error is None:
        return "llvm_ad_rgb", "llvm_ad_rgb renders here"
    return "scalar_rgb", f"llvm_ad_rgb does not render here ({error})"


# ---------------------------------------------------------------------------------------------
# Rendering


def read_rgb(path):
    """The R, G, B channels of an EXR as a float64 (height, width, 3) array."""
    channels = OpenEXR.File(path).channels()
    for name in ("RGBA", "RGB"):
        if name in channels:
            return np.asarray(channels[name].pixels[..., :3], dtype=np.float64)
    raise ValueError(f"{path}: no RGB channels (has {', '.join(channels)})")


def render_penumbra(args):
    """K Penumbra runs: (images (K, h, w, 3), render seconds per run, spp used)."""
    images, seconds, spp = [], [], None
    overrides = [arg for override in args.penumbra_set for arg in ("--set", override)]
    for seed in range(1, args.runs + 1):
        exr = os.path.join(args.out_dir, f"penumbra_seed{seed}.exr")
        stats_path = os.path.join(args.out_dir, f"penumbra_seed{seed}.json")
        subprocess.run([args.penumbra, args.scene, "-o", exr, "--spp", str(args.penumbra_spp),
                        "--seed", str(seed), "-t", str(args.threads), "-q", f"--stats={stats_path}",
                        "--set", "output.format=float", "--set", "output.preview=null",
                        "--set", "output.aovs=[]", *overrides], check=True)
        with open(stats_path) as f:
            stats = json.load(f)
        images.append(read_rgb(exr))
        seconds.append(stats["seconds"]["render"])
        spp = stats["image"]["spp"]
    return np.stack(images), seconds, spp


def timed_render(mi, scene, spp, seed):
    start = time.perf_counter()
    image = np.asarray(mi.render(scene, spp=spp, seed=seed))  # the conversion waits for the result
    return image, time.perf_counter() - start


def render_mitsuba(args, mi):
    """K Mitsuba runs from the exported dictionary: (images, seconds of runs 2…K, first, load)."""
    start = time.perf_counter()
    scene = mi.load_dict(export_mitsuba.mitsuba_dict(args.scene, args.out_dir, spp=args.mitsuba_spp))
    load = time.perf_counter() - start
    images, seconds = [], []
    for seed in range(1, args.runs + 1):
        image, elapsed = timed_render(mi, scene, args.mitsuba_spp, seed)
        exr = os.path.join(args.out_dir, f"mitsuba_seed{seed}.exr")
        mi.util.write_bitmap(exr, image, write_async=False)
        images.append(read_rgb(exr))
        seconds.append(elapsed)
    return np.stack(images), seconds[1:], seconds[0], load


def xml_mismatch(args, mi):
    """Render 1 spp from the XML written to disk and from the dictionary, same seed: the
    fraction of pixels that differ by more than float rounding (should be 0), and the XML."""
    xml = os.path.join(args.out_dir, "scene.xml")
    export_mitsuba.export_xml(args.scene, xml, spp=args.mitsuba_spp)
    from_xml = np.asarray(mi.render(mi.load_file(xml), spp=1, seed=0))
    from_dict = np.asarray(mi.render(mi.load_dict(export_mitsuba.mitsuba_dict(args.scene, args.out_dir)),
                                     spp=1, seed=0))
    differs = np.abs(from_xml - from_dict) > 1e-4 * np.maximum(np.abs(from_xml), np.abs(from_dict)) + 1e-6
    return float(differs.any(axis=2).mean()), xml


# ---------------------------------------------------------------------------------------------
# Statistics


def pixel_stats(images):
    """Per-pixel mean and squared standard error of the mean over the runs."""
    return images.mean(axis=0), images.var(axis=0, ddof=1) / len(images)


def agreement(penumbra, mitsuba, sigma):
    """Per-pixel outliers and the image-mean comparison of two stacks of runs."""
    mean_p, se2_p = pixel_stats(penumbra)
    mean_m, se2_m = pixel_stats(mitsuba)
    # Float rounding floor: pixels without noise in both (background, umbra) still compare.
    floor2 = (1e-5 * np.maximum(np.abs(mean_p), np.abs(mean_m))) ** 2 + 1e-16
    z = np.abs(mean_p - mean_m) / np.sqrt(se2_p + se2_m + floor2)
    z_pixel = z.max(axis=2)
    image_p, image_m = penumbra.mean(axis=(1, 2)), mitsuba.mean(axis=(1, 2))  # (K, 3)
    diff = image_p.mean(axis=0) - image_m.mean(axis=0)
    se = np.sqrt(image_p.var(axis=0, ddof=1) / len(image_p) + image_m.var(axis=0, ddof=1) / len(image_m))
    scale = image_m.mean(axis=0)
    return {
        "z_pixel": z_pixel,
        "outlier_fraction": float((z_pixel > sigma).mean()),
        "fraction_over_3": float((z_pixel > 3).mean()),
        "max_z": float(z_pixel.max()),
        "mean_rel_diff": np.divide(diff, scale, out=np.zeros(3), where=scale > 0),
        "mean_rel_se": np.divide(se, scale, out=np.zeros(3), where=scale > 0),
        "mean_t": np.divide(diff, se, out=np.zeros(3), where=se > 0),
    }


def relmse_per_run(images, reference):
    """Expected relMSE of one run: mean of Var[pixel] / (ref² + ε)."""
    return float((images.var(axis=0, ddof=1) / (reference ** 2 + RELMSE_EPSILON)).mean())


def timing_row(name, seconds, spp, relmse):
    per_run = statistics.median(seconds)
    spp_target = spp * relmse / RELMSE_TARGET
    return [name, f"{spp}", f"{per_run:.3f}", f"{1e3 * per_run / spp:.2f}", f"{relmse:.2e}",
            f"{spp_target:.0f}", f"{per_run / spp * spp_target:.2f}"]


def print_table(rows):
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for j, row in enumerate(rows):
        print("  " + "  ".join(cell.rjust(w) if i else cell.ljust(w) for i, (cell, w) in enumerate(zip(row, widths))))
        if j == 0:
            print("  " + "  ".join("-" * w for w in widths))


def write_z_map(path, z_pixel):
    """The per-pixel max |z| as a one-channel float EXR, to see where renderers disagree."""
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    OpenEXR.File(header, {"Y": z_pixel.astype(np.float32)}).write(path)


# ---------------------------------------------------------------------------------------------
# Report and driver


def report(args, variant_note, stats, xml_check, timings):
    channels = "RGB"
    print(f"scene      {args.scene}: {args.runs} runs each, {args.threads} threads"
          + "".join(f"; Penumbra --set {o}" for o in args.penumbra_set))
    print(f"mitsuba    variant {variant_note}")
    print(f"xml        {xml_check[1]}: pixels unlike the in-process scene's at 1 spp "
          f"{100 * xml_check[0]:.3f} % (allowed {100 * XML_MISMATCH_ALLOWED:g} %)")
    print(f"pixels     outliers (> {args.sigma:g} σ on any channel) {100 * stats['outlier_fraction']:.3f} % "
          f"(allowed {100 * args.max_outlier_fraction:g} %), > 3 σ {100 * stats['fraction_over_3']:.2f} %, "
          f"max {stats['max_z']:.2f} σ")
    for c in range(3):
        print(f"image mean {channels[c]}: Penumbra/Mitsuba - 1 = {100 * stats['mean_rel_diff'][c]:+.3f} % "
              f"± {100 * stats['mean_rel_se'][c]:.3f} % (t = {stats['mean_t'][c]:+.2f})")
    print(f"timing     render only, {args.threads} threads; Mitsuba scene load {timings['load']:.2f} s, "
          f"first render (LLVM: incl. JIT compilation) {timings['first']:.2f} s, not counted")
    print_table(timings["rows"])


def main(argv=None):
    args = parse_args(argv)
    try:
        return compare(args)
    except (subprocess.CalledProcessError, OSError, ValueError) as e:
        print(f"compare_mitsuba: {args.scene}: {e}", file=sys.stderr)
        return 2


def compare(args):
    """Render, compare, report; 0 when the renderers agree, else 1."""
    os.makedirs(args.out_dir, exist_ok=True)
    variant, why = choose_variant(args.variant)
    import drjit as dr
    import mitsuba as mi

    mi.set_variant(variant)
    mi.set_log_level(mi.LogLevel.Warn)
    dr.set_thread_count(args.threads)

    penumbra, p_seconds, p_spp = render_penumbra(args)
    mitsuba, m_seconds, m_first, m_load = render_mitsuba(args, mi)
    if penumbra.shape != mitsuba.shape:
        print(f"compare_mitsuba: image sizes differ: {penumbra.shape[1:3]} vs {mitsuba.shape[1:3]}", file=sys.stderr)
        return 1
    stats = agreement(penumbra, mitsuba, args.sigma)
    write_z_map(os.path.join(args.out_dir, "zscore.exr"), stats["z_pixel"])
    reference = (penumbra.mean(axis=0) + mitsuba.mean(axis=0)) / 2
    header = ["renderer", "spp/run", "s/run", "ms/spp", "relMSE/run", f"spp→{RELMSE_TARGET:g}",
              f"s→{RELMSE_TARGET:g}"]
    rows = [header, timing_row("Penumbra", p_seconds, p_spp, relmse_per_run(penumbra, reference)),
            timing_row(f"Mitsuba {variant}", m_seconds, args.mitsuba_spp,
                       relmse_per_run(mitsuba, reference))]
    xml_check = xml_mismatch(args, mi)
    report(args, f"{variant} ({why})", stats, xml_check, {"load": m_load, "first": m_first, "rows": rows})

    agrees = (stats["outlier_fraction"] <= args.max_outlier_fraction
              and bool(np.all(np.abs(stats["mean_t"]) <= args.sigma)) and xml_check[0] <= XML_MISMATCH_ALLOWED)
    print("AGREE" if agrees else "DISAGREE", f"(z map: {os.path.join(args.out_dir, 'zscore.exr')})")
    return 0 if agrees else 1


if __name__ == "__main__":
    sys.exit(main())
