//! A plane: the points P with normal.P = offset (normal of unit length).
plane { {{normal}}, {{offset}} texture { {{material}} } }
