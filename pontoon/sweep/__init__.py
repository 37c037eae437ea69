"""Sweeps: many independent load paths over one base case (issue 13; docs/sweep.md).

``spec`` (the spec and its checks), ``cases`` (case id -> structure), ``evaluate`` (a batch of
cases solved: the function every backend runs), ``store`` (the output folder: manifest, one
Parquet file per batch, resume), ``runner`` (Dask futures: in-process, a local process pool or a
cluster), ``envelope`` and ``figures`` (the summary), ``outputs`` (writes the summary files).
"""
from pontoon.sweep.spec import Spec, from_dict, load_spec

__all__ = ["Spec", "from_dict", "load_spec"]
