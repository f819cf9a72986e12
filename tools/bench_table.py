#!/usr/bin/env python3
"""Markdown table from penumbra_bench's JSON output (--benchmark_out_format=json).

One row per shape and geometry (analytic, or N triangles per shape), with the median ns per
ray of each query (intersect / occluded, hit / miss rays), the tessellation's silhouette error
relative to the shape's radius, and Embree's bytes per shape (BVH and buffers) and per triangle.
Benchmark names are <query>/<shape>/<hit|miss>/<analytic|tri:N> (tools/bench/shapes_bench.cpp).
Usage: bench_table.py RESULTS.json
"""
import json
import sys

QUERIES = [("intersect", "hit"), ("intersect", "miss"), ("occluded", "hit"), ("occluded", "miss")]


def medians(path):
    with open(path) as f:
        runs = json.load(f)["benchmarks"]
    # Without repetitions there are no aggregates; then each run stands for itself.
    if any(r.get("aggregate_name") == "median" for r in runs):
        runs = [r for r in runs if r.get("aggregate_name") == "median"]
    return {r["run_name"]: r for r in runs}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    runs = medians(sys.argv[1])
    rows = {}  # (shape, geometry) -> {query: run}
    for name, run in runs.items():
        query, shape, rays, geometry = name.split("/")
        rows.setdefault((shape, geometry), {})[(query, rays)] = run

    def order(key):
        shape, geometry = key
        return (shape, {"analytic": 0, "compact": 0.5}.get(geometry) or int(geometry.split(":")[1]))

    header = ["shape", "geometry", "silhouette error (of r)", "bytes/shape", "bytes/triangle"]
    header += [f"{q} {r} ns/ray" for q, r in QUERIES]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for key in sorted(rows, key=order):
        shape, geometry = key
        cells = rows[key]
        any_run = next(iter(cells.values()))
        triangles = any_run["triangles"]
        row = [shape, {"analytic": "analytic, expanded", "compact": "analytic, compact"}.get(geometry)
               or f"{int(triangles)} triangles",
               f"{any_run['silhouette_error']:.2e}" if triangles else "0 (exact)",
               f"{any_run['bytes_per_shape']:.0f}",
               f"{any_run['bytes_per_shape'] / triangles:.1f}" if triangles else "–"]
        row += [f"{cells[q]['ns_per_ray']:.0f}" if q in cells else "–" for q in QUERIES]
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
