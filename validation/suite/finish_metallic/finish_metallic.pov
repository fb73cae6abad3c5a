// finish_metallic, written by hand in POV-Ray's own terms (not Specula's export): the same
// spheres, lights and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's
// defaults where the scene leaves them (ambient_light 1, max_trace_level 5, adc_bailout 1/255,
// a black background).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.6, -7>
  look_at <0, 0.7, 0>
  right x * 160 / 120
  angle 55
}

light_source { <2, 4, -6> color rgb 1 }
light_source { <-7, 1.5, -0.5> color rgb 0.6 }

#declare Gold = pigment { rgb <0.8, 0.55, 0.1> }

// The bare keyword `metallic` means metallic 1.
sphere {
  <-2.4, 1, 0>, 0.7
  pigment { Gold }
  finish { ambient 0.1 diffuse 0.4 phong 0.9 phong_size 30 metallic }
}
sphere {
  <-0.8, 1, 0>, 0.7
  pigment { rgb <0.7, 0.3, 0.15> }
  finish { ambient 0.1 diffuse 0.4 phong 0.9 phong_size 60 metallic 0.5 }
}
// Blinn's exponent 20 is roughness 1/20.
sphere {
  <0.8, 1, 0>, 0.7
  pigment { Gold }
  finish { ambient 0.1 diffuse 0.4 specular 0.9 roughness 0.05 metallic }
}
// One metallic tints both highlights of a finish.
sphere {
  <2.4, 1, 0>, 0.7
  pigment { rgb <0.3, 0.5, 0.9> }
  finish { ambient 0.1 diffuse 0.4 phong 0.5 phong_size 20 specular 0.5 roughness 0.025 metallic }
}
