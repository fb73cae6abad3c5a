//! Pattern `ripples`: {{pattern}} is POV-Ray's built-in ripples (the pigment pattern) with its
//! turbulence, frequency, phase and wave.
{{pattern}}
