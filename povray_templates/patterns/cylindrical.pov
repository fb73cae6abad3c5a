//! Pattern `cylindrical`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
cylindrical{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
