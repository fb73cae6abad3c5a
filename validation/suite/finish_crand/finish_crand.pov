// finish_crand, written by hand in POV-Ray's own terms (not Specula's export): the same plane,
// lights and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's defaults where
// the scene leaves them (ambient_light 1, a black background). Each parallel light points from
// its centre towards point_at, the direction Specula's light travels.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 0, -5>
  look_at <0, 0, 0>
  right x * 320 / 240
  angle 50
}

light_source { <600, 0, -800> color rgb 0.5 parallel point_at <0, 0, 0> }
light_source { <-600, 0, -800> color rgb 0.5 parallel point_at <0, 0, 0> }

plane { -z, 0 pigment { rgb <0.8, 0.6, 0.4> } finish { ambient 0.1 diffuse 0.6 crand 0.3 } }
