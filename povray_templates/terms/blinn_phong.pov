//! Term `blinn_phong`: roughness = 1/ns (translator/conventions.h).
    specular {{ks}} roughness {{roughness}}
