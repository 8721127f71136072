"""Grading: metrics of a history and the MIL-F-8785C verdicts on them.

Owns the step metrics (`metrics`), the specification tables as data (`milspec`), the
flying-qualities criteria (`flying_qualities`), the classification of modes and Prony fits
(`modes`), and reading history files back (`history_file`).

May import: the foundation modules only.
"""
