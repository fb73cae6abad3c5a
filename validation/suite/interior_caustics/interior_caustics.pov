// interior_caustics, written by hand in POV-Ray's own terms (not Specula's export): the
// interiors are glass.inc's own I_Glass_Caustics1 and I_Glass_Caustics2 (ior 1.5, caustics 0.5
// and 1, fade_distance 1, fade_power 1001); the same spheres, floor, light and camera in
// POV-Ray's left-handed axes (z mirrored), with POV-Ray's defaults where the scene leaves them
// (ambient_light 1, a black background).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "glass.inc"

camera {
  location <0, 2.6, -6.5>
  look_at <0, 0.4, 0>
  right x * 160 / 120
  angle 55
}

light_source { <1, 7, -2> color rgb 1 }

#declare Glass = texture {
  pigment { rgbf <0.9, 1, 0.95, 0.85> }
  finish { ambient 0 diffuse 0.1 phong 0.8 phong_size 80 }
}

sphere { <-2, 0.8, 0>, 0.8 texture { Glass } interior { I_Glass_Caustics1 } }
sphere { <0, 0.8, 0>, 0.8 texture { Glass } interior { I_Glass_Caustics2 } }
sphere { <2, 0.8, 0>, 0.8 texture { Glass } interior { ior 1.5 fade_distance 1 fade_power 1001 } }

plane {
  y, 0
  pigment { checker rgb 0.9 rgb <0.5, 0.5, 0.55> }
  finish { ambient 0.1 diffuse 0.7 }
}
