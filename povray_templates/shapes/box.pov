//! An axis-aligned box between two corners.
box { {{min}}, {{max}} texture { {{material}} } }
