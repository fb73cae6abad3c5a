// finish_backside, written by hand in POV-Ray's own terms (not Specula's export): the same
// floor, spheres, lights and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's
// defaults where the scene leaves them (ambient_light 1, a black background). The second
// value of `diffuse` is POV-Ray's backside coefficient: a light on the far side of a surface
// from the viewer lights it by that value alone, with no highlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4.5, -6>
  look_at <0, 0, 0>
  right x * 160 / 120
  angle 55
}

light_source { <-4, 6, -3> color rgb 0.7 }
light_source { <1.5, -3, 1> color rgb <0.9, 0.8, 0.6> }

// The sheet's backside coefficient follows POV-Ray's checker: 0.3 in the cells where it gives
// its first entry, 0.8 in the others.
#declare Sheet = pigment { rgb <0.3, 0.8, 0.35> }
plane {
  y, 0
  texture {
    checker
    texture { pigment { Sheet } finish { ambient 0.05 diffuse 0.4, 0.3 phong 0.4 phong_size 30 } }
    texture { pigment { Sheet } finish { ambient 0.05 diffuse 0.4, 0.8 phong 0.4 phong_size 30 } }
  }
}

sphere { <0.9, -1.4, 0.5>, 0.6 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }

#declare Ball = texture {
  pigment { rgb <0.85, 0.45, 0.2> }
  finish { ambient 0.05 diffuse 0.6, 0.5 brilliance 2 phong 0.5 phong_size 40 }
}
sphere { <-1.6, 0.8, -0.5>, 0.8 texture { Ball } }
sphere { <1.8, 0.6, -1.2>, 0.6 texture { Ball } }
