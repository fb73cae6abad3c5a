//! Pattern `brick`: its two entries follow the keyword (the writer puts them there), then the
//! size as written (lengths, not converted to POV-Ray's axes), the mortar and {{turbulence}},
//! POV-Ray's turbulence with its settings, or nothing.
brick brick_size {{brick_size}} mortar {{mortar}}{{turbulence}}
