//! One material: its colour as the pigment, its terms as one finish (a term's lines after
//! "//@ pigment" go into the pigment instead), and its ior as the interior. ambient and
//! diffuse start at 0 because POV-Ray's defaults (0.1 and 0.6) are not part of Specula's model.
#declare {{id}} = texture {
  pigment { rgb {{color}}{{pigment}} }
  finish {
    ambient 0
    diffuse 0{{terms}}
  }
}{{interior}}
