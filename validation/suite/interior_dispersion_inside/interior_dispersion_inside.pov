// interior_dispersion_inside, written by hand in POV-Ray's own terms (not Specula's export):
// the camera inside the inner glass box, itself inside the outer one; the same boxes, planes,
// light and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's defaults where
// the scene leaves them (ambient_light 1, a black background, dispersion 1 on the outer box).
// The outer box comes first: POV-Ray lists the solids around the camera in the scene's order,
// innermost last.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <-0.3, 1, -3>
  look_at <-0.6, 0.9, 0>
  right x * 160 / 120
  angle 55
}

light_source { <2, 6, -5> color rgb 1 }

#declare Glass = texture {
  pigment { rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.7 phong_size 120 }
}

box {
  <-2.5, 0.3, -4>, <2.5, 2.5, -1>
  texture { Glass }
  interior { ior 1.2 dispersion_samples 9 }
}
box {
  <-0.6, 0.5, -3.6>, <0.6, 1.5, -2.2>
  texture { Glass }
  interior { ior 1.5 dispersion 1.2 dispersion_samples 3 }
}

// A black and white checker wall beyond the glass, its squares a quarter unit wide.
plane {
  z, 2.55
  pigment { checker rgb 1, rgb 0.02 scale 0.25 }
  finish { ambient 0.6 diffuse 0.4 }
}

plane {
  y, 0
  pigment { checker rgb 0.9, rgb <0.3, 0.3, 0.35> }
  finish { ambient 0.2 diffuse 0.6 }
}
