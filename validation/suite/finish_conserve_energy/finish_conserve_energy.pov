// finish_conserve_energy, written by hand in POV-Ray's own terms, with the finishes of POV-Ray's
// own glass.inc (not Specula's export): the same spheres, floor, light and camera in POV-Ray's
// left-handed axes (z mirrored).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "glass.inc"

camera {
  location <0, 1.6, -7>
  look_at <0, 0.7, 0>
  right x * 160 / 120
  angle 55
}

background { rgb <0.3, 0.5, 0.8> }
light_source { <3, 5, -5> color rgb 1 }

#declare Glass_Interior = interior { ior 1.5 }

// F_Glass5: specular 0.7 roughness 0.001, reflection { 0.2, 1.0 fresnel on }, conserve_energy.
sphere {
  <-2.4, 1, 0>, 0.7
  pigment { rgbf <0.98, 0.98, 0.98, 0.9> }
  finish { F_Glass5 }
  interior { Glass_Interior }
}
// The same finish written out without conserve_energy.
sphere {
  <-0.8, 1, 0>, 0.7
  pigment { rgbf <0.98, 0.98, 0.98, 0.9> }
  finish {
    specular 0.7 roughness 0.001 ambient 0 diffuse 0
    reflection { 0.2, 1.0 fresnel on }
  }
  interior { Glass_Interior }
}
// F_Glass9: specular 0.8 roughness 0.001, reflection { 0.05, 1.0 }, conserve_energy.
sphere {
  <0.8, 1, 0>, 0.7
  pigment { rgbt <0.98, 0.98, 0.98, 0.8> }
  finish { F_Glass9 }
  interior { Glass_Interior }
}
// F_Glass6: specular 0.6 roughness 0.002, diffuse 0.1 brilliance 5,
// reflection { 0.1, 1.0 fresnel on }, conserve_energy.
sphere {
  <2.4, 1, 0>, 0.7
  pigment { rgbft <0.98, 0.98, 0.98, 0.5, 0.4> }
  finish { F_Glass6 }
  interior { Glass_Interior }
}

plane {
  y, 0.3
  pigment { checker rgb 0.9, rgb 0.15 }
  finish { ambient 0.1 diffuse 0.7 }
}
