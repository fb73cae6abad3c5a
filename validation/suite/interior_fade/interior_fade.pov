// interior_fade, written by hand in POV-Ray's own terms (not Specula's export): the same
// spheres, floor, light and camera in POV-Ray's left-handed axes (z mirrored).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.6, -7>
  look_at <0, 0.7, 0>
  right x * 160 / 120
  angle 55
}

background { rgb <0.3, 0.5, 0.8> }
light_source { <3, 5, -5> color rgb 1 }

// Only the highlight and what comes through: POV-Ray's default ambient and diffuse are off.
#declare Glass = texture {
  pigment { rgbt <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 specular 0.5 roughness 0.005 }
}

sphere {
  <-2.4, 1, 0>, 0.7
  texture { Glass }
  interior { ior 1.3 fade_distance 0.6 fade_power 1 fade_color rgb <0.2, 0.5, 0.9> }
}
sphere {
  <-0.8, 1, 0>, 0.7
  texture { Glass }
  interior { ior 1.3 fade_distance 0.8 fade_power 2 fade_color rgb <0.9, 0.3, 0.1> }
}
// fade_power 1000 and above: exponential absorption.
sphere {
  <0.8, 1, 0>, 0.7
  texture { Glass }
  interior { ior 1.3 fade_distance 1 fade_power 1001 fade_color rgb <0.3, 0.8, 0.4> }
}
// fade_distance alone: POV-Ray halves the light at any depth, and spares shadow rays.
sphere {
  <2.4, 1, 0>, 0.7
  texture { Glass }
  interior { ior 1.3 fade_distance 0.5 }
}

plane {
  y, 0.3
  pigment { checker rgb 0.9, rgb 0.15 }
  finish { ambient 0.1 diffuse 0.7 }
}
