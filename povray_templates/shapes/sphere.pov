//! A sphere with its material.
sphere { {{center}}, {{radius}} texture { {{material}} } }
