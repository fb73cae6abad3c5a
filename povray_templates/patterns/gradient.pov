//! Pattern `gradient`: {{wave}} is the POV-Ray wave keyword (materials/mapping/wave.h),
//! {{turbulence}} POV-Ray's turbulence with its settings, or nothing.
gradient {{direction}}{{turbulence}} frequency {{frequency}} phase {{phase}} {{wave}}
