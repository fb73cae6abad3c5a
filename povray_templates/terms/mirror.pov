//! Term `mirror`: {{min}} is empty or "rgb <kr_min>, " (POV-Ray's minimum before its maximum),
//! {{fresnel}} empty or " fresnel on" (the exact dielectric formula, with the material's
//! interior ior), {{falloff}}, {{exponent}} and {{metallic}} empty at their defaults.
    reflection { {{min}}rgb {{kr}}{{fresnel}}{{falloff}}{{exponent}}{{metallic}} }
