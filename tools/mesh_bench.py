#!/usr/bin/env python3
"""Mesh load times (tools/mesh_bench.sh runs it): writes a height-field grid of about N triangles
as binary little-endian PLY and as OBJ (v and f, no normals) into DIR unless they are there, then
times each (reader, file) pair in interleaved rounds and prints a Markdown table of medians: wall
seconds, and the CPU seconds (user + system) of the whole process, which a loaded machine's
preemptions do not inflate.

    mesh_bench.py --mesh-load BIN --dir /tmp/penumbra_mesh_bench [--triangles 10000000] [--rounds 5]

Readers are those of BIN (tools/bench/meshes/mesh_load.cpp), timed in-process; `cat` is
`cat FILE > /dev/null` timed around the process: the speed at which the bytes come from the page
cache (the files were just written or read, so every figure is warm-cache). Needs numpy.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np


def grid(triangles):
    """Positions (float32, n×3) and triangles (int32, m×3) of a wavy square grid."""
    side = int(round((triangles / 2) ** 0.5))
    u, v = np.meshgrid(np.linspace(0, 1, side + 1, dtype=np.float64), np.linspace(0, 1, side + 1, dtype=np.float64))
    height = 0.05 * np.sin(17 * u) * np.cos(13 * v)
    positions = np.stack([u.ravel(), height.ravel(), v.ravel()], axis=1).astype(np.float32)
    k = np.arange(side * (side + 1)).reshape(side, side + 1)[:, :side].ravel()  # each quad's first corner
    a, b, c, d = k, k + 1, k + side + 2, k + side + 1
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int32)
    return positions, faces


def write_ply(path, positions, faces):
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(positions)}\n"
              "property float x\nproperty float y\nproperty float z\n"
              f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
    # A comment pads the header to a multiple of 4 bytes, so that the float rows lie aligned and
    # Penumbra's reader hands them to Embree where they lie (renderer/scene/ply_reader.h).
    padding = -(len(header) + len("comment \n")) % 4
    header = header.replace("element vertex", "comment " + "-" * padding + "\nelement vertex", 1)
    rows = np.empty(len(faces), dtype=[("n", "u1"), ("i", "<i4", 3)])
    rows["n"], rows["i"] = 3, faces
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(positions.astype("<f4").tobytes())
        f.write(rows.tobytes())


def write_obj(path, positions, faces):
    with open(path, "w") as f:
        for start in range(0, len(positions), 1 << 20):
            np.savetxt(f, positions[start:start + (1 << 20)], fmt="v %.7g %.7g %.7g")
        for start in range(0, len(faces), 1 << 20):
            np.savetxt(f, faces[start:start + (1 << 20)] + 1, fmt="f %d %d %d")


def run(mesh_load, reader, path):
    """(seconds, CPU seconds of the process, (triangles, vertices) or None) of one load."""
    command = ["cat", path] if reader == "cat" else [mesh_load, reader, path]
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL if reader == "cat" else subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    out, err = process.communicate()
    seconds = time.perf_counter() - start
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = usage.ru_utime + usage.ru_stime - run.cpu_so_far
    run.cpu_so_far = usage.ru_utime + usage.ru_stime
    if process.returncode != 0:
        sys.exit(f"{reader} {path}: {err.strip()}")
    if reader == "cat":
        return seconds, cpu, None
    inner, triangles, vertices = out.split()
    return float(inner), cpu, (int(triangles), int(vertices))


run.cpu_so_far = 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh-load", required=True)
    parser.add_argument("--dir", required=True)
    parser.add_argument("--triangles", type=int, default=10_000_000)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    os.makedirs(args.dir, exist_ok=True)
    ply, obj = (os.path.join(args.dir, f"grid_{args.triangles}.{ext}") for ext in ("ply", "obj"))
    # A file from before the padding (its body unaligned) is written again.
    aligned = os.path.exists(ply) and (open(ply, "rb").read(4096).find(b"end_header\n") + 11) % 4 == 0
    if not (aligned and os.path.exists(obj)):
        positions, faces = grid(args.triangles)
        write_ply(ply, positions, faces)
        write_obj(obj, positions, faces)
    cases = [("cat", ply), ("penumbra", ply), ("assimp", ply),
             ("cat", obj), ("penumbra", obj), ("tinyobj", obj), ("tinyobj-map", obj), ("assimp", obj)]
    times, cpus, counts = {c: [] for c in cases}, {c: [] for c in cases}, {}
    for _ in range(args.rounds):
        for case in cases:
            seconds, cpu, count = run(args.mesh_load, *case)
            times[case].append(seconds)
            cpus[case].append(cpu)
            counts[case] = count
    base = {path: statistics.median(times[("cat", path)]) for path in (ply, obj)}
    penumbra_ply = statistics.median(times[("penumbra", ply)])
    print(f"{args.rounds} interleaved rounds, medians; files in {args.dir}, warm page cache\n")
    print("| file | MiB | reader | median s | × cat of the file | × Penumbra binary PLY | MiB/s | median CPU s (process) | triangles, vertices |")
    print("|---|---|---|---|---|---|---|---|---|")
    for case in cases:
        reader, path = case
        m = statistics.median(times[case])
        mib = os.path.getsize(path) / 2**20
        count = "" if counts[case] is None else f"{counts[case][0]}, {counts[case][1]}"
        print(f"| {os.path.basename(path)} | {mib:.0f} | {reader} | {m:.3f} | {m / base[path]:.1f} | "
              f"{m / penumbra_ply:.1f} | {mib / m:.0f} | {statistics.median(cpus[case]):.2f} | {count} |")


if __name__ == "__main__":
    main()
