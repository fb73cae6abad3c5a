//! Term `transparent`: filter and transmit belong to the pigment in POV-Ray
//! (transparent.pigment.pov); the finish holds {{conserve_energy}}, empty or the keyword.
{{conserve_energy}}
