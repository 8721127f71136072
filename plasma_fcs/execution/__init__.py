"""Execution: many runs, in parallel, seeded, resumable.

Owns the campaign (`campaign`: chunks, manifest, resume, interrupt), the worker's run of one
description (`runner`), the Dask path (`cluster`) and progress lines (`progress`).

May import: `plasma_fcs.runs` and everything it may import.
"""
