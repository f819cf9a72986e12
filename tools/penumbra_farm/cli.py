"""tools/farm.py's command line; see the README's "Rendering on a farm"."""
import argparse
import os
import subprocess
import sys

from penumbra_farm import jobs
from penumbra_farm.run import Run

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

USAGE_EXAMPLES = """
examples:
  tools/farm.sh scenes/default.json -o out/default.exr --tiles 8 --workers 2
  tools/farm.sh scenes/default.json -o 'out/orbit_####.exr' --frames 0-23 \\
      --frame-set 'camera.position=[{6*sin(tau*f/24):.4f}, 1.5, {-6*cos(tau*f/24):.4f}]' \\
      --scheduler tcp://head:8786
  tools/farm.sh scenes/seed.json -o out/seed.exr --tiles 16 --spp-splits 2 --slurm --nthreads 8 -- --spp 256
Arguments after -- go to every penumbra render (e.g. --spp 64 --aovs depth,normal).
"""


def parse(argv):
    ap = argparse.ArgumentParser(
        prog="tools/farm.sh", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=USAGE_EXAMPLES,
        description="Render a Penumbra scene, or a frame range, across a Dask cluster or as a Slurm job array, "
                    "as tiles and spp parts that penumbra merge puts together.")
    ap.add_argument("scene", help="the scene file (workers need it, and its meshes, at the same path)")
    ap.add_argument("-o", "--output", required=True,
                    help="the merged EXR; with --frames a pattern whose run of '#' is the frame number")
    ap.add_argument("--tiles", type=int, default=1, help="bands of rows per frame (penumbra --tile i/N)")
    ap.add_argument("--spp-splits", type=int, default=1, help="parts of each pixel's samples (penumbra --spp-split)")
    ap.add_argument("--frames", help="frame numbers: N, A-B, A-B:STEP, comma-separated")
    ap.add_argument("--frame-set", action="append", default=[], metavar="KEY=TEMPLATE",
                    help="a --set per frame; {expression[:format]} in f is evaluated (math functions allowed)")
    engine = ap.add_argument_group("engine")
    engine.add_argument("--scheduler", help="Dask scheduler address (tcp://host:8786); default: a local cluster")
    engine.add_argument("--workers", type=int, default=1, help="workers of the local cluster (default 1)")
    engine.add_argument("--nthreads", type=int, default=0,
                        help="penumbra threads per part; default: the worker's cores / its task slots "
                             "(local cluster: cores / --workers; Slurm: 1, as --cpus-per-task)")
    engine.add_argument("--retries", type=int, default=2, help="retries of a part whose penumbra fails (Dask)")
    engine.add_argument("--allowed-failures", type=int, default=3,
                        help="worker deaths a part may cause before it fails (local cluster)")
    engine.add_argument("--worker-timeout", type=float, default=60, help="seconds to wait for workers")
    engine.add_argument("--slurm", action="store_true", help="submit a Slurm job array and a dependent merge job")
    engine.add_argument("--sbatch", action="append", default=[], metavar="ARG",
                        help="an extra sbatch argument for the jobs, e.g. --sbatch=--partition=render")
    engine.add_argument("--no-wait", action="store_true", help="Slurm: submit and exit, do not wait for the jobs")
    ap.add_argument("--penumbra", default=os.path.join(ROOT, "build", "penumbra"),
                    help="the penumbra binary, at this path on every machine (default: this checkout's build)")
    ap.add_argument("--workdir", help="the run's folder (parts, logs, summary); default OUTPUT_DIR/STEM.farm")
    ap.add_argument("--summary", help="where to write the summary JSON (default WORKDIR/summary.json)")
    ap.add_argument("--keep-parts", action="store_true", help="keep the parts after merging")
    split = argv.index("--") if "--" in argv else len(argv)
    o = ap.parse_args(argv[:split])
    o.penumbra_args = argv[split + 1:]
    o.penumbra = os.path.abspath(o.penumbra)
    if not o.workdir:
        stem = os.path.splitext(os.path.basename(o.output))[0].replace("#", "").rstrip("._-") or "frames"
        o.workdir = os.path.join(os.path.dirname(os.path.abspath(o.output)), stem + ".farm")
    for name in ("workers", "retries"):
        if getattr(o, name) < (1 if name == "workers" else 0):
            ap.error(f"--{name} must be at least {1 if name == 'workers' else 0}")
    return o


def check_scene(o, frames):
    """penumbra --check of the first and last part, here, so that a scene error stops the run
    before any engine sees it (it would fail on every worker alike)."""
    if not os.access(o.penumbra, os.X_OK):
        return f"no penumbra binary at {o.penumbra} (build it with tools/setup.sh, or give --penumbra)"
    for part in {frames[0].parts[0], frames[-1].parts[-1]}:
        p = subprocess.run([o.penumbra, *part.penumbra_args(os.path.abspath(o.scene), o.penumbra_args), "--check", "-q"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            return p.stderr.strip() or f"penumbra --check exited {p.returncode}"
    return None


def main(argv=None):
    o = parse(sys.argv[1:] if argv is None else argv)

    def log(message):
        print(f"farm: {message}", file=sys.stderr, flush=True)

    try:
        jobs.check_extra_args(o.penumbra_args)
        frames = jobs.plan(o.output, jobs.parse_frames(o.frames) if o.frames else None, o.tiles, o.spp_splits,
                           o.frame_set)
    except ValueError as e:
        log(f"error: {e}")
        return 2
    problem = check_scene(o, frames)
    if problem:
        log(f"error: {problem}")
        return 1
    run = Run(o, frames, log)
    log(f"{len(frames)} frame(s) × {o.tiles} tile(s) × {o.spp_splits} spp part(s) = "
        f"{sum(len(f.parts) for f in frames)} parts; run folder {run.workdir}")
    if o.slurm:
        from penumbra_farm.slurm_farm import SlurmFarm
        farm = SlurmFarm(run, log)
        if not farm.submit():
            return 1
        if o.no_wait:
            return 0
        farm.wait()
    else:
        try:
            from penumbra_farm.dask_farm import DaskFarm
        except ImportError as e:
            log(f"error: cannot import Dask ({e}); tools/farm.sh installs it (pip install distributed)")
            return 1
        farm = DaskFarm(run, log)
        try:
            farm.start()
            farm.render()
        except KeyboardInterrupt:
            log("interrupted: stopping the cluster (parts rendered so far are kept)")
            return 130
        except OSError as e:
            log(f"error: {e}")
            return 1
        finally:
            farm.stop()
    return 0 if run.finish() else 1
