#!/usr/bin/env python3
"""tools/farm.py --slurm against a real single-node Slurm (slurmctld + slurmd + munged, private to
a temporary folder: tools/penumbra_farm/local_slurm.py), installed from Debian's slurm-wlm and
munge when missing.

1. 8 tiles as a job array and the merge as a job depending on it (afterok): the merge equals the
   single-process render bit for bit, every array task COMPLETED.
2. One tile's penumbra fails: farm.py exits 1 naming the part and its log, the merge job is
   cancelled (DependencyNeverSatisfied) rather than left pending, and no output is written. The
   same command again submits only the missing part, and then the merge succeeds.

Exit 0 pass, 1 fail, 77 skipped (not root, packages not installable, or the daemons cannot start
here; the reason is printed). The cluster is stopped and every process of it is gone at the end.
"""
import json
import os
import shutil
import sys
import time

from support import SCENE, Checks, arguments, farm, log, render, same_image, skip, temp_folder

from penumbra_farm.local_slurm import LocalSlurm, Unavailable, ensure_installed

SMALL = ["--resolution", "96x72", "--spp", "4", "--aovs", "depth,normal"]


def summary_of(workdir):
    with open(os.path.join(workdir, "summary.json")) as f:
        return json.load(f)


def array_case(a, tmp, env, check):
    log("case 1: 8 tiles as a job array, merged by a dependent job")
    reference = render(a.penumbra, SMALL, os.path.join(tmp, "reference.exr"))
    output = os.path.join(tmp, "one", "tiles.exr")
    p = farm([SCENE, "-o", output, "--tiles", "8", "--slurm", "--penumbra", a.penumbra, "--", *SMALL], env=env)
    check("farm.py exits 0", p.returncode == 0, f"exit {p.returncode}")
    s = summary_of(os.path.join(tmp, "one", "tiles.farm"))
    check("every array task COMPLETED with exit 0:0",
          [(r["state"], r["exit_code"]) for r in s["parts"]] == [("COMPLETED", "0:0")] * 8, s["parts"])
    check("merge job COMPLETED", s["frames"][0].get("state") == "COMPLETED", s["frames"])
    check("merge equals the single-process render bit for bit", same_image(output, reference))


def failure_case(a, tmp, env, check):
    log("case 2: a tile fails; the merge is cancelled; the same command again renders only that tile")
    broken = os.path.join(tmp, "broken-penumbra")
    with open(broken, "w") as f:
        f.write(f"""#!/bin/bash
case " $* " in *" --tile 2/4 "*) echo "broken: tile 2 fails on purpose" >&2; exit 3 ;; esac
exec {a.penumbra} "$@"
""")
    os.chmod(broken, 0o755)
    output = os.path.join(tmp, "two", "tiles.exr")
    workdir = os.path.join(tmp, "two", "tiles.farm")
    started = time.monotonic()
    p = farm([SCENE, "-o", output, "--tiles", "4", "--slurm", "--penumbra", broken, "--", *SMALL], env=env)
    check("farm.py exits 1", p.returncode == 1, f"exit {p.returncode}")
    check("it names the failed part and its log", "tiles.t2of4.s0of1 FAILED" in p.stderr and "render-" in p.stderr)
    s = summary_of(workdir)
    failed = [r for r in s["parts"] if not r["done"]]
    check("only tile 2 failed, FAILED with exit 3:0",
          [(r["tile"], r["state"], r["exit_code"]) for r in failed] == [(2, "FAILED", "3:0")], failed)
    check("the merge was cancelled, not left pending", s["frames"][0].get("state") == "CANCELLED", s["frames"])
    check("no output written", not os.path.exists(output))
    log(f"  failure seen after {time.monotonic() - started:.1f} s")
    p = farm([SCENE, "-o", output, "--tiles", "4", "--slurm", "--penumbra", a.penumbra, "--", *SMALL], env=env)
    check("the same command again exits 0", p.returncode == 0, f"exit {p.returncode}")
    s = summary_of(workdir)
    check("it rendered only the missing tile", [r["tile"] for r in s["parts"] if not r.get("reused")] == [2], s["parts"])
    check("and merged the image", same_image(output, render(a.penumbra, SMALL, os.path.join(tmp, "reference2.exr"))))


def main():
    a = arguments(__doc__)
    try:
        ensure_installed()
    except Unavailable as e:
        skip(str(e))
    tmp = temp_folder("penumbra-farm-slurm-")
    cluster = LocalSlurm(os.path.join(tmp, "cluster"))
    check = Checks()
    started = time.monotonic()
    try:
        try:
            cluster.up()
        except Unavailable as e:
            skip(f"a private Slurm does not start here: {e}")
        log(f"slurm up in {time.monotonic() - started:.1f} s")
        array_case(a, tmp, cluster.env(), check)
        failure_case(a, tmp, cluster.env(), check)
    finally:
        down = time.monotonic()
        left = cluster.down()
        check("the cluster is stopped and none of its processes is left", not left, left)
        log(f"slurm down in {time.monotonic() - down:.1f} s")
        if a.keep:
            log(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    log(f"slurm_test: {time.monotonic() - started:.1f} s")
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
