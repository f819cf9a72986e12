#!/usr/bin/env python3
"""tools/penumbra_farm/jobs.py: frames × tiles × spp parts as penumbra command lines, frame
numbers, output patterns and the per-frame --set templates (which evaluate arithmetic only).
Plain Python, no cluster: python3 tests/farm/jobs_test.py."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

from penumbra_farm import jobs  # noqa: E402


class Frames(unittest.TestCase):
    def test_ranges_steps_and_lists(self):
        self.assertEqual(jobs.parse_frames("7"), [7])
        self.assertEqual(jobs.parse_frames("0-3"), [0, 1, 2, 3])
        self.assertEqual(jobs.parse_frames("0-23:8"), [0, 8, 16])
        self.assertEqual(jobs.parse_frames("1,5-6, 9"), [1, 5, 6, 9])
        for bad in ("a", "3-1", "0-4:0", "1,1", ""):
            with self.assertRaises(ValueError, msg=bad):
                jobs.parse_frames(bad)

    def test_output_pattern_pads_the_frame_number(self):
        self.assertEqual(jobs.frame_output("out/f_####.exr", 7, True), "out/f_0007.exr")
        self.assertEqual(jobs.frame_output("out/f_#.exr", 123, True), "out/f_123.exr")
        self.assertEqual(jobs.frame_output("out/still.exr", 0, False), "out/still.exr")
        with self.assertRaisesRegex(ValueError, "need a '#' run"):
            jobs.frame_output("out/still.exr", 1, True)
        with self.assertRaisesRegex(ValueError, "one run of '#'"):
            jobs.frame_output("out/##_##.exr", 1, True)


class Templates(unittest.TestCase):
    def test_expressions_in_f_with_formats(self):
        t = "camera.position=[{6*sin(tau*f/24):.4f}, 1.5, {-6*cos(tau*f/24):.4f}]"
        self.assertEqual(jobs.expand_template(t, 0), "camera.position=[0.0000, 1.5, -6.0000]")
        self.assertEqual(jobs.expand_template(t, 6), "camera.position=[6.0000, 1.5, -0.0000]")
        self.assertEqual(jobs.expand_template("render.seed={f*2+1}", 5), "render.seed=11")
        self.assertEqual(jobs.expand_template('render.adaptive={{"max_spp": {2**f}}}', 6),
                         'render.adaptive={"max_spp": 64}')
        self.assertAlmostEqual(jobs.evaluate("hypot(3, 4) + pi - f // 2", 5), 5 + math.pi - 2)

    def test_nothing_but_arithmetic_is_evaluated(self):
        for bad in ("__import__('os').getcwd()", "f.real", "open('x')", "[1][0]", "x", "lambda: 1", "sin(x=1)"):
            with self.assertRaises(ValueError, msg=bad):
                jobs.evaluate(bad, 1)
        with self.assertRaises(ValueError):
            jobs.expand_template("{f!r}", 1)


class Plan(unittest.TestCase):
    def test_parts_of_each_frame(self):
        frames = jobs.plan("out/o_##.exr", [3, 4], 3, 2, ["render.seed={f}"])
        self.assertEqual([f.output for f in frames], ["out/o_03.exr", "out/o_04.exr"])
        for f in frames:
            self.assertEqual(len(f.parts), 6)
            self.assertEqual({(p.tile, p.split) for p in f.parts}, {(i, k) for i in range(3) for k in range(2)})
            self.assertEqual({p.sets for p in f.parts}, {(f"render.seed={f.frame}",)})
        names = [p.filename for f in frames for p in f.parts]
        self.assertEqual(len(set(names)), len(names))
        self.assertIn("o_03.f3.t1of3.s0of2.exr", names)

    def test_command_line_of_a_part(self):
        (frame,) = jobs.plan("x.exr", None, 8, 2, [])
        part = frame.parts[13]  # tile 5 of spp part 1
        self.assertEqual(part.penumbra_args("/s/scene.json", ["--spp", "64"]),
                         ["/s/scene.json", "--spp", "64", "--tile", "5/8", "--spp-split", "1/2",
                          "--set", "output.preview=null"])
        (whole,) = jobs.plan("x.exr", None, 1, 1, [])
        self.assertEqual(whole.parts[0].penumbra_args("s.json", []), ["s.json", "--set", "output.preview=null"])

    def test_mistakes(self):
        with self.assertRaisesRegex(ValueError, "needs --frames"):
            jobs.plan("x.exr", None, 1, 1, ["render.seed={f}"])
        with self.assertRaisesRegex(ValueError, "at least 1"):
            jobs.plan("x.exr", None, 0, 1, [])
        with self.assertRaisesRegex(ValueError, "farm sets --tile itself"):
            jobs.check_extra_args(["--spp", "4", "--tile", "1/2"])
        with self.assertRaisesRegex(ValueError, "farm sets -o itself"):
            jobs.check_extra_args(["-o", "y.exr"])
        jobs.check_extra_args(["--spp", "4", "--set", "render.seed=3"])


if __name__ == "__main__":
    unittest.main()
