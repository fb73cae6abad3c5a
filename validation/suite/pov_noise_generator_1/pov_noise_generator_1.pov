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

#declare Bozo_Map = color_map { [0 rgb <0.9, 0.8, 0.2>] [0.4 rgb <0.8, 0.3, 0.1>] [0.6 rgb <0.2, 0.3, 0.7>] [1 rgb <0.05, 0.05, 0.1>] }
#declare Ball = texture { pigment { bozo noise_generator 1 color_map { Bozo_Map } scale 0.4 } finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 50 } }
#declare Floor = texture {
  pigment {
    granite noise_generator 1
    color_map { [0 rgb <0.85, 0.85, 0.8>] [0.5 rgb <0.4, 0.4, 0.45>] [1 rgb <0.1, 0.1, 0.1>] }
    scale 2
  }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare Block = texture { pigment { bozo noise_generator 1 turbulence 0.6 color_map { Bozo_Map } scale 0.3 } finish { ambient 0.1 diffuse 0.6 } }
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
plane { y, 0 texture { Floor } }
