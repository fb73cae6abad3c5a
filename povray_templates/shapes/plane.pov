//! A plane: the points P with normal.P = offset (normal of unit length); {{modifiers}} as
//! for the sphere.
plane { {{normal}}, {{offset}} {{modifiers}} }
