//! Pattern `dents`: {{pattern}} is POV-Ray's built-in dents (the pigment pattern) with its
//! turbulence, noise_generator, frequency, phase and wave.
{{pattern}}
