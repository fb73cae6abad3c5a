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

#declare Ball = texture {
  pigment {
    gradient y turbulence <0.5, 0.1, 0.3> octaves 5 omega 0.6 lambda 2.2 triangle_wave
    color_map { [0 rgb <0.9, 0.2, 0.2>] [1 rgb <0.2, 0.2, 0.9>] }
    scale 0.5
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 50 }
}
#declare Floor = texture {
  pigment { gradient x turbulence 0.35 color_map { [0 rgb 0.9] [0.5 rgb <0.3, 0.5, 0.3>] [1 rgb 0.1] } }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare Block = texture {
  pigment { bozo turbulence <0, 0.8, 0> color_map { [0 rgb 1] [1 rgb <0.1, 0.3, 0.1>] } scale 0.25 }
  finish { ambient 0.1 diffuse 0.6 }
}
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
plane { y, 0 texture { Floor } }
