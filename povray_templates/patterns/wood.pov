//! Pattern `wood`: {{pattern}} is POV-Ray's built-in wood with frequency, phase and wave when
//! there is no turbulence, else a function pattern evaluating the same expression with
//! Specula's noise (translator/procedural_sdl.h).
{{pattern}}
