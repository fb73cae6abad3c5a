//! Pattern `planar`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
planar{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
