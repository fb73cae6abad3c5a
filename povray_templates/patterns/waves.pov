//! Pattern `waves`: {{pattern}} is POV-Ray's built-in waves (the pigment pattern) with its
//! turbulence, frequency, phase and wave.
{{pattern}}
