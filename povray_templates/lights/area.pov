//! Light `area`: fully subdivided (POV-Ray's default adaptive level), so every sample counts
//! with POV-Ray's recursive weights, as natively.
light_source {
  {{position}}
  color rgb {{color}}
  area_light {{axis1}}, {{axis2}}, {{samples1}}, {{samples2}}{{jitter}}{{fade}}{{shadowless}}
}
