"""The bands a roll's arrival and settling are measured in: a light module (no numpy, no pandas),
so that the CLI states them in its help without loading the metrics."""

__all__ = ["ARRIVAL_BAND", "SETTLING_BAND"]

#: Arrival band, as a fraction of the commanded change. A band, not the first crossing of the
#: target: approached with p -> 0, the crossing moves by tens of ms when a switch lands a step late.
ARRIVAL_BAND = 0.001
#: Settling band, as a fraction of the commanded change (enter it and stay).
SETTLING_BAND = 0.02
