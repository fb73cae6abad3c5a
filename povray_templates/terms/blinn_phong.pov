//! Term `blinn_phong`: roughness = 1/ns (translator/conventions.h); {{metallic}} is empty
//! or the finish-level line "metallic m".
    specular {{ks}} roughness {{roughness}}{{metallic}}
