//! The body of a plain texture: {{pigment}} is the whole pigment block, {{normal}} the normal
//! block of a bump map (with its leading newline) or nothing, {{terms}} the finish lines of
//! the material's terms, first "ambient 0" and "diffuse 0" where no term sets them (POV-Ray's
//! defaults, 0.1 and 0.6, are not part of Specula's model).
{{pigment}}{{normal}}
finish {
  {{terms}}
}
