// Written by hand: POV-Ray's average. On the ball, the weighted mean of a colour, a gradient
// and a rotated checker (weights 1, 2 and 0.5), scaled after its map; on the box, the mean of
// three normals (bumps, ripples, dents), one weight left out (1); on the floor, an average of
// two granites inside a checker's pigments.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -6.5> look_at <0, 0.8, 0> angle 48 right x*image_width/image_height }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.2, 0.3> }
plane { y, 0
  pigment {
    checker
    pigment { rgb <0.85, 0.8, 0.7> },
    pigment {
      average
      pigment_map {
        [1 granite color_map { [0 rgb <0.2, 0.3, 0.5>] [1 rgb <0.7, 0.7, 0.6>] } scale 0.4]
        [3 granite color_map { [0 rgb <0.6, 0.25, 0.15>] [1 rgb <0.1, 0.1, 0.1>] } scale 0.15]
      }
    }
    scale 0.75
  }
  finish { diffuse 0.8 ambient 0.1 }
}
sphere { <-1.4, 0.9, 0>, 0.9
  pigment {
    average
    pigment_map {
      [1 rgb <0.9, 0.35, 0.1>]
      [2 gradient y color_map { [0 rgb <0.1, 0.2, 0.8>] [1 rgb <0.95, 0.9, 0.4>] }]
      [0.5 checker rgb <0.1, 0.5, 0.2>, rgb <0.9, 0.85, 0.3> scale 0.2 rotate z*30]
    }
    scale <1.8, 0.9, 1.8> translate <0, -0.3, 0>
  }
  finish { diffuse 0.7 phong 0.5 phong_size 40 }
  rotate y*25
}
box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7>
  pigment { rgb <0.35, 0.55, 0.8> }
  normal {
    average
    normal_map {
      [2 bumps 0.8 scale 0.1]
      [ripples 0.6 frequency 4]
      [1.5 dents 0.7 scale 0.2]
    }
    scale <0.6, 1.4, 0.4>
  }
  finish { diffuse 0.7 ambient 0.15 phong 0.5 }
  rotate y*-30 translate <1.4, 0, 0.4>
}
