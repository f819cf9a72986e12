"""What a farm render is made of, before any engine sees it: frames × tiles × spp parts.

A `Part` is one penumbra process: frame f (its `--set` overrides), tile i of N (`--tile i/N`)
and spp part k of K (`--spp-split k/K`), writing one EXR. A `Frame` is one output image, made by
`penumbra merge` of its N·K parts. Everything here is plain data and pure functions, so the
engines (dask_farm.py, slurm_farm.py) only run command lines.
"""
import ast
import math
import os
import re
import string
from dataclasses import dataclass, field

# Flags the farm sets itself on every part; given in the pass-through arguments they would
# contradict it.
RESERVED_FLAGS = ("--tile", "--spp-split", "-o", "--outfile", "-t", "--nthreads", "--stats", "-q", "--quiet",
                  "--preview", "--check")


@dataclass(frozen=True)
class Part:
    frame: int
    tile: int
    tiles: int
    split: int
    splits: int
    sets: tuple          # the frame's --set overrides, "key.path=value"
    filename: str        # the part's EXR, inside the run's parts folder

    @property
    def name(self):
        return os.path.splitext(self.filename)[0]

    def penumbra_args(self, scene, extra):
        """The render's arguments, less -o, -t and the reporting flags (the engine adds those)."""
        args = [scene, *extra]
        for s in self.sets:
            args += ["--set", s]
        if self.tiles > 1:
            args += ["--tile", f"{self.tile}/{self.tiles}"]
        if self.splits > 1:
            args += ["--spp-split", f"{self.split}/{self.splits}"]
        # A part writes its EXR and nothing else (a scene's preview would be written by every part).
        return args + ["--set", "output.preview=null"]


@dataclass
class Frame:
    frame: int
    output: str
    parts: list = field(default_factory=list)


def parse_frames(text):
    """'7' → [7]; '0-23' → 0…23; '0-23:4' → 0, 4, …, 20; '1,5,9' and mixtures of these."""
    frames = []
    for item in text.split(","):
        m = re.fullmatch(r"\s*(-?\d+)\s*(?:-\s*(-?\d+)\s*(?::\s*(\d+)\s*)?)?", item)
        if not m:
            raise ValueError(f"--frames: cannot read {item!r}; expected N, A-B or A-B:STEP, comma-separated")
        first = int(m.group(1))
        last = int(m.group(2)) if m.group(2) is not None else first
        step = int(m.group(3) or 1)
        if last < first or step < 1:
            raise ValueError(f"--frames: {item.strip()!r} is empty (need A <= B and STEP >= 1)")
        frames.extend(range(first, last + 1, step))
    if len(set(frames)) != len(frames):
        raise ValueError("--frames: a frame is listed twice")
    return frames


def frame_output(pattern, frame, many):
    """The output path of a frame: the run of '#' in `pattern` becomes the frame number padded to
    its length ('out/f_####.exr', 7 → 'out/f_0007.exr'). Several frames need one run of '#'."""
    runs = re.findall(r"#+", pattern)
    if len(runs) > 1:
        raise ValueError(f"-o {pattern}: one run of '#' for the frame number, not {len(runs)}")
    if not runs:
        if many:
            raise ValueError(f"-o {pattern}: several frames need a '#' run for the frame number, e.g. out/f_####.exr")
        return pattern
    width = len(runs[0])
    return pattern.replace(runs[0], f"{frame:0{width}d}" if frame >= 0 else f"-{-frame:0{width}d}")


_MATH = {name: getattr(math, name) for name in (
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "sqrt", "exp", "log", "log10",
    "pow", "floor", "ceil", "fabs", "hypot", "radians", "degrees")}
_MATH.update(abs=abs, min=min, max=max, round=round, pi=math.pi, e=math.e, tau=math.tau)
_OPERATORS = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b, ast.Mult: lambda a, b: a * b,
              ast.Div: lambda a, b: a / b, ast.FloorDiv: lambda a, b: a // b, ast.Mod: lambda a, b: a % b,
              ast.Pow: lambda a, b: a ** b}


def evaluate(expression, frame):
    """The value of an arithmetic expression in f (the frame number), numbers and math functions
    (sin, cos, sqrt, pi, …). Nothing else is evaluated: no names, attributes or other calls."""
    def value(node):
        if isinstance(node, ast.Expression):
            return value(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return node.value
        if isinstance(node, ast.Name):
            if node.id == "f":
                return frame
            if node.id in _MATH and not callable(_MATH[node.id]):
                return _MATH[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = value(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
            return _OPERATORS[type(node.op)](value(node.left), value(node.right))
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and callable(_MATH.get(node.func.id))
                and not node.keywords):
            return _MATH[node.func.id](*[value(a) for a in node.args])
        raise ValueError(f"{expression!r}: only numbers, f, + - * / // % **, and math functions "
                         f"({', '.join(sorted(_MATH))}) are allowed")
    try:
        return value(ast.parse(expression.strip(), mode="eval"))
    except SyntaxError as e:
        raise ValueError(f"{expression!r}: {e.msg}") from None


def expand_template(template, frame):
    """'camera.position=[{6*sin(f/24*tau):.4f}, 1.5, 0]' for frame f: each {expression[:format]}
    replaced by its value, formatted as Python's format() does; {{ and }} are literal braces."""
    out = []
    for literal, expression, spec, conversion in string.Formatter().parse(template):
        out.append(literal)
        if expression is None:
            continue
        if conversion:
            raise ValueError(f"{template!r}: no !{conversion} conversions, only {{expression:format}}")
        out.append(format(evaluate(expression, frame), spec or ""))
    return "".join(out)


def check_extra_args(extra):
    for a in extra:
        flag = a.split("=", 1)[0]
        if flag in RESERVED_FLAGS:
            raise ValueError(f"{a}: the farm sets {flag} itself on every part; give the farm's own option instead")


def plan(output, frames, tiles, splits, frame_sets):
    """The frames of a run and their parts. `frames`: frame numbers, or None for one image without
    a frame number; `frame_sets`: --set templates evaluated per frame."""
    if tiles < 1 or splits < 1:
        raise ValueError("--tiles and --spp-splits must be at least 1")
    if frame_sets and frames is None:
        raise ValueError("--frame-set needs --frames")
    numbered = frames is not None
    result = []
    for f in (frames if numbered else [0]):
        sets = tuple(expand_template(t, f) for t in frame_sets)
        frame = Frame(f, frame_output(output, f, numbered and len(frames) > 1) if numbered else output)
        stem = os.path.splitext(os.path.basename(frame.output))[0] + (f".f{f}" if numbered else "")
        for k in range(splits):
            for i in range(tiles):
                filename = f"{stem}.t{i:0{len(str(tiles - 1))}d}of{tiles}.s{k}of{splits}.exr"
                frame.parts.append(Part(f, i, tiles, k, splits, sets, filename))
        result.append(frame)
    outputs = [fr.output for fr in result]
    if len(set(outputs)) != len(outputs):
        raise ValueError(f"-o {output}: two frames would write the same file")
    return result
