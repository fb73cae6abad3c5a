//! Term `blinn_phong`: roughness = 1/ns (translator/conventions.h); {{metallic}} is empty
//! or the finish-level line "metallic m"; {{albedo}} empty or "albedo ".
    specular {{albedo}}{{ks}} roughness {{roughness}}{{metallic}}
