//! Term `brilliant_diffuse` (external example plugin): POV-Ray's diffuse with brilliance.
    diffuse {{kd}} brilliance {{brilliance}}
