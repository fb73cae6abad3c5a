#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera {
  location <0, 3, -7>
  look_at <0, 0.6, 0>
  right x * 160 / 120
  angle 45
}

light_source { <3, 7, -4> color rgb 1 }
light_source { <-5, 3, -5> color rgb <0.25, 0.25, 0.3> shadowless }

#declare Ball = texture { pigment { ripples frequency 3 phase 0.2 color_map { [0 rgb <0.05, 0.15, 0.35>] [0.5 rgb <0.3, 0.6, 0.8>] [1 rgb <0.9, 0.95, 1>] } scale 0.5 } finish { ambient 0.1 diffuse 0.6 phong 0.6 phong_size 60 } }
#declare Floor = texture { pigment { waves frequency 2 phase 0.1 turbulence 0.3 color_map { [0 rgb <0.45, 0.35, 0.2>] [0.5 rgb <0.85, 0.75, 0.5>] [1 rgb <0.3, 0.22, 0.12>] } scale 0.8 } finish { ambient 0.1 diffuse 0.7 } }
#declare Block = texture { pigment { function { f_ripples(x, y, z) } color_map { [0 rgb <0.9, 0.9, 0.85>] [0.5 rgb <0.6, 0.2, 0.25>] [1 rgb <0.1, 0.1, 0.15>] } scale 0.2 } finish { ambient 0.1 diffuse 0.6 } }
#declare Small = texture { pigment { function { f_waves(x, y, z) } triangle_wave color_map { [0.75 rgb <0.05, 0.15, 0.35>] [0.88 rgb <0.3, 0.6, 0.8>] [1 rgb <0.95, 0.97, 1>] } scale 0.06 } finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 60 } }
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
sphere { <0, 0, 0>, 0.5 texture { Small } translate <0.1, 0.5, -1.9> }
plane { y, 0 texture { Floor } }
