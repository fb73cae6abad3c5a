#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "textures.inc"
camera {
  location <0, 3, -7>
  look_at <0, 0.6, 0>
  right x * 160 / 120
  angle 45
}

light_source { <3, 7, -4> color rgb 1 }
light_source { <-5, 3, -5> color rgb <0.25, 0.25, 0.3> shadowless }

#declare Ball = texture { pigment { Jade } finish { ambient 0.1 diffuse 0.6 phong 0.6 phong_size 60 } }
#declare Floor = texture { pigment { Jade scale 2 } finish { ambient 0.1 diffuse 0.7 } }
#declare Block = texture {
  pigment {
    marble turbulence 0.9 octaves 3 omega 0.7 lambda 2.5 phase 0.3
    color_map { [0 rgb <0.9, 0.9, 0.85>] [0.5 rgb <0.4, 0.35, 0.3>] [1 rgb <0.1, 0.1, 0.1>] }
  }
  finish { ambient 0.1 diffuse 0.6 }
}
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
plane { y, 0 texture { Floor } }
