"""Described studies and their results: the paper's studies and those beyond it.

Owns the study descriptions (`definitions`), the flight fields they share (`flight`), their
results as objects (`results`), their budget (`budget`), the law scenarios (`law_scenarios`),
gusts (`gusts`), the flying-qualities envelope (`envelope`) and actuator sizing (`sizing`,
`sizing_map`).

May import: `plasma_fcs.execution`, `plasma_fcs.plot`, `plasma_fcs.runs` and everything they
may import.
"""
