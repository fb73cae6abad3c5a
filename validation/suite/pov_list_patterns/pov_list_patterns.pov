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

#declare Floor = texture {
  pigment { hexagon rgb <0.85, 0.8, 0.7>, rgb <0.3, 0.35, 0.5>, rgb <0.6, 0.25, 0.15> scale 0.5 }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare KdHexagon = texture {
  hexagon
  texture { pigment { rgb <0.7, 0.6, 0.3> } finish { ambient 0.1 diffuse 0.25 phong 0.4 phong_size 40 } }
  texture { pigment { rgb <0.7, 0.6, 0.3> } finish { ambient 0.1 diffuse 0.5 phong 0.4 phong_size 40 } }
  texture { pigment { rgb <0.7, 0.6, 0.3> } finish { ambient 0.1 diffuse 0.85 phong 0.4 phong_size 40 } }
  turbulence 0.25
  scale 0.3
}
#declare Bricks = texture {
  pigment { brick rgb <0.8, 0.78, 0.72>, rgb <0.55, 0.18, 0.1> scale 0.06 }
  finish { ambient 0.1 diffuse 0.6 }
}
#declare BrickTurb = texture {
  pigment { brick rgb <0.8, 0.78, 0.72>, rgb <0.55, 0.18, 0.1> brick_size <1, 0.4, 0.7> mortar 0.08 turbulence 0.1 scale 0.5 }
  finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 }
}
plane { y, 0 texture { Floor } }
sphere { <0, 0, 0>, 1 texture { KdHexagon } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Bricks } translate <1.3, 0, 0.3> }
sphere { <0, 0, 0>, 0.45 texture { BrickTurb } translate <0.4, 0.45, -1.6> }
