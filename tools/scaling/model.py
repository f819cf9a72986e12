"""A model of Penumbra's tile scheduler, to predict thread scaling beyond the machine at hand.

The render phase is replayed from per-tile costs (seconds each tile took on one thread, from a
--trace): tiles start in the order given, each on the worker that falls free first (ties: the
lowest-numbered worker) — greedy dynamic assignment, which is exactly the `queue` partitioner
and approximates TBB's work stealing (`simple`), where an idle worker takes the next available
piece of the range. The phases outside the tiles (load, BVH build, write) follow Amdahl's law,
each with its own serial fraction estimated from its 1- and 2-thread times: loading bulk files
and Embree's build are partly parallel, the EXR write is not. Nothing here reads the clock: the
same costs give the same prediction, so a hand-made case is exact.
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
class Phase:
    """A phase outside the tiles: `one` seconds at 1 thread, of which the fraction `serial` does
    not speed up with more threads (Amdahl's law)."""
    name: str
    one: float
    serial: float = 1.0

    def at(self, threads: int) -> float:
        return self.one * (self.serial + (1 - self.serial) / threads)


def serial_fraction(one: float, two: float) -> float:
    """Amdahl's s from a phase's times at 1 and 2 threads: t2 = t1·(s + (1 − s)/2), so
    s = 2·t2/t1 − 1, clamped to [0, 1] (noise can put a measurement outside)."""
    if one <= 0:
        return 1.0
    return min(1.0, max(0.0, 2 * two / one - 1))


@dataclass
class Prediction:
    threads: int
    render: float          # seconds, the render phase
    total: float           # seconds, the whole process (the phases outside the tiles added)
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


def predict(costs: Sequence[float], threads: int, phases: Sequence[Phase] = (), order: Sequence[int] = None,
            one_thread_render: float = None) -> Prediction:
    """Render and whole-process time at `threads`, and speed-ups against one thread (whose render
    time is `one_thread_render` if measured, else the sum of the costs)."""
    r = replay(costs, threads, order)
    t1 = sum(costs) if one_thread_render is None else one_thread_render
    outside1 = sum(p.one for p in phases)
    outside = sum(p.at(threads) for p in phases)
    return Prediction(threads, r.makespan, outside + r.makespan, t1 / r.makespan,
                      (outside1 + t1) / (outside + r.makespan), r.tail, r.imbalance)
