//! Term `ambient`: ka * Ia * C; POV-Ray multiplies by ambient_light the same way. {{ka}} is
//! one number for a grey ka, "rgb <r, g, b>" otherwise.
    ambient {{ka}}
