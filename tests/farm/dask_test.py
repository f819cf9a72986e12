#!/usr/bin/env python3
"""tools/farm.py on a real Dask cluster on loopback.

1. A standalone cluster as a farm runs one (`dask scheduler` and 3 `dask worker --nthreads 1`
   processes with nannies, every port on 127.0.0.1 chosen by the OS, started from a folder where
   the farm's package is not importable, so its task travels by value) renders the default scene
   as 8 tiles through --scheduler. While tile 1 renders, the worker running it is SIGKILLed: its
   penumbra must die with it (no orphan goes on writing), tile 1 must be rendered again by
   another worker, and the merge must equal the single-process render bit for bit.
2. A local cluster (no --scheduler, 2 workers) renders 2 frames (a --frame-set camera path) × 2
   tiles × 2 spp parts, with a penumbra that fails on its first try of one part: the part is
   tried again on the other worker, and each frame equals its single-process render within the
   merge's float bound for spp parts (bit for bit in Z and spp.Y).

Exit 0 pass, 1 fail, 77 skipped (Dask not importable, or the cluster cannot start here).
Run by ctest through tests/farm/run.sh, which installs Dask into the tools venv.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

from support import ROOT, SCENE, Checks, arguments, farm, log, render, same_image, skip, temp_folder

try:
    import numpy
    import OpenEXR
    import psutil
    import distributed  # noqa: F401
except ImportError as e:
    skip(f"cannot import the test's Python packages with {sys.executable}: {e}")

SMALL = ["--resolution", "192x144", "--spp", "64", "--aovs", "depth,normal,albedo,samples,spp,error"]


def dask_command():
    command = os.path.join(os.path.dirname(sys.executable), "dask")
    if not os.access(command, os.X_OK):
        skip(f"no `dask` command beside {sys.executable}")
    return command


class StandaloneCluster:
    """`dask scheduler` + N `dask worker` process groups, killed as groups at the end."""

    def __init__(self, folder, workers):
        dask = dask_command()
        env = dict(os.environ, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="3",
                   DASK_DISTRIBUTED__SCHEDULER__WORKER_TTL="30s", DASK_TEMPORARY_DIRECTORY=folder)
        self.scheduler_file = os.path.join(folder, "scheduler.json")
        self.procs = []

        def start(args, name):
            out = open(os.path.join(folder, f"{name}.log"), "w")
            self.procs.append(subprocess.Popen([dask, *args], stdout=out, stderr=subprocess.STDOUT, env=env, cwd=folder,
                                               start_new_session=True))

        start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--dashboard-address", "127.0.0.1:0",
               "--scheduler-file", self.scheduler_file], "scheduler")
        deadline = time.monotonic() + 60
        while not os.path.exists(self.scheduler_file):
            if self.procs[0].poll() is not None or time.monotonic() > deadline:
                self.close()
                skip("dask scheduler did not start: " + open(os.path.join(folder, "scheduler.log")).read()[-500:])
            time.sleep(0.05)
        time.sleep(0.2)  # the file is written before it is complete
        with open(self.scheduler_file) as f:
            self.address = json.load(f)["address"]
        for k in range(workers):
            start(["worker", "--scheduler-file", self.scheduler_file, "--name", f"w{k}", "--host", "127.0.0.1",
                   "--nthreads", "1", "--nanny", "--dashboard-address", "127.0.0.1:0", "--local-directory", folder],
                  f"worker{k}")

    def wait_for_workers(self, n, timeout=60):
        from distributed import Client
        with Client(self.address, timeout="10s") as client:
            client.wait_for_workers(n, timeout=timeout)

    def close(self):
        for p in self.procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        deadline = time.monotonic() + 15
        for p in self.procs:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def penumbra_processes(penumbra, needle):
    """Running processes of this penumbra binary whose arguments contain `needle` (a list)."""
    found = []
    for p in psutil.process_iter(["cmdline", "status"]):
        try:
            cmd = p.info["cmdline"] or []
            if cmd and cmd[0] == penumbra and p.info["status"] != psutil.STATUS_ZOMBIE:
                if any(cmd[i:i + len(needle)] == needle for i in range(len(cmd))):
                    found.append(p)
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
    return found


def killed_worker_case(a, tmp, check):
    log("case 1: standalone cluster, 3 workers, 8 tiles, a worker killed mid-render")
    reference = render(a.penumbra, SMALL, os.path.join(tmp, "reference.exr"))
    os.makedirs(os.path.join(tmp, "cluster"))
    cluster = StandaloneCluster(os.path.join(tmp, "cluster"), 3)
    try:
        try:
            cluster.wait_for_workers(3)
        except Exception as e:
            skip(f"3 Dask workers did not connect on 127.0.0.1: {e!r}")
        output = os.path.join(tmp, "out", "tiles.exr")
        proc = subprocess.Popen([sys.executable, os.path.join(ROOT, "tools", "farm.py"), SCENE, "-o", output,
                                 "--tiles", "8", "--scheduler", cluster.address, "--nthreads", "1", "--penumbra", a.penumbra,
                                 "--", *SMALL], stderr=subprocess.PIPE, text=True)
        victim = None
        deadline = time.monotonic() + 120
        while victim is None and time.monotonic() < deadline and proc.poll() is None:
            running = penumbra_processes(a.penumbra, ["--tile", "1/8"])
            if running:
                renderer = running[0]
                victim = renderer.parent()
                victim.send_signal(signal.SIGKILL)
                log(f"  SIGKILL worker pid {victim.pid} while it renders tile 1 (penumbra pid {renderer.pid})")
            time.sleep(0.005)
        err = proc.communicate(timeout=180)[1]
        for line in err.strip().splitlines():
            log(f"    | {line}")
        check("farm.py exits 0", proc.returncode == 0, f"exit {proc.returncode}")
        if not check("tile 1's worker was killed mid-render", victim is not None):
            return
        time.sleep(0.5)
        check("the killed worker's penumbra died with it", not renderer.is_running() or
              renderer.status() == psutil.STATUS_ZOMBIE)
        summary = json.load(open(os.path.join(tmp, "out", "tiles.farm", "summary.json")))
        parts = {p["tile"]: p for p in summary["parts"]}
        check("all 8 tiles rendered", sorted(parts) == list(range(8)) and all(p["done"] for p in parts.values()))
        check("tile 1 rendered by another worker", parts[1].get("pid") not in (None, victim.pid), parts[1])
        check("merge equals the single-process render bit for bit", same_image(output, reference))
        check("no penumbra left running", not penumbra_processes(a.penumbra, [SCENE]))
        check("parts removed after the merge", not os.listdir(os.path.join(tmp, "out", "tiles.farm", "parts")))
    finally:
        cluster.close()


def retry_and_frames_case(a, tmp, check):
    log("case 2: local cluster, 2 workers, 2 frames × 2 tiles × 2 spp parts, one part failing once")
    frame_set = "camera.position=[{6*sin(f/4):.4f}, 1.5, {-6*cos(f/4):.4f}]"
    args = ["--resolution", "96x72", "--spp", "16", "--aovs", "depth,spp", "--set", "output.format=float"]
    marker = os.path.join(tmp, "failed-once")
    flaky = os.path.join(tmp, "flaky-penumbra")
    with open(flaky, "w") as f:  # fails the first time it is asked for tile 1 of spp part 0
        f.write(f"""#!/bin/bash
