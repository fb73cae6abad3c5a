// A still life written by hand: gold, glass and stone on a checker floor.
#version 3.7;
#include "colors.inc"
#include "golds.inc"
#include "glass.inc"
#include "stones1.inc"
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera {
  location <0, 2.5, -6>
  look_at <0, 0.8, 0>
  right x*image_width/image_height
  angle 45
}
light_source { <-4, 7, -5> color rgb <1, 0.95, 0.9> }
light_source { <5, 4, -3> color rgb 0.4 shadowless }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, 0
  pigment { checker color White color rgb <0.3, 0.3, 0.35> scale 0.8 }
  finish { diffuse 0.7 ambient 0.1 }
}
sphere { <-1.3, 1, 0.5>, 1 texture { T_Gold_3C } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6>
  texture { T_Stone9 scale 0.5 }
  rotate y*30 translate <1.6, 0, 0.3>
}
sphere { <0.3, 0.5, -1.4>, 0.5
  material { texture { pigment { color rgbf <0.9, 1, 0.95, 0.9> } finish { F_Glass1 } } interior { I_Glass1 } }
}
