#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "woods.inc"
camera {
  location <0, 3, -7>
  look_at <0, 0.6, 0>
  right x * 160 / 120
  angle 45
}

light_source { <3, 7, -4> color rgb 1 }
light_source { <-5, 3, -5> color rgb <0.25, 0.25, 0.3> shadowless }

#declare Ball = texture { T_Wood33 finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 80 } }
#declare Floor = texture { T_Wood33 finish { ambient 0.1 diffuse 0.7 } scale 4 }
#declare Block = texture {
  pigment {
    wood turbulence <0.3, 0.05, 0> ramp_wave
    color_map { [0 rgb <0.8, 0.6, 0.35>] [1 rgb <0.35, 0.2, 0.1>] }
    scale 0.3
  }
  finish { ambient 0.1 diffuse 0.6 }
}
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
plane { y, 0 texture { Floor } }
