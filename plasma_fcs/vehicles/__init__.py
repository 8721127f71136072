"""The vehicles: what an aircraft is, to the rest of the package.

Owns the `Vehicle` record and the built-in vehicles, where their JSBSim files live
(`resources`), the catalogue of the JSBSim properties the package reads and writes
(`properties`), and the aircraft's tables read from its XML as data (`model_data`).

May import: the foundation modules only (`plasma_fcs.errors`, `plasma_fcs.units`, ...).
"""
