"""A model of Penumbra's tile scheduler, to predict thread scaling beyond the machine at hand.

The render phase is replayed from per-tile costs (seconds each tile took on one thread, from a
--trace): tiles start in the order given, each on the worker that falls free first (ties: the
lowest-numbered worker) — greedy dynamic assignment, which is exactly the `queue` partitioner
and approximates TBB's work stealing (`simple`), where an idle worker takes the next available
piece of the range. The serial phases (load, BVH build, write) are added as measured. Nothing
here reads the clock: the same costs give the same prediction, so a hand-made case is exact.
"""
import heapq
from dataclasses import dataclass, field
from typing import List, Sequence


@dataclass
class Replay:
    threads: int
    makespan: float                  # the render phase: when the last tile ends
    busy: List[float] = field(default_factory=list)       # per worker, seconds inside tiles
    last_end: List[float] = field(default_factory=list)   # per worker, when its last tile ended
    tiles: List[int] = field(default_factory=list)        # per worker

    @property
    def work(self):
        return sum(self.busy)

    @property
    def tail(self):
        """From the moment the first worker ran out of tiles to the end."""
        return self.makespan - min(self.last_end)

    @property
    def imbalance(self):
        mean = self.work / self.threads
        return max(self.busy) / mean if mean > 0 else 1.0


def replay(costs: Sequence[float], threads: int, order: Sequence[int] = None) -> Replay:
    """Greedy dynamic assignment of tiles (costs[i] for tile i, started in `order`) to `threads` workers."""
    if threads < 1:
        raise ValueError("threads must be at least 1")
    order = range(len(costs)) if order is None else order
    free = [(0.0, w) for w in range(threads)]  # (time it falls free, worker)
    heapq.heapify(free)
    busy, last_end, tiles = [0.0] * threads, [0.0] * threads, [0] * threads
    for tile in order:
        start, w = heapq.heappop(free)
        end = start + costs[tile]
        busy[w] += costs[tile]
        last_end[w] = end
        tiles[w] += 1
        heapq.heappush(free, (end, w))
    return Replay(threads, max(last_end), busy, last_end, tiles)


def largest_first(costs: Sequence[float]) -> List[int]:
    """The LPT order (an oracle's version of tile_order "cost": the true costs, not a pre-pass)."""
    return sorted(range(len(costs)), key=lambda t: -costs[t])


@dataclass
class Prediction:
    threads: int
    render: float          # seconds, the render phase
    total: float           # seconds, the whole process (serial phases added)
    speedup_render: float  # against one thread
    speedup_total: float
    tail: float
    imbalance: float

    @property
    def efficiency_render(self):
        return self.speedup_render / self.threads

    @property
    def efficiency_total(self):
        return self.speedup_total / self.threads


def predict(costs: Sequence[float], threads: int, serial: float = 0.0, order: Sequence[int] = None,
            one_thread_render: float = None) -> Prediction:
    """Render and whole-process time at `threads`, and speed-ups against one thread (whose render
    time is `one_thread_render` if measured, else the sum of the costs)."""
    r = replay(costs, threads, order)
    t1 = sum(costs) if one_thread_render is None else one_thread_render
    return Prediction(threads, r.makespan, serial + r.makespan, t1 / r.makespan, (serial + t1) / (serial + r.makespan),
                      r.tail, r.imbalance)
