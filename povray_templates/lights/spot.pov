//! Light `spot`: POV-Ray's spotlight with the same radius, falloff and tightness.
light_source {
  {{position}}
  color rgb {{color}}
  spotlight
  point_at {{point_at}}
  radius {{radius}}
  falloff {{falloff}}
  tightness {{tightness}}{{fade}}{{shadowless}}
}
