//! Light `point`. {{fade}} is empty or the fade keywords; {{shadowless}} empty or " shadowless".
light_source {
  {{position}}
  color rgb {{color}}{{fade}}{{shadowless}}
}
