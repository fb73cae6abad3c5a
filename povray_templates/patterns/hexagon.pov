//! Pattern `hexagon`: its three entries follow the keyword (the writer puts them there), then
//! {{turbulence}}, POV-Ray's turbulence with its settings, or nothing.
hexagon{{turbulence}}
