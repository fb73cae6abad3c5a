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

// Warps act where they are written among the transformations; the pattern's own turbulence
// keyword acts last, in pattern space.
#declare Ball = texture {
  pigment {
    gradient y triangle_wave
    color_map { [0 rgb <0.9, 0.2, 0.2>] [1 rgb <0.2, 0.2, 0.9>] }
    scale 0.5
    warp { turbulence <0.4, 0.2, 0.1> octaves 4 omega 0.6 lambda 2.3 }
    scale 1.5
    rotate 20 * z
  }
  normal { bumps 0.25 scale 0.15 warp { turbulence 0.5 octaves 3 } scale 1.5 }
  finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 50 }
}
#declare Floor = texture {
  pigment {
    checker rgb <0.9, 0.9, 0.85>, rgb <0.15, 0.35, 0.2>
    scale 0.5
    warp { turbulence 0.3 octaves 2 }
    warp { turbulence <0.2, 0, 0.2> lambda 3 }
    scale 1.6
  }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare Block = texture {
  pigment {
    marble turbulence 0.8
    color_map { [0 rgb <0.95, 0.9, 0.8>] [0.7 rgb <0.6, 0.45, 0.3>] [1 rgb <0.2, 0.1, 0.05>] }
    warp { turbulence <0, 0.6, 0> lambda 3 }
    scale 0.5
  }
  normal { onion 0.3 rotate 30 * z warp { turbulence <0.3, 0, 0.3> omega 0.6 } scale 0.3 }
  finish { ambient 0.1 diffuse 0.6 }
}
// The diffuse amount follows a hexagon: three textures alike but for it.
#declare Pebble = texture {
  hexagon
    texture { pigment { rgb <0.85, 0.7, 0.45> } finish { ambient 0.1 diffuse 0.8 } }
    texture { pigment { rgb <0.85, 0.7, 0.45> } finish { ambient 0.1 diffuse 0.5 } }
    texture { pigment { rgb <0.85, 0.7, 0.45> } finish { ambient 0.1 diffuse 0.3 } }
  turbulence 0.2
  warp { turbulence 0.4 octaves 3 omega 0.7 }
  scale 0.12
}
#declare Bead = texture {
  pigment {
    bozo turbulence 0.3 noise_generator 3
    color_map { [0 rgb <0.2, 0.5, 0.6>] [1 rgb <0.95, 0.9, 0.5>] }
    scale 0.2
    warp { turbulence <0.7, 0.3, 0.5> octaves 5 omega 0.45 lambda 1.8 }
    translate <0.3, 0, -0.1>
  }
  finish { ambient 0.1 diffuse 0.7 phong 0.3 phong_size 30 }
}
sphere { <0, 0, 0>, 1 texture { Ball } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Block } translate <1.3, 0, 0.3> }
sphere { <0, 0, 0>, 0.4 texture { Pebble } translate <0.1, 0.4, -1.6> }
sphere { <0, 0, 0>, 0.3 texture { Bead } translate <-2.3, 0.3, -1.4> }
plane { y, 0 texture { Floor } }
