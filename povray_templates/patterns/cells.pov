//! Pattern `cells`: {{pattern}} is POV-Ray's built-in cells (the pigment pattern) with its
//! turbulence, frequency, phase and wave.
{{pattern}}
