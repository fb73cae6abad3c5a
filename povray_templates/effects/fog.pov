//! Effect `fog`: constant fog.
fog {
  fog_type 1
  distance {{distance}}
  color rgb {{color}} filter {{filter}} transmit {{transmit}}
}
