// Written by hand: sunlight (a parallel light), ground fog, wood and granite whose objects are
// moved before their textures (so the textures stay), a global noise generator, a layered
// texture on a sphere and an iridescent film.
#version 3.7;
#include "colors.inc"
#include "woods.inc"
#include "stones2.inc"
#include "finish.inc"
global_settings { assumed_gamma 1.0 noise_generator 1 irid_wavelength rgb <0.65, 0.5, 0.45> }
camera { location <0, 1.8, -5.5> look_at <0, 0.6, 0> angle 50 right x*image_width/image_height }
light_source { <10, 12, -8> color rgb <1, 0.97, 0.9> parallel point_at <0, 0, 0> }
light_source { <-3, 3, -6> color rgb 0.3 }
background { color rgb <0.55, 0.65, 0.8> }
fog { fog_type 2 distance 12 fog_offset 0.2 fog_alt 0.3 color rgb <0.85, 0.85, 0.9> }
plane { y, 0 texture { T_Wood12 scale 0.6 rotate x*90 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5>
  rotate y*25 translate <-1.5, 0, 0.5>
  texture { T_Stone25 scale 0.6 }
}
sphere { <0, 0, 0>, 0.7
  translate <0.2, 0.7, 0>
  texture { pigment { bozo color_map { [0 rgb <0.2, 0.4, 0.8>] [1 rgb <0.9, 0.9, 0.95>] } scale 0.3 }
            finish { phong 0.6 phong_size 60 } }
  texture { pigment { gradient y color_map { [0 rgbt <1, 0.8, 0.2, 0.4>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <1, 0.8, 0.2, 0.4>] } scale 0.25 } }
}
sphere { <1.7, 0.55, -0.3>, 0.55
  pigment { color rgb <0.3, 0.05, 0.1> }
  finish { Shiny irid { 0.35 thickness 0.6 turbulence 0.2 } }
}
