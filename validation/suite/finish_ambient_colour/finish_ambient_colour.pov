// finish_ambient_colour, written by hand in POV-Ray's own terms (not Specula's export): the
// same spheres, floor, light and camera in POV-Ray's left-handed axes (z mirrored), with
// POV-Ray's defaults where the scene leaves them (a black background, max_trace_level 5).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1.0> }

camera {
  location <0, 1.6, -7>
  look_at <0, 0.7, 0>
  right x * 160 / 120
  angle 55
}

light_source { <3, 5, -5> color rgb 1 }

sphere {
  <-2.4, 1, 0>, 0.7
  pigment { rgb 0.9 }
  finish { ambient rgb <0.3, 0.1, 0.05> diffuse 0.5 }
}
// One number is a grey ambient.
sphere {
  <-0.8, 1, 0>, 0.7
  pigment { rgb <0.2, 0.6, 0.3> }
  finish { ambient 0.25 diffuse 0.5 }
}
// Emission only: POV-Ray's default ambient 0.1 must be switched off.
sphere {
  <0.8, 1, 0>, 0.7
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { ambient 0 emission rgb <0.4, 0.2, 0.1> diffuse 0.3 }
}
// Both scaled by the opacity 1 - filter - transmit = 0.4; refraction needs no interior
// at ior 1.
sphere {
  <2.4, 1, 0>, 0.7
  pigment { rgbft <0.5, 0.5, 0.9, 0.2, 0.4> }
  finish { ambient rgb <0.1, 0.2, 0.4> emission 0.3 diffuse 0.4 }
}

plane {
  y, 0.3
  pigment { rgb 0.7 }
  finish { ambient rgb <0.05, 0.1, 0.2> diffuse 0.6 }
}
