// interior_dispersion, written by hand in POV-Ray's own terms (not Specula's export): the
// spheres' interiors are glass.inc's own I_Glass_Dispersion1 and I_Glass_Dispersion2 (ior 1.5,
// dispersion 1.02 and 1.15, fade_distance 1, fade_power 1001, POV-Ray's default 7 bands); the
// slab's disperses 1.3 in 3 bands. The same objects, light and camera in POV-Ray's
// left-handed axes (z mirrored, so the slab's turns about x and y change sign), with POV-Ray's
// defaults where the scene leaves them (ambient_light 1, a black background).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "glass.inc"

camera {
  location <0, 1.4, -6.5>
  look_at <0, 0.9, 0>
  right x * 160 / 120
  angle 55
}

light_source { <2, 6, -5> color rgb 1 }

// Only the highlight and what comes through (and on the slab a weak mirror): POV-Ray's
// default ambient and diffuse are off.
#declare Glass = texture {
  pigment { rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.7 phong_size 120 }
}
#declare Mirrored_Glass = texture {
  pigment { rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.7 phong_size 120 reflection 0.1 }
}

sphere { <-1.9, 0.9, 0>, 0.8 texture { Glass } interior { I_Glass_Dispersion1 } }
sphere { <0, 0.9, 0>, 0.8 texture { Glass } interior { I_Glass_Dispersion2 } }
box {
  <-0.5, -0.7, -0.15>, <0.5, 0.7, 0.15>
  texture { Mirrored_Glass }
  interior { ior 1.5 dispersion 1.3 dispersion_samples 3 }
  rotate <0, -50, 25>
  translate <1.9, 0.95, 0>
}

// A black and white checker wall behind the glass, its squares a quarter unit wide.
plane {
  z, 2.55
  pigment { checker rgb 1, rgb 0.02 scale 0.25 }
  finish { ambient 0.6 diffuse 0.4 }
}

plane {
  y, 0
  pigment { checker rgb 0.9, rgb <0.3, 0.3, 0.35> }
  finish { ambient 0.2 diffuse 0.6 }
}
