// Written by hand: a spotlight and a soft area light, a union of metal and jade moved as one,
// an object declared once and placed twice, a camera given by its direction, and fog.
#version 3.7;
#include "colors.inc"
#include "metals.inc"
#include "textures.inc"
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.85, 0.9> }
camera {
  location <1, 3, -7>
  direction <0, 0, 1.6>
  right x*4/3
  look_at <0, 0.7, 0>
}
light_source { <3, 6, -4> color White
  spotlight point_at <0, 0, 0> radius 12 falloff 25 tightness 5
}
light_source { <-4, 5, -2> color rgb <0.5, 0.45, 0.4>
  area_light <1.5, 0, 0>, <0, 0, 1.5>, 3, 3
  fade_distance 6 fade_power 2
}
fog { distance 40 color rgb <0.6, 0.65, 0.7> }
plane { y, -0.001 pigment { color rgb <0.5, 0.45, 0.4> } finish { diffuse 0.8 } }
#declare Post = box { <-0.2, 0, -0.2>, <0.2, 1.6, 0.2> texture { T_Chrome_3C } }
object { Post translate <-2, 0, 1> }
object { Post rotate y*45 translate <2, 0, 1.5> }
union {
  sphere { <-0.7, 0.6, 0>, 0.6 pigment { Jade scale 0.4 } finish { phong 0.4 } }
  sphere { <0.7, 0.6, 0>, 0.6 }
  box { <-1.4, 0, -0.3>, <1.4, 0.05, 0.3> }
  texture { T_Brass_2B }
  rotate y*-20
  translate <0, 0, -0.5>
}
