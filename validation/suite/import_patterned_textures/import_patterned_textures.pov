// Written by hand: patterned textures. A checker choosing between two whole textures, a
// hexagon of three, and a texture_map blending two textures that differ in their diffuse
// and highlight, on a floor, a ball and a box, moved after their textures.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.4, -6> look_at <0, 0.7, 0> angle 48 right x*image_width/image_height }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.2, 0.3> }
#declare T_Matte = texture { pigment { rgb <0.8, 0.75, 0.6> } finish { diffuse 0.8 } }
#declare T_Gloss = texture { pigment { rgb <0.2, 0.3, 0.6> } finish { diffuse 0.5 phong 0.7 phong_size 60 } }
plane { y, 0
  texture { checker texture { T_Matte } texture { T_Gloss } scale 0.75 }
}
sphere { <-1.3, 0.9, 0>, 0.9
  texture {
    gradient y
    texture_map {
      [0.2 pigment { rgb <0.9, 0.4, 0.1> } finish { diffuse 0.9 phong 0.1 }]
      [0.8 pigment { rgb <0.9, 0.4, 0.1> } finish { diffuse 0.3 phong 0.9 }]
    }
    scale 0.5 translate <0, 0.1, 0>
  }
  rotate z*20
}
box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7>
  texture {
    hexagon
    texture { pigment { rgb <0.9, 0.2, 0.2> } finish { diffuse 0.7 } }
    texture { pigment { rgb <0.2, 0.8, 0.3> } finish { diffuse 0.7 phong 0.5 } }
    texture { pigment { rgb <0.9, 0.9, 0.9> } finish { diffuse 0.6 ambient 0.3 } }
    rotate x*90 scale 0.3
  }
  rotate y*-30 translate <1.4, 0, 0.4>
}
