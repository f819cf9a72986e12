"""The parts of a farm render as a Slurm job array, and the merges as a job that depends on it.

Written into the run folder (which must be on a file system the nodes share, as on any Slurm
cluster): slurm/render.sh, one array task per part (`penumbra ... --tile i/N --spp-split k/K -t
$SLURM_CPUS_PER_TASK -o parts/...`; penumbra writes atomically, so a part is there whole or not at
all), and slurm/merge.sh, one array task per frame (`penumbra merge`), submitted with
--dependency=afterok on the render arrays and --kill-on-invalid-dep=yes: when a part fails the
merge is cancelled rather than left pending forever. Without accounting (no slurmdbd) job states
come from squeue while the jobs run and from `scontrol show job` after (kept MinJobAge seconds),
and what counts is the files the jobs wrote. Running the command again submits only the missing
parts.
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import time

# Slurm's default MaxArraySize is 1001 (indices 0…1000); larger runs are several arrays.
ARRAY_CHUNK = 1000


def _sbatch(args, log):
    p = subprocess.run(["sbatch", "--parsable", *args], capture_output=True, text=True)
    if p.returncode != 0:
        log(f"error: sbatch failed: {p.stderr.strip()}")
        return None
    return p.stdout.strip().split(";")[0]  # "jobid" or "jobid;cluster"


def job_tasks(job_id):
    """{array task id: {field: value}} from scontrol show job (empty once Slurm forgot the job)."""
    p = subprocess.run(["scontrol", "show", "job", "-o", job_id], capture_output=True, text=True)
    tasks = {}
    for line in p.stdout.splitlines():
        fields = dict(re.findall(r"(\w+)=(\S*)", line))
        if "ArrayTaskId" in fields and fields["ArrayTaskId"].isdigit():
            tasks[int(fields["ArrayTaskId"])] = fields
    return tasks


def _case_script(header, cases, command):
    lines = ["#!/bin/bash", *header, "set -u", 'case "$SLURM_ARRAY_TASK_ID" in']
    for i, body in enumerate(cases):
        lines.append(f"  {i}) {body} ;;")
    lines += ['  *) echo "no task $SLURM_ARRAY_TASK_ID in this script" >&2; exit 2 ;;', "esac", command, ""]
    return "\n".join(lines)


class SlurmFarm:
    def __init__(self, run, log):
        self.run = run
        self.log = log
        self.render_jobs = []  # (job id, [parts in array order])
        self.merge_job = None

    def submit(self):
        run, o = self.run, self.run.options
        for tool in ("sbatch", "squeue", "scontrol"):
            if not shutil.which(tool):
                self.log(f"error: no {tool} on PATH: --slurm needs a Slurm client (Debian: slurm-client)")
                return False
        script_dir = os.path.join(run.workdir, "slurm")
        os.makedirs(script_dir, exist_ok=True)
        os.makedirs(run.logs_dir, exist_ok=True)
        threads = o.nthreads or 1
        todo = run.parts_to_render()
        penumbra = shlex.quote(o.penumbra)
        started = time.monotonic()
        for chunk_start in range(0, len(todo), ARRAY_CHUNK):
            chunk = todo[chunk_start:chunk_start + ARRAY_CHUNK]
            cases = [f"part=({' '.join(shlex.quote(a) for a in p.penumbra_args(run.scene, o.penumbra_args))}); "
                     f"out={shlex.quote(run.part_path(p))}" for p in chunk]
            script = os.path.join(script_dir, f"render{chunk_start // ARRAY_CHUNK}.sh")
            with open(script, "w") as f:
                f.write(_case_script([f"# tools/farm.py: one part of {run.workdir} per array task"], cases,
                                     f'exec {penumbra} "${{part[@]}}" -t "${{SLURM_CPUS_PER_TASK:-1}}" -q '
                                     f'--stats="${{out%.exr}}.json" -o "$out"'))
            job = _sbatch([f"--job-name=penumbra-render", f"--array=0-{len(chunk) - 1}", f"--cpus-per-task={threads}",
                           f"--chdir={run.workdir}", f"--output={run.logs_dir}/render-%A_%a.out", *o.sbatch, script],
                          self.log)
            if job is None:
                return False
            self.render_jobs.append((job, chunk))
        cases = [" ".join(shlex.quote(a) for a in run.merge_command(frame) if a != "-q") for frame in run.frames]
        script = os.path.join(script_dir, "merge.sh")
        with open(script, "w") as f:
            f.write(_case_script(["# tools/farm.py: one frame's penumbra merge per array task"],
                                 [f"mkdir -p {shlex.quote(os.path.dirname(os.path.abspath(fr.output)))} && exec {c}"
                                  for fr, c in zip(run.frames, cases)], ""))
        after = [f"--dependency=afterok:{':'.join(j for j, _ in self.render_jobs)}", "--kill-on-invalid-dep=yes"]
        self.merge_job = _sbatch(["--job-name=penumbra-merge", f"--array=0-{len(run.frames) - 1}",
                                  *(after if self.render_jobs else []), f"--chdir={run.workdir}",
                                  f"--output={run.logs_dir}/merge-%A_%a.out", *o.sbatch, script], self.log)
        if self.merge_job is None:
            return False
        run.summary["slurm"] = {"render_jobs": [j for j, _ in self.render_jobs], "merge_job": self.merge_job,
                                "submit_seconds": time.monotonic() - started, "cpus_per_task": threads}
        self.log(f"submitted {len(todo)} parts as job{'s' if len(self.render_jobs) > 1 else ''} "
                 f"{', '.join(j for j, _ in self.render_jobs) or '(none)'} and the merge{'s' if len(run.frames) > 1 else ''} "
                 f"as job {self.merge_job} (afterok); logs in {run.logs_dir}")
        return True

    def _active(self):
        ids = ",".join([j for j, _ in self.render_jobs] + [self.merge_job])
        p = subprocess.run(["squeue", "-h", "-j", ids, "-o", "%i %T"], capture_output=True, text=True)
        return p.stdout.split() if p.returncode == 0 else []

    def wait(self, poll=0.5):
        run = self.run
        parts = [p for _, chunk in self.render_jobs for p in chunk]
        started, seen = time.monotonic(), 0
        while self._active():
            present = sum(os.path.exists(run.part_path(p)) for p in parts)
            if present > seen:
                seen = present
                self.log(f"[{seen}/{len(parts)}] parts rendered")
            time.sleep(poll)
        run.summary["seconds"]["render_and_merge"] = time.monotonic() - started
        for job, chunk in self.render_jobs:
            tasks = job_tasks(job)
            for i, p in enumerate(chunk):
                record, t = run.part_record(p), tasks.get(i, {})
                record.update(job=f"{job}_{i}", state=t.get("JobState"), exit_code=t.get("ExitCode"),
                              node=t.get("NodeList"), done=os.path.exists(run.part_path(p)))
                stats = os.path.splitext(run.part_path(p))[0] + ".json"
                if os.path.exists(stats):
                    with open(stats) as f:
                        record["render_seconds"] = json.load(f)["seconds"]["render"]
                if not record["done"]:
                    log = os.path.join(run.logs_dir, f"render-{job}_{i}.out")
                    record["log"] = log
                    self.log(f"{p.name} FAILED ({t.get('JobState', 'state unknown')}, exit {t.get('ExitCode', '?')}); "
                             f"log {log}: {_tail(log)}")
        merges = job_tasks(self.merge_job)
        for i, frame in enumerate(run.frames):
            t = merges.get(i, {})
            ok = t.get("JobState") == "COMPLETED" and os.path.exists(frame.output)
            log = os.path.join(run.logs_dir, f"merge-{self.merge_job}_{i}.out")
            entry = {"frame": frame.frame, "output": frame.output, "ok": ok, "job": f"{self.merge_job}_{i}",
                     "state": t.get("JobState"), "log": log}
            m = re.search(r"channels, ([0-9.]+) s", _tail(log, 3))
            if m:
                entry["merge_seconds"] = float(m.group(1))
            if not ok:
                entry["error"] = f"merge {t.get('JobState', 'not run')} ({t.get('Reason', '')}): {_tail(log)}"
                self.log(f"merge of {frame.output}: {entry['error']}")
            elif not run.options.keep_parts:
                for p in frame.parts:
                    for path in (run.part_path(p), os.path.splitext(run.part_path(p))[0] + ".json"):
                        if os.path.exists(path):
                            os.remove(path)
            run.summary["frames"].append(entry)


def _tail(path, lines=4):
    try:
        with open(path, errors="replace") as f:
            return " | ".join(f.read().strip().splitlines()[-lines:])
    except OSError:
        return "(no log)"
