//! Pattern `bumps`: {{pattern}} is POV-Ray's built-in bumps with its turbulence,
//! noise_generator, frequency, phase and wave; in a normal, POV-Ray's own perturbation.
{{pattern}}
