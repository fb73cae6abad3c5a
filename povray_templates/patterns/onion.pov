//! Pattern `onion`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
onion{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
