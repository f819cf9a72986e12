#!/usr/bin/env python3
"""The scheduler model (tools/scaling/model.py) on hand-made cases it must reproduce exactly."""
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import model  # noqa: E402


class Replay(unittest.TestCase):
    def test_three_tiles_on_two_threads(self):
        # Tile 0 (3 s) on worker 0, tile 1 (2 s) on worker 1, which falls free first at 2 s and
        # takes tile 2: it ends at 4 s. Worker 0 idles from 3 s: a 1 s tail.
        r = model.replay([3, 2, 2], 2)
        self.assertEqual(r.makespan, 4)
        self.assertEqual(r.busy, [3, 4])
        self.assertEqual(r.tiles, [1, 2])
        self.assertEqual(r.last_end, [3, 4])
        self.assertEqual(r.tail, 1)
        self.assertAlmostEqual(r.imbalance, 4 / 3.5)

    def test_order_matters_and_largest_first_helps(self):
        costs = [1, 1, 1, 1, 4]
        self.assertEqual(model.replay(costs, 2).makespan, 6)           # the big tile comes last
        self.assertEqual(model.replay(costs, 2, model.largest_first(costs)).makespan, 4)

    def test_ties_go_to_the_lowest_worker_and_one_thread_is_the_sum(self):
        r = model.replay([1, 1, 1], 3)
        self.assertEqual(r.tiles, [1, 1, 1])
        self.assertEqual(model.replay([0.5, 1.5, 2], 1).makespan, 4)

    def test_more_threads_than_tiles(self):
        r = model.replay([2, 1], 4)
        self.assertEqual(r.makespan, 2)
        self.assertEqual(r.tail, 2)  # two workers never get a tile

    def test_prediction_adds_the_serial_phases(self):
        p = model.predict([3, 2, 2], 2, [model.Phase("load", 1)])
        self.assertEqual(p.render, 4)
        self.assertEqual(p.total, 5)
        self.assertAlmostEqual(p.speedup_render, 7 / 4)
        self.assertAlmostEqual(p.speedup_total, 8 / 5)
        self.assertAlmostEqual(p.efficiency_render, 7 / 8)

    def test_phases_follow_amdahl(self):
        # A build of 2 s at 1 thread and 1.5 s at 2: half of it is serial (1.5 = 2·(s + (1 − s)/2)).
        s = model.serial_fraction(2, 1.5)
        self.assertAlmostEqual(s, 0.5)
        build = model.Phase("build", 2, s)
        self.assertAlmostEqual(build.at(2), 1.5)
        self.assertAlmostEqual(build.at(4), 1.25)
        # Noise outside [0, 1] is clamped: slower at 2 threads is all serial, faster than linear none.
        self.assertEqual(model.serial_fraction(1, 1.2), 1.0)
        self.assertEqual(model.serial_fraction(1, 0.4), 0.0)
        p = model.predict([1, 1, 1, 1], 4, [build])
        self.assertAlmostEqual(p.total, 1 + 1.25)
        self.assertAlmostEqual(p.speedup_total, 6 / 2.25)


if __name__ == "__main__":
    unittest.main()
