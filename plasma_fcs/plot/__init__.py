"""Figures: results and tables in, a `matplotlib.figure.Figure` out (built without pyplot).

Owns the figures of single runs (`runs`), of studies (`studies`), of the law scenarios
(`scenarios`), of the envelope and sizing map (`envelope`), of free flight (`free_flight`) and
of the model's tables (`model`). Nothing here flies a run or imports a study: a study's result
is read by its attributes.

May import: `plasma_fcs.runs`, `plasma_fcs.grading`, `plasma_fcs.vehicles` and the foundation
modules.
"""
