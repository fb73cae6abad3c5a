#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 3, -7>
  look_at <0, 0.6, 0>
  right x * 160 / 120
  angle 45
}

light_source { <3, 7, -4> color rgb 1 }
light_source { <-5, 3, -5> color rgb <0.25, 0.25, 0.3> shadowless }

// Normals by POV-Ray's slope method on patterns with a turbulence warp: POV-Ray warps the
// point once and reads the pattern at four points around the warped one.
#declare Shiny = finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 40 }
sphere { <0, 0, 0>, 1
  texture { pigment { rgb <0.8, 0.7, 0.5> } normal { bozo 0.8 turbulence 0.6 scale 0.4 } finish { Shiny } }
  translate <-1.2, 1, -0.2> }
sphere { <0, 0, 0>, 0.8
  texture { pigment { rgb <0.5, 0.7, 0.8> } normal { granite 0.5 turbulence <0.4, 0.1, 0.3> octaves 3 scale 1.5 } finish { Shiny } }
  translate <0.9, 0.8, 0.6> }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5>
  texture { pigment { rgb <0.7, 0.8, 0.6> } normal { gradient x 0.6 turbulence 0.5 scale 0.3 } finish { Shiny } }
  rotate 20 * y translate <2.2, 0, -0.9> }
sphere { <0, 0, 0>, 0.45
  texture { pigment { rgb <0.9, 0.6, 0.6> } normal { crackle 0.7 turbulence 0.3 scale 0.25 } finish { Shiny } }
  translate <-0.2, 0.45, -1.5> }
sphere { <0, 0, 0>, 0.4
  texture { pigment { rgb <0.6, 0.6, 0.9> } normal { agate 0.4 agate_turb 0.6 scale 0.5 } finish { Shiny } }
  translate <-2.4, 0.4, -1.2> }
plane { y, 0
  texture { pigment { rgb 0.75 } normal { leopard 0.6 turbulence 0.25 omega 0.7 scale 0.15 } finish { ambient 0.1 diffuse 0.7 } } }
