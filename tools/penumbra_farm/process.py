"""Running penumbra as a child process that cannot outlive its parent.

When a Dask worker (or whatever started us) is killed, its children are re-parented to PID 1 and
would go on rendering, and writing, while the retry renders the same part elsewhere. The child
therefore asks the kernel for SIGKILL when its parent thread dies (Linux prctl PR_SET_PDEATHSIG),
between fork and exec. No shell in between: the signal would reach only the shell.
"""
import ctypes
import os
import signal
import subprocess
import time

PR_SET_PDEATHSIG = 1


def run(argv, timeout=None):
    """Runs argv (a list, no shell) and returns (exit status, stdout, stderr, seconds). A
    negative status is the signal that ended it."""
    # Looked up before the fork: in a threaded process (a Dask worker) the child must not take
    # the loader's locks, which another thread may have held at the fork.
    prctl = ctypes.CDLL(None, use_errno=True).prctl

    def die_with_parent():
        if prctl(PR_SET_PDEATHSIG, signal.SIGKILL) != 0:
            os._exit(127)  # better no render than one nobody can stop

    start = time.monotonic()
    p = subprocess.run(argv, capture_output=True, text=True, preexec_fn=die_with_parent, timeout=timeout)
    return p.returncode, p.stdout, p.stderr, time.monotonic() - start


def tail(text, lines=8):
    return "\n".join(text.strip().splitlines()[-lines:])
