//! Pattern `average`: its pigment_map, normal_map or texture_map of weighted entries follows.
average
