#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "skies.inc"
#include "functions.inc"
camera {
  location <0, 3, -7>
  look_at <0, 0.6, 0>
  right x * 160 / 120
  angle 45
}

light_source { <3, 7, -4> color rgb 1 }
light_source { <-5, 3, -5> color rgb <0.25, 0.25, 0.3> shadowless }

#declare Ball = texture { pigment { P_Cloud2 scale 0.2 } finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 } }
#declare Small = texture { pigment { P_Cloud4 scale 0.6 } finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 60 } }
#declare Floor = texture { pigment { cells turbulence 0.2 color_map { [0 rgb <0.8, 0.25, 0.2>] [0.33 rgb <0.9, 0.8, 0.3>] [0.66 rgb <0.25, 0.6, 0.35>] [1 rgb <0.2, 0.3, 0.75>] } scale 0.5 } finish { ambient 0.1 diffuse 0.7 } }
#declare Block = texture { pigment { function { f_dents(x, y, z) } color_map { [0 rgb <0.85, 0.8, 0.7>] [0.3 rgb <0.55, 0.45, 0.35>] [1 rgb <0.1, 0.08, 0.05>] } scale 0.25 } finish { ambient 0.1 diffuse 0.6 } }
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
sphere { <0, 0, 0>, 0.5 texture { Small } translate <0.1, 0.5, -1.9> }
plane { y, 0 texture { Floor } }
