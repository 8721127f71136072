"""The MIL-F-8785C Class of a vehicle: the user's, or by its weight and kind
(`plasma_fcs.grading.milspec_class` states the rule; `plasma_fcs.vehicles.aircraft_kind` reads the
facts from the vehicle's XML)."""

from __future__ import annotations

from plasma_fcs.grading.milspec import check_class
from plasma_fcs.grading.milspec_class import ClassRule, class_by_kind
from plasma_fcs.vehicles.aircraft_kind import aircraft_kind
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = ["vehicle_class"]


def vehicle_class(
    vehicle: Vehicle, flight_class: str | None = None, weight_kg: float | None = None
) -> ClassRule:
    """The Class ``vehicle`` is graded in: ``flight_class`` when given ("as given"), else by its
    weight and kind (`plasma_fcs.grading.milspec_class.class_by_kind`).

    Parameters
    ----------
    weight_kg : float, optional
        The weight flown (a trim's), kg; default the model's as loaded. The thrust-to-weight is
        taken at this weight.

    Examples
    --------
    >>> from plasma_fcs.vehicles.resources import any_vehicle
    >>> str(vehicle_class(any_vehicle("c172x")))
    'Class I (by weight, 1125 kg <= 6000 kg)'
    >>> vehicle_class(any_vehicle("T38")).flight_class, vehicle_class(any_vehicle("T38"), "II-L").reason
    ('IV', 'as given')
    """
    if flight_class is not None:
        check_class(flight_class, "A")
        return ClassRule(flight_class, "as given")
    kind = aircraft_kind(vehicle)
    weight = kind.weight_kg if weight_kg is None else float(weight_kg)
    ratio = (
        None if kind.thrust_to_weight is None else kind.thrust_to_weight * kind.weight_kg / weight
    )
    return class_by_kind(weight, engine=kind.engine, thrust_to_weight=ratio, words=kind.words)
