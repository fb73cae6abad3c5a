// Written by hand: every wave POV-Ray shapes a pattern's value with. Six stripes of gradient x
// on the floor, one wave each (ramp, triangle, sine, scallop, cubic, poly), the poly wave with
// exponents 3 and 0.4 on balls of bozo and marble, and a normal whose bumps take a poly wave.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -6.5> look_at <0, 0.5, 0> angle 52 right x*image_width/image_height }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.2, 0.3> }

#declare M = color_map { [0 rgb <0.1, 0.15, 0.5>] [0.5 rgb <0.9, 0.5, 0.2>] [1 rgb <0.95, 0.95, 0.85>] }
box { <-4, -0.01, -2.5>, <4, 0, -1.5> pigment { gradient x color_map { M } ramp_wave scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }
box { <-4, -0.01, -1.5>, <4, 0, -0.5> pigment { gradient x color_map { M } triangle_wave scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }
box { <-4, -0.01, -0.5>, <4, 0, 0.5> pigment { gradient x color_map { M } sine_wave scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }
box { <-4, -0.01, 0.5>, <4, 0, 1.5> pigment { gradient x color_map { M } scallop_wave scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }
box { <-4, -0.01, 1.5>, <4, 0, 2.5> pigment { gradient x color_map { M } cubic_wave scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }
box { <-4, -0.01, 2.5>, <4, 0, 3.5> pigment { gradient x color_map { M } poly_wave 3 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }
sphere { <-1.6, 0.7, -0.6>, 0.7
  pigment { bozo color_map { M } poly_wave 0.4 scale 0.3 }
  finish { phong 0.4 }
}
sphere { <0, 0.7, 0.4>, 0.7
  pigment { marble turbulence 0.5 color_map { M } poly_wave 3 scale 0.6 }
  finish { phong 0.4 }
}
sphere { <1.6, 0.7, -0.6>, 0.7
  pigment { rgb <0.7, 0.7, 0.75> }
  normal { bumps 0.8 poly_wave 2 scale 0.2 }
  finish { phong 0.6 phong_size 60 }
}
