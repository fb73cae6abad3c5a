// texture_layered, written by hand in POV-Ray's own terms (not Specula's export): the same
// layered textures, objects, lights and camera in POV-Ray's left-handed axes (z mirrored),
// with POV-Ray's defaults where the scene leaves them (ambient_light 1, a black background,
// adc_bailout 1/255). Each layer is one texture of the list, the first at the bottom; every
// finish states ambient and diffuse, since POV-Ray's defaults (0.1, 0.6) would apply otherwise.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 2.4, -7.5>
  look_at <0, 0.7, 0>
  right x * 160 / 120
  angle 55
}

light_source { <4, 6, -5> color rgb 1 }
light_source { <-5, 4, -3> color rgb <0.4, 0.4, 0.5> }

// Wood: a gradient along y under a gradient along x that filters 0.6 and transmits 0.1.
sphere { <-2.7, 0.8, 0>, 0.8
  texture {
    pigment { gradient y frequency 2
      color_map { [0 rgb <0.8, 0.5, 0.25>] [1 rgb <0.55, 0.3, 0.12>] } }
    finish { ambient 0.1 diffuse 0.7 }
  }
  texture {
    pigment { gradient x frequency 3
      color_map { [0 rgbft <0.25, 0.12, 0.05, 0.6, 0.1>] [1 rgbft <0.5, 0.3, 0.15, 0.6, 0.1>] } }
    finish { ambient 0 diffuse 0.6 phong 0.6 phong_size 40 }
  }
}

// A coat of three: red, a half-transmitting white mirror, a filtering blue with its own mirror.
sphere { <-0.9, 0.8, 0>, 0.8
  texture { pigment { rgb <0.8, 0.15, 0.1> } finish { ambient 0.1 diffuse 0.7 phong 0.3 phong_size 20 } }
  texture { pigment { rgbt <0.9, 0.9, 0.9, 0.5> } finish { ambient 0 diffuse 0.5 reflection { 0.3 } } }
  texture {
    pigment { rgbft <0.2, 0.3, 0.9, 0.5, 0.2> }
    finish { ambient 0.05 diffuse 0.4 phong 0.8 phong_size 80 reflection { 0.1 } }
  }
}

// A bright layer under a lid that lets through 0.003, below adc_bailout: POV-Ray never shades it.
sphere { <0.9, 0.8, 0>, 0.8
  texture { pigment { rgb 1 } finish { ambient 0 emission 5 diffuse 0.5 } }
  texture { pigment { rgbt <0.5, 0.55, 0.6, 0.003> } finish { ambient 0.1 diffuse 0.6 } }
}

// Two transparent layers on a solid of ior 1.4: refraction and shadows through both.
sphere { <2.7, 0.8, 0>, 0.8
  texture { pigment { rgbf <0.9, 0.6, 0.6, 0.7> } finish { ambient 0 diffuse 0 } }
  texture { pigment { rgbft <0.7, 0.9, 0.9, 0.5, 0.3> } finish { ambient 0 diffuse 0 phong 0.9 phong_size 120 } }
  interior { ior 1.4 }
}

// Tiles under a transmitting blue glaze with an ambient of its own.
plane { y, 0
  texture {
    pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.3, 0.3, 0.35> }
    finish { ambient 0.1 diffuse 0.7 }
  }
  texture { pigment { rgbt <0.2, 0.3, 0.8, 0.7> } finish { ambient 0.2 diffuse 0.3 } }
}
