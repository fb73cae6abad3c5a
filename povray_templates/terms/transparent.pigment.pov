//! Term `transparent`, its pigment part: written after every colour of the pigment.
 filter {{filter}} transmit {{transmit}}
