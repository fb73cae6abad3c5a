//! Light `warn_spot`: Warn's cos^p cone is a spotlight with tightness p whose radius and
//! falloff are both the cut-off, so the smoothstep between them becomes a hard edge.
light_source {
  {{position}}
  color rgb {{color}}
  spotlight
  point_at {{point_at}}
  radius {{cutoff}}
  falloff {{cutoff}}
  tightness {{exponent}}{{fade}}{{shadowless}}
}
