//! Term `mirror`: {{fresnel}} is empty or " fresnel on" (the exact dielectric formula,
//! with the material's interior ior).
    reflection { rgb {{kr}}{{fresnel}} }
