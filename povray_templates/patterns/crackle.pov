//! Pattern `crackle`: {{pattern}} is POV-Ray's built-in crackle with its metric, form,
//! offset, solid, turbulence, noise_generator, frequency, phase and wave.
{{pattern}}
