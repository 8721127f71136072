"""Control laws: pure functions (or small objects) of the measured state, no JSBSim.

Owns the paper's bang-bang law and its damped and hold variants (`bang_bang`), the law that
reaches the sampled limit (`compensated`) and its adaptive form (`adaptive`).

May import: the foundation modules only.
"""
