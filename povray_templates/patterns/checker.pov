//! Pattern `checker`: its two entries follow (colours, pigments or textures).
checker
