// finish_albedo, written by hand in POV-Ray's own terms (not Specula's export): the same
// spheres, floor, light and camera in POV-Ray's left-handed axes (z mirrored), with POV-Ray's
// defaults where the scene leaves them (ambient_light 1, a black background). Each albedo
// keyword is POV-Ray's: the parser rescales the coefficient after the finish is read.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.6, -7>
  look_at <0, 0.7, 0>
  right x * 160 / 120
  angle 55
}

light_source { <3, 5, -5> color rgb 1 }

#declare Clay = pigment { rgb <0.85, 0.45, 0.2> }

sphere { <-2.4, 1, 0>, 0.7 pigment { Clay }
  finish { ambient 0.05 diffuse albedo 0.5 brilliance 2 } }
sphere { <-0.8, 1, 0>, 0.7 pigment { Clay } finish { ambient 0.05 diffuse albedo 0.6 } }
sphere { <0.8, 1, 0>, 0.7 pigment { Clay }
  finish { ambient 0.05 diffuse 0.5 phong albedo 0.3 phong_size 20 } }
sphere { <2.4, 1, 0>, 0.7 pigment { Clay }
  finish { ambient 0.05 diffuse 0.5 specular albedo 0.2 roughness 0.05 } }

plane { y, 0.3 pigment { rgb 0.6 } finish { ambient 0.05 diffuse albedo 0.7 brilliance 1.5 } }
