// Written by hand: normal_map. A checker of two normals on the floor; a gradient blending
// bumps and wrinkles on the ball, moved after its map (POV-Ray reads the entries at the point
// and in the frame the gradient saw); an onion blending a granite slope and dents, stretched
// unevenly (the entries' normals blend in the stretched frame), on the box; marble's own
// turbulence choosing between bumps and waves on the small ball.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -6.5> look_at <0, 0.8, 0> angle 48 right x*image_width/image_height }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.2, 0.3> }
plane { y, 0
  pigment { rgb <0.8, 0.75, 0.65> }
  normal {
    checker normal { bumps 0.4 scale 0.15 }, normal { ripples 0.6 frequency 3 }
    scale 1.5
  }
  finish { diffuse 0.8 ambient 0.1 specular 0.3 roughness 0.05 }
}
sphere { <-1.4, 0.9, 0>, 0.9
  pigment { rgb <0.9, 0.45, 0.2> }
  normal {
    gradient y
    normal_map {
      [0.2 bumps 0.8 scale 0.15]
      [0.8 wrinkles 0.6 scale 0.3]
    }
    scale 1.8 translate <0, -0.9, 0>
  }
  finish { diffuse 0.7 phong 0.6 phong_size 40 }
  rotate y*25
}
box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7>
  pigment { rgb <0.35, 0.55, 0.8> }
  normal {
    onion
    normal_map {
      [0.3 granite 0.5 scale 0.3]
      [0.7 dents 0.8 scale 0.2]
    }
    scale <0.6, 1.4, 0.4> translate <0, 0.7, 0>
  }
  finish { diffuse 0.7 ambient 0.15 phong 0.4 }
  rotate y*-30 translate <1.4, 0, 0.4>
}
sphere { <0.1, 0.45, -1.6>, 0.45
  pigment { rgb <0.85, 0.85, 0.8> }
  normal {
    marble turbulence 0.8
    normal_map {
      [0.3 bumps 0.5 scale 0.1]
      [0.7 waves 0.5 frequency 5]
    }
    scale 0.5
  }
  finish { diffuse 0.75 phong 0.5 }
}
