"""A case flown: what to fly and how one run of it goes.

Owns the case (`case`), the plasma authority (`authority`), sensors (`sensors`), command
series (`series`), the single runs on the rig and in free flight (`simulate`,
`simulate_free_flight`, `free_flight`), turbulence and gust runs (`turbulence`, `gusts`) and the
plant's own minimum time (`plant_minimum_time`).

May import: `plasma_fcs.fdm`, `plasma_fcs.laws`, `plasma_fcs.grading`, `plasma_fcs.vehicles`
and the foundation modules.
"""
