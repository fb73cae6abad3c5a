//! Term `lambert`: kd * Il * C * max(N.L, 0) is POV-Ray diffuse with brilliance 1.
    diffuse {{kd}}
