// Written by hand: pigment_map. A checker of two pigments on the floor, one of them a
// gradient; a gradient blending a colour, a marble and a checker on the ball, the whole
// pigment scaled and moved after its map (POV-Ray reads the entries at the point the
// gradient saw); an onion whose map holds a radial with a pigment_map of its own, two deep,
// on the box; marble's own turbulence choosing between two granites on the small ball.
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
    pigment { gradient x color_map { [0 rgb <0.2, 0.3, 0.5>] [1 rgb <0.6, 0.25, 0.15>] } scale 0.5 }
    scale 0.75
  }
  finish { diffuse 0.8 ambient 0.1 }
}
sphere { <-1.4, 0.9, 0>, 0.9
  pigment {
    gradient y
    pigment_map {
      [0.15 rgb <0.9, 0.35, 0.1>]
      [0.5 marble turbulence 0.6 color_map { [0 rgb <0.95, 0.95, 0.9>] [1 rgb <0.2, 0.25, 0.5>] } scale 0.4]
      [0.85 checker rgb <0.1, 0.5, 0.2>, rgb <0.9, 0.85, 0.3> scale 0.2 rotate z*30]
    }
    scale 1.8 translate <0, -0.9, 0>
  }
  finish { diffuse 0.7 phong 0.5 phong_size 40 }
  rotate y*25
}
box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7>
  pigment {
    onion
    pigment_map {
      [0.3 rgb <0.9, 0.9, 0.9>]
      [0.7 radial frequency 6
           pigment_map { [0.4 rgb <0.8, 0.1, 0.1>] [0.6 gradient y color_map { [0 rgb <0.1, 0.2, 0.8>] [1 rgb <0.9, 0.8, 0.2>] } scale 0.3] }
           rotate x*90]
    }
    scale 0.6 translate <0, 0.7, 0>
  }
  finish { diffuse 0.7 ambient 0.15 }
  rotate y*-30 translate <1.4, 0, 0.4>
}
sphere { <0.1, 0.45, -1.6>, 0.45
  pigment {
    marble turbulence 0.8
    pigment_map {
      [0.3 granite color_map { [0 rgb <0.7, 0.6, 0.5>] [1 rgb <0.3, 0.2, 0.2>] } scale 0.5]
      [0.7 granite color_map { [0 rgb <0.2, 0.4, 0.3>] [1 rgb <0.9, 0.9, 0.8>] } scale 0.25]
    }
    scale 0.5
  }
  finish { diffuse 0.75 phong 0.3 }
}
