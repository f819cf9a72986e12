#!/usr/bin/env python3
"""Farm rendering for Penumbra: tools/farm.sh SCENE -o OUT.exr --tiles N [--frames A-B] [--scheduler
tcp://host:8786 | --workers W | --slurm] [-- PENUMBRA_ARGS]. The code is in penumbra_farm/ beside
this file; tools/farm.sh runs it in the tools venv with Dask installed. `--help` lists the options.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from penumbra_farm.cli import main  # noqa: E402

# The guard is required: Dask starts local workers with multiprocessing's "spawn", which imports
# this file again in each of them.
if __name__ == "__main__":
    sys.exit(main())
