//! The scaffold of every exported scene. {{header}} is a comment block; the rest are sections
//! that the translator fills from the other templates. {{declarations}} is what the plugins
//! need declared once per scene (translator/declarations.h): empty, or ending in a blank line.
//! {{environment}} is the environment map's sky_sphere (translator/environment_sdl.h), or empty.
//! {{settings}} is the global settings that differ from POV-Ray's defaults beyond those four
//! (irid_wavelength, noise_generator), each on a line of its own after a newline, or empty.
{{header}}
#version 3.7;

global_settings {
  assumed_gamma 1.0
  ambient_light rgb {{ambient_light}}
  max_trace_level {{max_trace_level}}
  adc_bailout {{adc_bailout}}{{settings}}
}

background { rgb {{background}} }
{{environment}}
{{camera}}

{{declarations}}// Atmosphere
{{atmosphere}}

// Lights
{{lights}}

// Materials
{{materials}}

// Objects
{{objects}}
