"""One farm run, whatever the engine: its folders, its parts, the merges and the summary.

The run folder (--workdir, default OUTPUT_DIR/STEM.farm) holds parts/ (one EXR per part, and in
Slurm runs its --stats JSON), logs/, scratch/ (the local cluster's) and summary.json. A part that
is already in parts/ is not rendered again, so running a failed command again renders only what
is missing (penumbra merge still checks that every part belongs to the image). After a frame is
merged its parts are removed, unless --keep-parts.
"""
import json
import os
import shutil
import socket
import time

from penumbra_farm.process import run as run_process, tail


class Run:
    def __init__(self, options, frames, log):
        self.options = options
        self.frames = frames
        self.log = log
        self.scene = os.path.abspath(options.scene)
        self.workdir = os.path.abspath(options.workdir)
        self.parts_dir = os.path.join(self.workdir, "parts")
        self.logs_dir = os.path.join(self.workdir, "logs")  # Slurm's job output
        self.scratch_dir = os.path.join(self.workdir, "scratch")  # the local cluster's
        for d in (self.parts_dir, self.scratch_dir):
            os.makedirs(d, exist_ok=True)
        self._frame_of = {p: f for f in frames for p in f.parts}
        self._index = {f.frame: i for i, f in enumerate(frames)}
        self.records = {p: {"name": p.name, "frame": p.frame, "tile": p.tile, "tiles": p.tiles, "spp_part": p.split,
                            "spp_parts": p.splits, "done": False} for p in self._frame_of}
        self.started = time.monotonic()
        self.summary = {
            "tool": "tools/farm.py", "engine": "slurm" if options.slurm else "dask", "client_host": socket.gethostname(),
            "scene": self.scene, "penumbra": options.penumbra, "penumbra_args": options.penumbra_args,
            "tiles": options.tiles, "spp_splits": options.spp_splits, "seconds": {}, "frames": [], "parts": []}

    def part_path(self, part):
        return os.path.join(self.parts_dir, part.filename)

    def part_record(self, part):
        return self.records[part]

    def frame_of(self, part):
        return self._frame_of[part]

    def frame_index(self, part):
        return self._index[part.frame]

    def parts_to_render(self):
        todo = []
        for frame in self.frames:
            for p in frame.parts:
                if os.path.exists(self.part_path(p)):
                    self.records[p].update(done=True, reused=True)
                else:
                    todo.append(p)
        if len(todo) < len(self.records):
            self.log(f"{len(self.records) - len(todo)} parts already in {self.parts_dir}: not rendered again")
        return todo

    def frame_ready(self, frame):
        return all(os.path.exists(self.part_path(p)) for p in frame.parts)

    def merge_command(self, frame):
        return [self.options.penumbra, "merge", "-q", *[self.part_path(p) for p in frame.parts], "-o", frame.output]

    def merge(self, frame):
        """penumbra merge of one frame's parts (on this machine); records the outcome."""
        out_dir = os.path.dirname(os.path.abspath(frame.output))
        os.makedirs(out_dir, exist_ok=True)
        status, _, err, seconds = run_process(self.merge_command(frame))
        entry = {"frame": frame.frame, "output": frame.output, "merge_seconds": seconds, "ok": status == 0}
        if status != 0:
            entry["error"] = tail(err)
            self.log(f"merge of {frame.output} FAILED: {tail(err)}")
        else:
            self.log(f"merged {len(frame.parts)} parts into {frame.output} in {seconds:.2f} s")
            if not self.options.keep_parts:
                for p in frame.parts:
                    for path in (self.part_path(p), os.path.splitext(self.part_path(p))[0] + ".json"):
                        if os.path.exists(path):
                            os.remove(path)
        self.summary["frames"].append(entry)
        return entry

    def finish(self):
        """Writes the summary; True when every frame was merged."""
        self.summary["frames"].sort(key=lambda e: e["frame"])
        merged = {e["frame"] for e in self.summary["frames"] if e["ok"]}
        for f in self.frames:
            if f.frame not in {e["frame"] for e in self.summary["frames"]}:
                self.summary["frames"].append({"frame": f.frame, "output": f.output, "ok": False,
                                               "error": "not merged: parts missing"})
        self.summary["parts"] = list(self.records.values())
        self.summary["seconds"]["total"] = time.monotonic() - self.started
        self.summary["ok"] = all(f.frame in merged for f in self.frames)
        path = self.options.summary or os.path.join(self.workdir, "summary.json")
        with open(path + ".tmp", "w") as f:
            json.dump(self.summary, f, indent=2)
        os.replace(path + ".tmp", path)
        failed = [r["name"] for r in self.records.values() if not r["done"]]
        self.log(f"{'done' if self.summary['ok'] else 'FAILED'}: {len(merged)} of {len(self.frames)} frames, "
                 f"{len(self.records) - len(failed)} of {len(self.records)} parts, "
                 f"{self.summary['seconds']['total']:.2f} s; summary {path}"
                 + (f"; missing parts: {', '.join(failed[:8])}{' …' if len(failed) > 8 else ''}" if failed else ""))
        if self.summary["ok"] and not self.options.keep_parts:
            shutil.rmtree(self.scratch_dir, ignore_errors=True)
        return self.summary["ok"]
