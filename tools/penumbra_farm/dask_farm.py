"""The parts of a farm render as Dask tasks, one penumbra process each.

Cluster: the scheduler given (`--scheduler tcp://host:8786`), or a LocalCluster on 127.0.0.1
(every port, the dashboard's too, chosen by the OS on loopback). A task renders its part into the
worker's local directory and returns the EXR's bytes, so the workers need the penumbra binary and
the scene at the same paths as the client, but no shared output folder. The client writes each
part into the run's parts folder (temporary name, then rename) and merges a frame with `penumbra
merge` as soon as its last part is in.

Failures: a worker that dies while rendering (killed, out of memory, lost) makes the scheduler
run the task elsewhere (up to distributed.scheduler.allowed-failures deaths, then KilledWorker);
its penumbra dies with it (process.py). A penumbra that exits non-zero is tried again, up to
`retries` times, preferring workers it has not failed on. Results are taken as they complete and
released at once: a finished part held only by a worker that dies later is not rendered again.
"""
import logging
import os
import shutil
import socket
import tempfile
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

from penumbra_farm.process import run as run_process, tail


def render_part(args, penumbra, threads):
    """The task, run on a worker: penumbra ARGS -t THREADS into a temporary folder of the worker.
    Returns what happened, with the EXR's bytes and the --stats JSON when it succeeded."""
    import json
    from distributed import get_worker

    worker = get_worker()
    if not threads:  # the worker's cores, shared among the tasks it runs at once
        threads = max(1, len(os.sched_getaffinity(0)) // max(1, worker.state.nthreads))
    folder = tempfile.mkdtemp(prefix="penumbra-part-", dir=worker.local_directory)
    try:
        exr, stats = os.path.join(folder, "part.exr"), os.path.join(folder, "stats.json")
        status, _, err, seconds = run_process([penumbra, *args, "-t", str(threads), "-q", f"--stats={stats}", "-o", exr])
        result = {"worker": worker.address, "host": socket.gethostname(), "pid": os.getpid(), "threads": threads,
                  "seconds": seconds, "status": status, "stderr": tail(err)}
        if status == 0:
            with open(exr, "rb") as f:
                result["exr"] = f.read()
            with open(stats) as f:
                result["stats"] = json.load(f)
        return result
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def by_value(function):
    """`function` wrapped in one made at run time. Dask tries plain pickle first, which sends a
    module's function by name, and the scheduler and workers of a farm cannot import this package;
    a function made at run time cannot be sent by name, so Dask sends it with cloudpickle, by
    value, with the functions of this package it calls (register_pickle_by_value)."""
    def task(*args):
        return function(*args)
    return task


def write_atomically(path, data):
    temp = f"{path}.tmp-{os.getpid()}"
    with open(temp, "wb") as f:
        f.write(data)
    os.replace(temp, path)


class DaskFarm:
    """One run: connects or starts the cluster, renders every part, merges every frame."""

    def __init__(self, run, log):
        self.run = run      # farm.Run: options, frames, folders, summary
        self.log = log
        self.cluster = None
        self.client = None

    def start(self):
        import dask
        from distributed import Client, LocalCluster
        import cloudpickle
        import penumbra_farm

        # The scheduler and remote workers have no copy of this package: its functions go by value.
        cloudpickle.register_pickle_by_value(penumbra_farm)
        o = self.run.options
        started = time.monotonic()
        # A hung worker (stopped, partitioned) is given up after worker-ttl; the default is 5 minutes.
        config = {"distributed.scheduler.allowed-failures": o.allowed_failures,
                  "distributed.scheduler.worker-ttl": "60s",
                  "temporary-directory": self.run.scratch_dir}
        with dask.config.set(config):
            if o.scheduler:
                self.client = Client(o.scheduler, timeout="10s")
            else:
                self.cluster = LocalCluster(n_workers=o.workers, threads_per_worker=1, processes=True,
                                            host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                            local_directory=self.run.scratch_dir, silence_logs=logging.ERROR)
                self.client = Client(self.cluster)
        self.client.wait_for_workers(1 if o.scheduler else o.workers, timeout=o.worker_timeout)
        workers = self.client.scheduler_info()["workers"]
        self.run.summary["cluster"] = {
            "scheduler": self.client.scheduler.address, "local": o.scheduler is None, "workers": len(workers),
            "task_slots": sum(w["nthreads"] for w in workers.values()), "start_seconds": time.monotonic() - started}
        self.log(f"cluster {self.client.scheduler.address}: {len(workers)} workers "
                 f"({'local' if o.scheduler is None else 'given'}), up in {time.monotonic() - started:.2f} s")

    def stop(self):
        try:
            if self.client is not None:
                self.client.close()
        finally:
            if self.cluster is not None:
                self.cluster.close()

    def render(self):
        from distributed import as_completed

        o, run = self.run.options, self.run
        run_id = uuid.uuid4().hex[:8]  # keys must be unique on a scheduler other runs share
        todo = run.parts_to_render()
        futures = {}  # future → (part, attempt, workers it failed on)
        task = by_value(render_part)
        merges = ThreadPoolExecutor(max_workers=1)
        pending_merges = []

        def submit(part, attempt, failed_on):
            # A retry prefers the workers it has not failed on (a preference: any worker may
            # take it when those are gone).
            elsewhere = [w for w in self.client.scheduler_info()["workers"] if w not in failed_on] if failed_on else []
            placement = dict(workers=elsewhere, allow_other_workers=True) if elsewhere else {}
            fut = self.client.submit(task, part.penumbra_args(run.scene, o.penumbra_args), o.penumbra,
                                     threads, key=f"penumbra-{run_id}-{part.name}-{attempt}", pure=False,
                                     priority=-run.frame_index(part), **placement)
            futures[fut] = (part, attempt, failed_on)
            return fut

        # A local cluster's workers share this machine's cores; a remote worker shares its own.
        threads = o.nthreads or (0 if o.scheduler else max(1, len(os.sched_getaffinity(0)) // o.workers))
        started = time.monotonic()
        queue = as_completed([submit(p, 1, []) for p in todo])
        for frame in run.frames:  # frames whose parts were all there from a previous run
            if run.frame_ready(frame):
                pending_merges.append(merges.submit(run.merge, frame))
        done = 0
        for fut in queue:
            part, attempt, failed_on = futures.pop(fut)
            try:
                result = fut.result()
            except Exception as e:  # KilledWorker: its workers died allowed-failures + 1 times
                result = {"status": None, "error": f"{type(e).__name__}: {e}", "worker": None}
            fut.release()
            record = run.part_record(part)
            record["attempts"] = attempt
            if result.get("status") == 0:
                write_atomically(run.part_path(part), result.pop("exr"))
                record.update({k: result[k] for k in ("worker", "host", "pid", "threads", "seconds")})
                record["render_seconds"] = result["stats"]["seconds"]["render"]
                record["done"] = True
                done += 1
                self.log(f"[{done}/{len(todo)}] {part.name} on {result['worker']} ({result['threads']} threads) "
                         f"in {result['seconds']:.2f} s" + (f", attempt {attempt}" if attempt > 1 else ""))
                frame = run.frame_of(part)
                if run.frame_ready(frame):
                    pending_merges.append(merges.submit(run.merge, frame))
                continue
            reason = result.get("error") or f"penumbra exited {result['status']}: {result['stderr']}"
            record.setdefault("failures", []).append({"worker": result.get("worker"), "reason": reason})
            if result.get("worker"):
                failed_on = failed_on + [result["worker"]]
            if attempt <= o.retries and "KilledWorker" not in reason:
                self.log(f"{part.name} failed on {result.get('worker')}: {reason.splitlines()[0]}; trying again")
                queue.add(submit(part, attempt + 1, failed_on))
            else:
                self.log(f"{part.name} FAILED after {attempt} attempt(s): {reason}")
        run.summary["seconds"]["render"] = time.monotonic() - started
        for m in pending_merges:
            m.result()
        merges.shutdown()
