// finish_irid_turbulence, written by hand in POV-Ray's own terms (not Specula's export): the
// same spheres, lights and camera in POV-Ray's left-handed axes (z mirrored: a rotation's x and
// y angles change sign), with POV-Ray's defaults where the scene leaves them (ambient_light 1,
// a black background).
#version 3.7;
global_settings {
  assumed_gamma 1.0
  irid_wavelength rgb <0.25, 0.18, 0.14>
  noise_generator 3
}

camera {
  location <0, 1.6, -7>
  look_at <0, 0.8, 0>
  right x * 160 / 120
  angle 55
}

light_source { <3, 5, -6> color rgb 1 }
light_source { <-6, 2, -2> color rgb 0.5 }

// The film's turbulence reads the world-space point, so it does not turn with the sphere.
sphere {
  0, 1
  pigment { rgb <0.6, 0.6, 0.65> }
  finish {
    ambient 0.1 diffuse 0.6 phong 0.6 phong_size 30
    irid { 0.5 thickness 0.4 turbulence 0.7 }
  }
  scale <0.9, 0.7, 0.8>
  rotate <-20, -35, -15>
  translate <-1.3, 0.8, 0>
}
// Glass: the film tints the light the sphere reflects inside it too.
sphere {
  <1.3, 0.8, -0.3>, 0.8
  pigment { rgbf <0.95, 0.95, 1, 0.9> }
  finish {
    ambient 0 diffuse 0.1 phong 0.7 phong_size 80 reflection 0.1
    irid { 0.6 thickness 0.3 turbulence 0.4 }
  }
  interior { ior 1.5 }
}
plane {
  y, 0
  pigment { checker rgb 0.9 rgb <0.35, 0.35, 0.4> }
  finish { ambient 0.1 diffuse 0.7 }
}
