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
  pigment {
    onion turbulence 0.15 color_map { [0 rgb <0.9, 0.85, 0.7>] [0.5 rgb <0.7, 0.25, 0.1>] [1 rgb <0.15, 0.1, 0.3>] } scale 0.7
  }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare Leopard = texture {
  pigment {
    leopard color_map { [0 rgb <0.85, 0.7, 0.35>] [0.3 rgb <0.85, 0.7, 0.35>] [0.45 rgb <0.25, 0.15, 0.05>] [1 rgb <0.1, 0.05, 0>] } scale 0.12
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 }
}
#declare Spherical = texture {
  pigment {
    spherical frequency 3 triangle_wave color_map { [0 rgb <0.95, 0.8, 0.3>] [1 rgb <0.5, 0.1, 0.1>] } scale 0.9 translate <0.3, 0.4, -0.5>
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 }
}
#declare Cylindrical = texture {
  pigment {
    cylindrical turbulence 0.1 frequency 2 color_map { [0 rgb <0.1, 0.2, 0.5>] [0.6 rgb <0.4, 0.8, 0.7>] [1 rgb <0.95, 0.95, 0.9>] } scale 0.7
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.4 phong_size 40 }
}
#declare Boxed = texture {
  pigment {
    boxed frequency 3 sine_wave color_map { [0 rgb <0.9, 0.85, 0.7>] [0.5 rgb <0.7, 0.25, 0.1>] [1 rgb <0.15, 0.1, 0.3>] } scale 0.8 translate <0.2, 0.6, -0.5>
  }
  finish { ambient 0.1 diffuse 0.6 }
}
#declare Planar = texture {
  pigment {
    planar turbulence <0, 0.2, 0> phase 0.3 color_map { [0 rgb <0.1, 0.2, 0.5>] [0.6 rgb <0.4, 0.8, 0.7>] [1 rgb <0.95, 0.95, 0.9>] } scale 0.4 translate <0, 0.5, 0>
  }
  finish { ambient 0.1 diffuse 0.6 }
}
#declare Radial = texture {
  pigment {
    radial frequency 6 phase 0.1 color_map { [0 rgb <0.95, 0.8, 0.3>] [1 rgb <0.5, 0.1, 0.1>] }
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.3 phong_size 20 }
}
plane { y, 0 texture { Floor } }
sphere { <0, 0, 0>, 0.6 texture { Leopard } translate <-1.8, 0.6, -0.6> }
sphere { <0, 0, 0>, 0.6 texture { Spherical } translate <0, 0.6, -1> }
sphere { <0, 0, 0>, 0.6 texture { Cylindrical } translate <1.8, 0.6, -0.6> }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> texture { Boxed } translate <-1.2, 0, 1.2> }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> texture { Planar } translate <1.2, 0, 1.2> }
sphere { <0, 0, 0>, 1.2 texture { Radial } translate <0, 1.2, 2.6> }