case " $* " in *" --tile 1/2 --spp-split 0/2 "*)
  if mkdir {marker} 2>/dev/null; then echo "flaky: failing once on purpose" >&2; exit 3; fi ;;
esac
exec {a.penumbra} "$@"
""")
    os.chmod(flaky, 0o755)
    output = os.path.join(tmp, "frames", "f_##.exr")
    p = farm([SCENE, "-o", output, "--frames", "0-1", "--frame-set", frame_set, "--tiles", "2",
              "--spp-splits", "2", "--workers", "2", "--penumbra", flaky, "--", *args])
    check("farm.py exits 0", p.returncode == 0, f"exit {p.returncode}")
    summary = json.load(open(os.path.join(tmp, "frames", "f.farm", "summary.json")))
    flaky_part = [r for r in summary["parts"] if r["frame"] == 0 and r["tile"] == 1 and r["spp_part"] == 0][0]
    check("the failed part was tried again and rendered", flaky_part["attempts"] == 2 and flaky_part["done"], flaky_part)
    failures = flaky_part.get("failures", [])
    check("the retry ran on the other worker", len(failures) == 1 and failures[0]["worker"] != flaky_part.get("worker"),
          flaky_part)
    n, parts, u = 16, 2, 2.0 ** -24
    for f in (0, 1):
        position = f"camera.position=[{6 * numpy.sin(f / 4):.4f}, 1.5, {-6 * numpy.cos(f / 4):.4f}]"
        reference = render(a.penumbra, [*args, "--set", position], os.path.join(tmp, f"reference{f}.exr"))
        merged = os.path.join(tmp, "frames", f"f_{f:02d}.exr")
        if not check(f"frame {f} written", os.path.exists(merged)):
            continue
        ref = OpenEXR.File(reference, separate_channels=True).channels()
        out = OpenEXR.File(merged, separate_channels=True).channels()
        exact = all(numpy.array_equal(ref[c].pixels, out[c].pixels) for c in ("Z", "spp.Y"))
        check(f"frame {f}: Z and spp.Y equal the single-process render", exact)
        worst = 0.0
        for c in "RGBA":
            x, y = ref[c].pixels.astype(numpy.float64), out[c].pixels.astype(numpy.float64)
            worst = max(worst, float(numpy.max(numpy.abs(x - y) / numpy.maximum(numpy.maximum(abs(x), abs(y)), 1e-30))))
        bound = (2 * n + parts + 3) * u
        check(f"frame {f}: R, G, B, A within (2n + K + 3)·2^-24 of it (worst {worst:.2e} ≤ {bound:.2e})", worst <= bound)


def main():
    a = arguments(__doc__)
    tmp = temp_folder("penumbra-farm-dask-")
    check = Checks()
    started = time.monotonic()
    try:
        killed_worker_case(a, tmp, check)
        retry_and_frames_case(a, tmp, check)
    finally:
        if a.keep:
            log(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    log(f"dask_test: {time.monotonic() - started:.1f} s")
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
