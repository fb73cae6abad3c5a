//! One material: its colour as the pigment and its terms as one finish. ambient and diffuse
//! start at 0 because POV-Ray's defaults (0.1 and 0.6) are not part of Specula's model.
#declare {{id}} = texture {
  pigment { rgb {{color}} }
  finish {
    ambient 0
    diffuse 0{{terms}}
  }
}
