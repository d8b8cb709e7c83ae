<?xml version="1.0"?>
<!-- Thruster of the zero-power placeholder engine: thrust = the engine's power = 0. -->
<direct name="placeholder"/>
