// `penumbra bench`: a benchmark in the manner of the Blender Benchmark, so two machines can be
// compared with one command. It renders the benchmark scenes compiled into the binary
// (app/bench_scenes.h: shadow-heavy, specular, large) or the scenes given, each loaded and its
// BVH built once, then `--warmup` untimed and `--repeats` timed renders (render phase only, no
// file written), and reports per scene the median and spread (min, max) of camera samples per
// second and Mrays/s, with the machine: CPU model, CPUs, worker threads, the ISA Embree traces
// with, Embree's and TBB's versions. The scene-changing flags (--spp, --resolution, --set) and
// -t apply as to a render. A table goes to stderr; --json FILE writes the results (- for
// stdout). Returns the exit status (130/143 when interrupted).
#pragma once

#include "app/options.h"

namespace penumbra {

int benchCommand(const Options& options);

}  // namespace penumbra
