//! Perspective camera. POV-Ray applies the modifiers in a fixed order whatever their order
//! here (docs/povray-semantics.md 1.1): right/up lengths, angle, then look_at re-orients the frame.
camera {
  perspective
  location {{location}}
  right {{right}}
  up {{up}}
  sky {{sky}}
  angle {{angle}}
  look_at {{look_at}}
}
