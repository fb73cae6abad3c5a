//! Pattern `spherical`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
spherical{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
