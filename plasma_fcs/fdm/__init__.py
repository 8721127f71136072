"""The one door to JSBSim: the only subpackage that imports ``jsbsim``.

Owns the door itself (`door`: logger capture, property nodes, the hot loop), its two
configurations (`rig`: the wing on its roll rig; `free_flight`: the UAV in 6-DOF flight, trimmed
and linearised), stock JSBSim scripts (`scripts`, `script_check`), the model check
(`model_check`), the trim record (`trim`) and the raw trace of a run (`history`).

May import: `plasma_fcs.vehicles` and the foundation modules.
"""
