//! Term `transparent`: filter and transmit belong to the pigment in POV-Ray.
//@ pigment
 filter {{filter}} transmit {{transmit}}
