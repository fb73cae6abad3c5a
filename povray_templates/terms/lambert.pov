//! Term `lambert`: kd * Il * C * max(N.L, 0)^brilliance is POV-Ray's diffuse. Each keyword
//! is written only where it is not POV-Ray's default: {{albedo}} is empty or "albedo ",
//! {{kd_back}} empty or ", kd_back", {{brilliance}} empty or " brilliance b", {{crand}} empty
//! or " crand c".
    diffuse {{albedo}}{{kd}}{{kd_back}}{{brilliance}}{{crand}}
