//! Pattern `image`: {{format}} is the file type keyword, {{gamma}} how POV-Ray decodes it (the
//! texture's declared colour space), {{options}} map_type, interpolate and once (POVRAY.md 9).
image_map { {{format}} {{file}} gamma {{gamma}}{{options}} }
