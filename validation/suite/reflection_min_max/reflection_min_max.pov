// reflection_min_max, written by hand in POV-Ray's own terms (not Specula's export): the same
// spheres, floor, light and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's
// defaults where the scene leaves them (ambient_light 1, max_trace_level 5, adc_bailout 1/255).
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

// reflection { min, max }: blended by 1 - cos, falloff 1.
sphere {
  <-2.4, 1, 0>, 0.7
  pigment { rgb <0.2, 0.2, 0.25> }
  finish { ambient 0.1 diffuse 0.3 reflection { 0.1, 0.8 } }
}
// The same blend by Fresnel's coefficient for the interior's ior.
sphere {
  <-0.8, 1, 0>, 0.7
  pigment { rgb <0.1, 0.15, 0.2> }
  finish { ambient 0.1 diffuse 0.3 reflection { 0.2, 1 fresnel on } }
  interior { ior 1.5 }
}
sphere {
  <0.8, 1, 0>, 0.7
  pigment { rgb <0.3, 0.1, 0.1> }
  finish { ambient 0.1 diffuse 0.3 reflection { 0.05, rgb <0.9, 0.7, 0.5> falloff 3 exponent 0.7 } }
}
// One colour is both min and max; metallic tints it by the pigment.
sphere {
  <2.4, 1, 0>, 0.7
  pigment { rgb <0.9, 0.6, 0.15> }
  finish { ambient 0.1 diffuse 0.3 reflection { 0.6 metallic } }
}

plane {
  y, 0.3
  pigment { checker rgb 0.9, rgb 0.15 }
  finish { ambient 0.1 diffuse 0.7 }
}
