//! Pattern `spiral1`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
spiral1 {{arms}}{{turbulence}} noise_generator {{noise_generator}} frequency {{frequency}} phase {{phase}} {{wave}}
