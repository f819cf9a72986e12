"""Shared by the farm tests: arguments, skipping (exit 77, ctest's SKIP_RETURN_CODE), checks that
count and report, the single-process reference render and image comparison (tools/image_hashes.py:
windows, channel names and types, every pixel's bytes)."""
import argparse
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from image_hashes import image_hash  # noqa: E402

SKIP = 77
SCENE = os.path.join(ROOT, "scenes", "default.json")


def skip(reason):
    print(f"SKIP: {reason}", file=sys.stderr, flush=True)
    sys.exit(SKIP)


def arguments(doc):
    ap = argparse.ArgumentParser(description=doc)
    ap.add_argument("--penumbra", default=os.path.join(ROOT, "build", "penumbra"))
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    a = ap.parse_args()
    a.penumbra = os.path.abspath(a.penumbra)
    if not os.access(a.penumbra, os.X_OK):
        skip(f"no penumbra binary at {a.penumbra}")
    return a


def log(message):
    print(message, file=sys.stderr, flush=True)


class Checks:
    """Named checks; the test fails (exit 1) if any fails, and prints 'N passed, N failed'."""

    def __init__(self):
        self.passed = self.failed = 0

    def __call__(self, name, good, detail=""):
        if good:
            self.passed += 1
        else:
            self.failed += 1
        log(f"  {'ok  ' if good else 'FAIL'} {name}" + (f": {detail}" if detail and not good else ""))
        return good

    def finish(self):
        print(f"{self.passed} passed, {self.failed} failed")
        return 0 if self.failed == 0 else 1


def render(penumbra, args, output, threads=2):
    """The single-process reference: penumbra SCENE ARGS -o OUTPUT, as the farm's parts run it."""
    p = subprocess.run([penumbra, SCENE, *args, "--set", "output.preview=null", "-q", "-t", str(threads), "-o", output],
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"reference render failed: {p.stderr}")
    return output


def farm(args, env=None, timeout=240):
    """tools/farm.py ARGS with this interpreter (the venv's); returns the CompletedProcess."""
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "farm.py"), *args], capture_output=True, text=True,
                       env=env, timeout=timeout)
    for line in p.stderr.strip().splitlines():
        log(f"    | {line}")
    return p


def same_image(a, b):
    return os.path.exists(a) and os.path.exists(b) and image_hash(a) == image_hash(b)


def temp_folder(prefix):
    return tempfile.mkdtemp(prefix=prefix)
