//! An axis-aligned box between two corners; {{modifiers}} as for the sphere.
box { {{min}}, {{max}} {{modifiers}} }
