//! A sphere; {{modifiers}} holds its texture (and interior).
sphere { {{center}}, {{radius}} {{modifiers}} }
