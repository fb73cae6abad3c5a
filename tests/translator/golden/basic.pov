// Exported by Specula <version> from SceneBuilder
// Render: povray +I<this file> +O<this file>.exr +FE +W64 +H48 -A -D
// Coordinates: Specula's right-handed frame with z mirrored (POV-Ray is left-handed).
#version 3.7;

global_settings {
  assumed_gamma 1.0
  ambient_light rgb <1, 1, 1>
  max_trace_level 5
  adc_bailout 0.00392156862745098
}

background { rgb <0.1, 0.2, 0.3> }

camera {
  perspective
  location <0, 1, -5>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  sky <0, 1, 0>
  angle 45
  look_at <0, 0, 0>
}

// Atmosphere
// (none)

// Lights
light_source {
  <5, 5, -5>
  color rgb <1, 1, 1>
  shadowless
}
light_source {
  <581.916497240816, 582.416497240816, -583.416497240816>
  color rgb <0.5, 0.5, 0.5>
  parallel
  point_at <581.3391469716264, 581.8391469716264, -582.8391469716264>
}

// Materials
#declare M_red = texture {
  pigment { rgb <0.8, 0.1, 0.1> }
  finish {
    ambient 0.1
    diffuse 0.6
    phong 0.5 phong_size 40
  }
}
#declare M_floor_tile = texture {
  pigment { rgb <0.5, 0.5, 0.5> }
  finish {
    ambient 0.1
    diffuse 0.6
    specular 0.4 roughness 0.025
  }
}

// Objects
sphere { <0, 0, 1>, 1 texture { M_red } }
plane { <0, 1, 0>, -1 texture { M_floor_tile } }
box { <-2, -1, 2>, <-1, 0, 3> texture { M_red } }
