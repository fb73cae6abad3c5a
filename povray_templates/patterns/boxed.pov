//! Pattern `boxed`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
boxed{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
