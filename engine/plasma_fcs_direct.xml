<?xml version="1.0"?>
<!-- Thruster of the null engine (see plasma_fcs_null.xml): thrust is the engine's, i.e. zero. -->
<direct name="plasma_fcs_direct">
</direct>
