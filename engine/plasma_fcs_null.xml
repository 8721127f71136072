<?xml version="1.0"?>
<!-- A null engine: the plasma wing has no propulsion. It exists only because JSBSim's
     linearisation (FGLinearization) dereferences engine 0 and crashes on a model without one.
     Zero power, so it changes nothing in any run. -->
<electric_engine name="plasma_fcs_null">
  <power unit="WATTS"> 0 </power>
</electric_engine>
