#!/usr/bin/env python3
"""Converts a Wavefront OBJ mesh (v, vn, f) to PLY, for scenes that load faster from binary PLY.

    obj_to_ply.py IN.obj OUT.ply [--format binary_little_endian|binary_big_endian|ascii]

Each distinct (position, normal) pair of the faces' corners becomes one PLY vertex, numbered as
Penumbra's OBJ reader numbers them: in order of first use by the triangles it cuts the polygons
into (a quad along its shorter diagonal, in float32 arithmetic; larger polygons as fans) — Embree's
BVH, and so the image's last bits, depend on the numbering. Normals are written when every corner
has one (as the OBJ reader keeps them). Faces stay polygons, so Penumbra triangulates them as it
does the OBJ's. ASCII output keeps
the OBJ's number text; binary output stores each number correctly rounded to float32 (exact
rational arithmetic), the value Penumbra's std::from_chars reading of the OBJ gives. Statements
other than v, vn and f are dropped. Independent of Penumbra's C++ readers: a ctest
(tools/test_ply_meshes.sh) renders the converted meshes against the OBJ ones.
"""
import argparse
import struct
import sys
from fractions import Fraction


def float32_bits(text):
    """The IEEE binary32 bits nearest to the decimal `text` (ties to even), as an int."""
    exact = Fraction(text)
    # The float of the double is at most one ulp from the nearest float (double rounding).
    bits = struct.unpack("<I", struct.pack("<f", float(text)))[0]
    best = None
    for b in (bits - 1, bits, bits + 1):
        if not 0 <= b <= 0xFFFFFFFF or (b & 0x7F800000) == 0x7F800000:
            continue
        value = struct.unpack("<f", struct.pack("<I", b))[0]
        # b - 1 and b + 1 step across zero or the sign for values near 0; the distance sorts them out.
        key = (abs(Fraction(value) - exact), b & 1)
        if best is None or key < best[0]:
            best = (key, b)
    return best[1]


def float32(bits):
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def f32(x):
    """x rounded to float32; after one +, - or * of float32 values in double, the float32 result of
    that operation (double has more than 2·24 + 2 bits, so the double rounding is harmless)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def triangles(corner_positions):
    """Corner numbers of the triangles Penumbra cuts a polygon into (scene/polygon_triangles.h)."""
    n = len(corner_positions)
    if n == 4:
        def length_squared(a, b):
            d = [f32(b[k] - a[k]) for k in range(3)]
            return f32(f32(f32(d[0] * d[0]) + f32(d[1] * d[1])) + f32(d[2] * d[2]))
        p = corner_positions
        if length_squared(p[0], p[2]) < length_squared(p[1], p[3]):
            return [(0, 1, 2), (0, 2, 3)]
        return [(0, 1, 3), (1, 2, 3)]
    return [(0, k, k + 1) for k in range(1, n - 1)]


def read_obj(path):
    positions, normals, faces = [], [], []
    with open(path) as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            if words[0] == "v":
                positions.append(words[1:4])
            elif words[0] == "vn":
                normals.append(words[1:4])
            elif words[0] == "f":
                corners = []
                for corner in words[1:]:
                    parts = corner.split("/")
                    p = int(parts[0])
                    n = int(parts[2]) if len(parts) == 3 and parts[2] else None
                    p = p - 1 if p > 0 else len(positions) + p
                    if n is not None:
                        n = n - 1 if n > 0 else len(normals) + n
                    corners.append((p, n))
                faces.append(corners)
    return positions, normals, faces


def to_ply(positions, normals, faces, fmt):
    with_normals = all(n is not None for face in faces for _, n in face)
    vertex_of, vertices, out_faces = {}, [], []
    for face in faces:
        keys = [(p, n if with_normals else None) for p, n in face]
        corner_positions = [[float32(float32_bits(x)) for x in positions[p]] for p, _ in face]
        for triangle in triangles(corner_positions):
            for k in triangle:
                if keys[k] not in vertex_of:
                    vertex_of[keys[k]] = len(vertices)
                    p, n = keys[k]
                    vertices.append(positions[p] + (normals[n] if with_normals else []))
        out_faces.append([vertex_of[key] for key in keys])

    header = [f"ply\nformat {fmt} 1.0\ncomment converted by tools/obj_to_ply.py\n",
              f"element vertex {len(vertices)}\nproperty float x\nproperty float y\nproperty float z\n"]
    if with_normals:
        header.append("property float nx\nproperty float ny\nproperty float nz\n")
    header.append(f"element face {len(out_faces)}\nproperty list uchar int vertex_indices\nend_header\n")
    data = "".join(header).encode()
    if fmt == "ascii":
        rows = [" ".join(v) for v in vertices] + [" ".join(map(str, [len(f)] + f)) for f in out_faces]
        return data + ("\n".join(rows) + "\n").encode()
    order = "<" if fmt == "binary_little_endian" else ">"
    body = bytearray()
    for v in vertices:
        body += struct.pack(order + "%dI" % len(v), *(float32_bits(x) for x in v))
    for f in out_faces:
        if len(f) > 255:
            sys.exit("obj_to_ply.py: a face of more than 255 corners")
        body += struct.pack(order + "B%di" % len(f), len(f), *f)
    return data + bytes(body)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("obj")
    parser.add_argument("ply")
    parser.add_argument("--format", default="binary_little_endian",
                        choices=["binary_little_endian", "binary_big_endian", "ascii"])
    args = parser.parse_args()
    with open(args.ply, "wb") as f:
        f.write(to_ply(*read_obj(args.obj), args.format))


if __name__ == "__main__":
    main()
