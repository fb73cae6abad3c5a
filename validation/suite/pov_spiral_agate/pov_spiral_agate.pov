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
    spiral1 5 turbulence 0.2 color_map { [0 rgb <0.9, 0.9, 0.8>] [1 rgb <0.2, 0.35, 0.2>] } rotate <-90, 0, 0> scale 0.6
  }
  finish { ambient 0.1 diffuse 0.7 }
}
#declare Agate = texture {
  pigment {
    agate color_map { [0 rgb <0.95, 0.9, 0.8>] [0.5 rgb <0.7, 0.45, 0.3>] [0.8 rgb <0.45, 0.2, 0.1>] [1 rgb <0.2, 0.05, 0.05>] } scale 0.6
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 50 }
}
#declare Spiral2 = texture {
  pigment {
    spiral2 3 turbulence 0.15 noise_generator 1 sine_wave color_map { [0 rgb <0.9, 0.9, 0.8>] [1 rgb <0.2, 0.35, 0.2>] } scale 0.5
  }
  finish { ambient 0.1 diffuse 0.6 }
}
#declare AgateTurb = texture {
  pigment {
    agate agate_turb 0.5 turbulence 0.3 octaves 4 noise_generator 3 frequency 2 color_map { [0 rgb <0.05, 0.1, 0.3>] [0.5 rgb <0.3, 0.5, 0.8>] [1 rgb <0.9, 0.95, 1>] } scale 0.4
  }
  finish { ambient 0.1 diffuse 0.6 phong 0.5 phong_size 50 }
}
plane { y, 0 texture { Floor } }
sphere { <0, 0, 0>, 1 texture { Agate } translate <-1.2, 1, -0.2> }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Spiral2 } translate <1.3, 0, 0.3> }
sphere { <0, 0, 0>, 0.45 texture { AgateTurb } translate <0.4, 0.45, -1.6> }
