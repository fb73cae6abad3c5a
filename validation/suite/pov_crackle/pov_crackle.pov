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

#declare Ball = texture {
  pigment { function { f_crackle(x, y, z) } color_map { [0 rgb <0.08, 0.08, 0.1>] [0.06 rgb <0.3, 0.26, 0.22>] [0.25 rgb <0.75, 0.7, 0.58>] [1 rgb <0.95, 0.93, 0.88>] } scale 0.35 }
  finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 }
}
#declare Floor = texture {
  pigment {
    crackle metric 1 form <1, 0, 0> offset 0.15 frequency 2 phase 0.25
    color_map { [0 rgb <0.15, 0.25, 0.45>] [0.5 rgb <0.85, 0.8, 0.55>] [1 rgb <0.55, 0.2, 0.15>] }
    scale 1.2
  }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare Block = texture { pigment { crackle solid metric 3 color_map { [0 rgb <0.9, 0.3, 0.2>] [0.35 rgb <0.95, 0.85, 0.3>] [0.65 rgb <0.2, 0.55, 0.3>] [1 rgb <0.15, 0.2, 0.6>] } scale 0.3 } finish { ambient 0.1 diffuse 0.6 } }
#declare Small = texture {
  pigment {
    crackle metric 1.5 form <-0.7, 0.9, 0.25> offset 0.1 sine_wave
    turbulence 0.3 lambda 2.5 omega 0.75 octaves 5
    color_map { [0 rgb <0.05, 0.05, 0.05>] [0.4 rgb <0.6, 0.3, 0.5>] [1 rgb <1, 0.95, 0.9>] }
    scale 0.25
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 60 }
}
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
sphere { <0, 0, 0>, 0.5 texture { Small } translate <0.1, 0.5, -1.9> }
plane { y, 0 texture { Floor } }
