//! Term `phong`: phong_size is the Phong exponent itself (translator/conventions.h).
    phong {{ks}} phong_size {{phong_size}}
