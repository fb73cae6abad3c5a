//! Pattern `gradient`: {{wave}} is the POV-Ray wave keyword (materials/mapping/wave.h).
gradient {{direction}} frequency {{frequency}} phase {{phase}} {{wave}}
