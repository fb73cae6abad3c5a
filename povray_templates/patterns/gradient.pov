//! Pattern `gradient`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
gradient {{direction}}{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
