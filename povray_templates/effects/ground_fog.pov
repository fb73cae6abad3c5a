//! Effect `ground_fog`: {{up}} is converted to POV-Ray's frame like every vector.
fog {
  fog_type 2
  distance {{distance}}
  color rgb {{color}} filter {{filter}} transmit {{transmit}}
  fog_offset {{offset}}
  fog_alt {{altitude}}
  up {{up}}
}
