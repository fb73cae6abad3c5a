//! Light `point`. {{shadowless}} is empty or " shadowless".
light_source {
  {{position}}
  color rgb {{color}}{{shadowless}}
}
