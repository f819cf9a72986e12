// The --trace file: Chrome's trace-event JSON (the "JSON Object Format" that Perfetto and
// chrome://tracing open) of every scene the run rendered. Lanes (tid) are the render's worker
// threads, worker 0 being the main thread, which also runs the phases. Events:
//  - one complete event ("ph": "X", category "phase") per phase of each scene: load, build,
//    render, write, on lane 0;
//  - one complete event per tile (category "tile") on the lane of the worker that ran it, with
//    the tile's number (scanline order), pixel bounds, rays by kind, camera samples and whether
//    it completed as arguments (a tile abandoned on interruption has done = false);
//  - counter events ("ph": "C"): "tiles done" at each tile's end, and "Mrays/s" in 100 bins
//    over the render (each tile's rays spread evenly over its duration).
// Times are microseconds since the first scene's load began. The tile records are kept for
// every render anyway (the --stats figures come from them), so tracing costs nothing while
// rendering; writing the file costs a few milliseconds per thousand tiles, after it.
#pragma once

#include <string>
#include <vector>

#include "app/render_job.h"

namespace penumbra {

std::string traceJson(const std::vector<JobStats>& jobs);

}  // namespace penumbra
