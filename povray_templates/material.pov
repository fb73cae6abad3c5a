//! One material: its texture (translator/texture_sdl.h) and, when it has an ior, its interior.
#declare {{id}} = {{texture}}{{interior}}
