// Written by hand: textures modified in place. A pigment, normal or finish block after a
// texture identifier modifies that texture's own (a pattern keyword retypes it, keeping its
// transformations, turbulence, wave and map); a transformation moves what the texture holds
// when it is read, not a pigment or normal block read after it; a float after a normal
// identifier is its amount.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.8, -6.5> look_at <0, 0.7, 0> angle 50 right x*image_width/image_height }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.2, 0.3> }

#declare T_Base = texture {
  pigment { gradient x color_map { [0 rgb <0.85, 0.35, 0.1>] [1 rgb <0.1, 0.3, 0.8>] } scale 0.6 }
  normal { bumps 0.6 scale 0.15 }
  finish { diffuse 0.75 phong 0.4 phong_size 30 }
}
#declare P_Wood = pigment {
  wood turbulence 0.08 color_map { [0 rgb <0.9, 0.7, 0.4>] [1 rgb <0.45, 0.25, 0.1>] } scale 0.25
}
#declare N_Dents = normal { dents 0.3 scale 0.2 }

// The floor: T_Base turned, then its pigment stretched along x after the turn (the stretch
// and the turn do not commute), moved, and its bumps made shallower.
plane { y, 0
  texture { T_Base rotate y*35 pigment { scale <2.5, 1, 1> } translate x*0.3 normal { bump_size 0.25 } }
}
// A ball whose texture's gradient is retyped to bozo (its colour map and scale stay) and whose
// bumps become dents; the object's stretch and tilt move the texture, read before them.
sphere { <-1.5, 0.9, 0>, 0.9
  texture { T_Base }
  scale <1, 0.8, 1> rotate z*20
  pigment { bozo }
  normal { dents 0.5 }
}
// wood's triangle wave stays when the pigment is retyped to bozo; the normal identifier's
// amount given after it; a normal created after the object's scale is not scaled by it.
sphere { <0.2, 0.55, -1.5>, 0.55
  pigment { P_Wood bozo }
  scale 1.2
  normal { N_Dents 0.9 }
  finish { phong 0.5 }
}
// A colour makes T_Base's pigment solid; its normal and finish stay.
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6>
  texture { T_Base pigment { rgb <0.3, 0.65, 0.35> } }
  rotate y*-30 translate <1.5, 0, 0.4>
}
