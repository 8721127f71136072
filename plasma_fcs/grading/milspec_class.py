"""The MIL-F-8785C Class of an airplane from its weight and kind, with the rule stated.

MIL-F-8785C 1.3 (p. 1-2) places an airplane in one of four Classes and names each by examples:

* Class I, small, light airplanes: light utility, primary trainer, light observation;
* Class II, medium weight, low-to-medium manoeuvrability: heavy utility / search and rescue,
  light or medium transport / cargo / tanker, early warning / electronic countermeasures /
  airborne command, control or communications relay, anti-submarine, assault transport,
  reconnaissance, tactical bomber, heavy attack, trainer for Class II;
* Class III, large, heavy, low-to-medium manoeuvrability: heavy transport / cargo / tanker,
  heavy bomber, patrol / early warning / electronic countermeasures / airborne command, control
  or communications relay, trainer for Class III;
* Class IV, high manoeuvrability: fighter / interceptor, attack, tactical reconnaissance,
  observation, trainer for Class IV.

(Class I's line was read from the OCR of the everyspec.com scan of the specification, page 1;
the others as MIL-F-8785C 1.3 and MIL-STD-1797A 1.3 list them, not checked against the page
image in this session.) The specification gives no weights: the procuring activity places the
airplane. A model carries no mission, so the rule below places it from what its files say
(`plasma_fcs.vehicles.aircraft_kind`), in this order:

1. **Words.** "fighter", "interceptor" or "aerobatic" in the model's name or description:
   Class IV. "bomber", "transport", "airliner", "cargo", "tanker" or "patrol": never Class IV
   (step 3 decides, by weight).
2. **Thrust.** A turbine airplane of at most `CLASS_IV_MAX_WEIGHT_KG` whose static sea-level
   thrust over weight is at least `CLASS_IV_THRUST_TO_WEIGHT`: Class IV (fighters and the jet
   trainers of Class IV: T-38 0.51, A-4 0.85, F-104 0.79, F-16 1.4; below the line the
   airliners and business jets, 0.32-0.42, the turboprop-class trainers T-6 0.41 and T-37 0.43,
   which are primary trainers, Class I, and the F-80C at 0.42, which the user names). A rocket
   airplane of at most that weight (X-15, X-24B): Class IV, the research aircraft flown as
   fighters are.
3. **Weight**, as loaded: Class I up to 6 000 kg (light piston singles and twins, gliders,
   UAVs), Class II (II-L) up to 30 000 kg, Class III above (`CLASS_WEIGHT_LIMITS_KG`; the
   weights as Cook, Flight Dynamics Principles, Table 10.1, reads 1.3's examples).

The wing loading is read and shown, not used: fighters (250-500 kg/m^2) and airliners
(350-590 kg/m^2) overlap, so it separates nothing the weight and the thrust do not. Class II-C
(carrier-based) cannot be told from a model: the user names it. ``--class`` overrides the rule.

Examples
--------
>>> class_by_kind(1125.0, engine="piston").flight_class              # c172x
'I'
>>> rule = class_by_kind(5205.0, engine="turbine", thrust_to_weight=0.51)   # T-38
>>> rule.flight_class, rule.reason
('IV', 'turbine, thrust/weight 0.51 >= 0.45 at 5205 kg <= 30000 kg')
>>> class_by_kind(249974.0, engine="turbine", thrust_to_weight=0.42).flight_class  # B747
'III'
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from plasma_fcs.errors import check_range
from plasma_fcs.grading.milspec_longitudinal import CLASS_WEIGHT_LIMITS_KG, class_from_weight

__all__ = [
    "CLASS_IV_MAX_WEIGHT_KG",
    "CLASS_IV_THRUST_TO_WEIGHT",
    "ClassRule",
    "RULE_TEXT",
    "class_by_kind",
]

#: Thrust over weight from which a turbine airplane is Class IV (module docstring: the shipped
#: fighters and Class IV trainers lie above, transports, business jets and primary trainers below).
CLASS_IV_THRUST_TO_WEIGHT = 0.45
#: The heaviest airplane step 2 places in Class IV, kg: the F-22 as JSBSim ships it is 28 t, the
#: lightest heavy jets (MD-11, B747, XB-70) with a high thrust-to-weight are far above.
CLASS_IV_MAX_WEIGHT_KG = 30000.0
_CLASS_IV_WORDS = re.compile(r"\b(fighter|interceptor|aerobatic)\b", re.IGNORECASE)
_NOT_CLASS_IV_WORDS = re.compile(
    r"\b(bomber|transport|airliner|cargo|tanker|patrol)\b", re.IGNORECASE
)
#: The rule in one line, for a page or a command's output.
RULE_TEXT = (
    "MIL-F-8785C 1.3 by kind: IV for 'fighter'/'interceptor'/'aerobatic' in the model's words, "
    f"or a turbine with thrust/weight >= {CLASS_IV_THRUST_TO_WEIGHT:g} (or a rocket) at "
    f"<= {CLASS_IV_MAX_WEIGHT_KG:.0f} kg; else by weight, I up to "
    f"{CLASS_WEIGHT_LIMITS_KG[0]:.0f} kg, II-L up to {CLASS_WEIGHT_LIMITS_KG[1]:.0f} kg, III above"
)


@dataclass(frozen=True)
class ClassRule:
    """A Class and why: ``flight_class`` (I, II-L, III or IV) and the ``reason`` in words."""

    flight_class: str
    reason: str

    def __str__(self) -> str:
        return f"Class {self.flight_class} ({self.reason})"


def class_by_kind(
    weight_kg: float,
    *,
    engine: str = "unknown",
    thrust_to_weight: float | None = None,
    words: str = "",
) -> ClassRule:
    """The MIL-F-8785C Class of an airplane of ``weight_kg`` (kg, as loaded) and its kind, by the
    rule of the module docstring.

    Parameters
    ----------
    weight_kg : float
        Weight as loaded, kg, in (0, 1e6].
    engine : str
        "none", "piston", "turbine", "turboprop", "rocket", "electric", "mixed" or "unknown".
    thrust_to_weight : float, optional
        Static sea-level thrust of the turbines over the weight.
    words : str
        The model's name and description.

    Examples
    --------
    >>> class_by_kind(3673.0, engine="piston", words="Advanced model of P-51D fighter").reason
    "'fighter' in the model's words"
    >>> class_by_kind(143165.0, engine="turbine", thrust_to_weight=0.55, words="bomber").flight_class
    'III'
    >>> class_by_kind(322.0, engine="none").reason
    'by weight, 322 kg <= 6000 kg'
    """
    weight = check_range("weight_kg", weight_kg, 0.0, 1e6, low_open=True)
    kg = f"{weight:.0f}" if weight >= 100 else f"{weight:.3g}"  # a UAV's 6.6 kg, a jet's 5205
    found = _CLASS_IV_WORDS.search(words or "")
    if found:
        return ClassRule("IV", f"{found.group(1).lower()!r} in the model's words")
    if not _NOT_CLASS_IV_WORDS.search(words or "") and weight <= CLASS_IV_MAX_WEIGHT_KG:
        if engine == "rocket":
            return ClassRule("IV", f"rocket, {kg} kg <= {CLASS_IV_MAX_WEIGHT_KG:.0f} kg")
        if (
            engine == "turbine"
            and thrust_to_weight is not None
            and thrust_to_weight >= CLASS_IV_THRUST_TO_WEIGHT
        ):
            return ClassRule(
                "IV",
                f"turbine, thrust/weight {thrust_to_weight:.2f} >= {CLASS_IV_THRUST_TO_WEIGHT:g} "
                f"at {kg} kg <= {CLASS_IV_MAX_WEIGHT_KG:.0f} kg",
            )
    flight_class = class_from_weight(weight)
    low, high = CLASS_WEIGHT_LIMITS_KG
    bound = {"I": f"<= {low:.0f} kg", "II-L": f"<= {high:.0f} kg", "III": f"> {high:.0f} kg"}
    return ClassRule(flight_class, f"by weight, {kg} kg {bound[flight_class]}")
