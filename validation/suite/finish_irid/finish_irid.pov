// finish_irid, written by hand in POV-Ray's own terms (not Specula's export): the same spheres,
// lights and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's defaults where
// the scene leaves them (ambient_light 1, irid_wavelength <0.70, 0.52, 0.48>, a black
// background).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.6, -7>
  look_at <0, 0.8, 0>
  right x * 160 / 120
  angle 55
}

light_source { <3, 5, -6> color rgb 1 }
light_source { <-6, 2, -2> color rgb 0.5 }

// The film tints the diffuse light.
sphere {
  <-2.1, 0.8, 0>, 0.8
  pigment { rgb 0.7 }
  finish { ambient 0.1 diffuse 0.7 irid { 0.4 thickness 0.6 } }
}
// The diffuse light and the highlight together.
sphere {
  <0, 0.8, 0>, 0.8
  pigment { rgb <0.3, 0.3, 0.6> }
  finish { ambient 0.1 diffuse 0.5 phong 0.8 phong_size 40 irid { 0.7 thickness 0.25 } }
}
// And the mirrored colour, along the mirror ray. Blinn's exponent 60 is roughness 1/60.
sphere {
  <2.1, 0.8, 0>, 0.8
  pigment { rgb 0.2 }
  finish {
    ambient 0.05 diffuse 0.2 specular 0.6 roughness 1/60 reflection 0.6
    irid { 0.5 thickness 1.3 }
  }
}
plane {
  y, 0
  pigment { checker rgb 0.9 rgb <0.35, 0.35, 0.4> }
  finish { ambient 0.1 diffuse 0.7 }
}
