//! Term `transparent`: nothing in the finish; filter and transmit belong to the pigment in
//! POV-Ray (transparent.pigment.pov).
