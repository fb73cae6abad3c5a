//! Term `phong`: phong_size is the Phong exponent itself (translator/conventions.h);
//! {{metallic}} is empty or the finish-level line "metallic m"; {{albedo}} empty or "albedo ".
    phong {{albedo}}{{ks}} phong_size {{phong_size}}{{metallic}}
