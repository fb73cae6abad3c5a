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

#declare Ball = texture { pigment { rgb <0.8, 0.55, 0.3> } normal { waves 0.8 frequency 3 phase 0.25 scale 0.5 } finish { ambient 0.1 diffuse 0.6 phong 0.6 phong_size 60 } }
#declare Floor = texture { pigment { rgb <0.6, 0.65, 0.7> } normal { waves 0.5 turbulence 0.4 scale 0.4 } finish { ambient 0.1 diffuse 0.7 phong 0.3 phong_size 20 } }
#declare Block = texture { pigment { rgb <0.35, 0.5, 0.8> } normal { waves 0.35 frequency 2 scale 0.05 } finish { ambient 0.1 diffuse 0.6 phong 0.6 phong_size 60 } }
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
plane { y, 0 texture { Floor } }
