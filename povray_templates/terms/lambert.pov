//! Term `lambert`: kd * Il * C * max(N.L, 0)^brilliance is POV-Ray's diffuse; {{brilliance}}
//! is empty for brilliance 1 (POV-Ray's default) or " brilliance b".
    diffuse {{kd}}{{brilliance}}
