// Written by hand: patterns that name no colours show POV-Ray's own. The list patterns
// checker, hexagon and brick (a colour per cell) and the blend patterns wood, agate, radial
// and bozo (a colour map of their own); import measures both from the installed POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -6.5> look_at <0, 0.7, 0> angle 50 right x*image_width/image_height }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.2, 0.3> }

plane { y, 0 pigment { checker scale 0.6 } finish { diffuse 0.8 } }
sphere { <-1.6, 0.8, 0>, 0.8 pigment { hexagon scale 0.25 rotate x*90 } finish { phong 0.4 } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6>
  pigment { brick scale 0.06 }
  rotate y*-30 translate <1.6, 0, 0.5>
}
sphere { <0, 0.45, -1.6>, 0.45 pigment { wood scale 0.15 rotate x*70 } }
sphere { <-0.9, 0.3, -2.4>, 0.3 pigment { agate scale 0.5 } }
sphere { <0.9, 0.3, -2.4>, 0.3 pigment { radial frequency 6 } }
sphere { <0.1, 1.6, 1.2>, 0.5 pigment { bozo scale 0.2 } }
