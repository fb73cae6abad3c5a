//! Pattern `agate`: {{turbulence}} is POV-Ray's turbulence with its settings, written even
//! without an amount, since agate sums the turbulence itself.
agate agate_turb {{agate_turb}}{{turbulence}} noise_generator {{noise_generator}} frequency {{frequency}} phase {{phase}} {{wave}}
