#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "stones1.inc"
camera {
  location <0, 3, -7>
  look_at <0, 0.6, 0>
  right x * 160 / 120
  angle 45
}

light_source { <3, 7, -4> color rgb 1 }
light_source { <-5, 3, -5> color rgb <0.25, 0.25, 0.3> shadowless }

#declare Ball = texture { T_Grnt27 finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 } }
#declare Floor = texture { T_Grnt27 finish { ambient 0.1 diffuse 0.7 } scale 3 }
#declare Block = texture {
  pigment {
    granite turbulence <0.4, 0.1, 0.25> octaves 4 omega 1.25 frequency 2 sine_wave
    color_map { [0 rgb <0.2, 0.3, 0.5>] [1 rgb <0.9, 0.85, 0.8>] }
  }
  finish { ambient 0.1 diffuse 0.6 }
}
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
plane { y, 0 texture { Floor } }
