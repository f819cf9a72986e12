"""Farm rendering for Penumbra on existing engines: Dask distributed and Slurm (tools/farm.py).

Penumbra itself knows no farm: a part of an image is a command line (`--tile i/N`,
`--spp-split k/K`, `--set` per frame) and `penumbra merge` puts the parts together. This package
turns a scene and a frame range into those command lines (jobs.py), runs them on a Dask cluster
(dask_farm.py) or as a Slurm job array (slurm_farm.py), and merges and summarises what came back.
"""
