//! Pattern `radial`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
radial{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
