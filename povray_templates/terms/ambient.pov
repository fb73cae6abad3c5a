//! Term `ambient`: ka * Ia * C; POV-Ray multiplies by ambient_light the same way.
    ambient {{ka}}
