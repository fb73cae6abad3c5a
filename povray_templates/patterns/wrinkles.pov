//! Pattern `wrinkles`: {{pattern}} is POV-Ray's built-in wrinkles (the pigment pattern) with its
//! turbulence, noise_generator, frequency, phase and wave.
{{pattern}}
