//! Pattern `leopard`: {{turbulence}} is POV-Ray's turbulence with its settings, or nothing.
leopard{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
