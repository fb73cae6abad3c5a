//! Pattern `image`: {{format}} is the file type keyword, {{gamma}} how POV-Ray decodes it (the
//! texture's declared colour space), {{options}} map_type, interpolate and once
//! (docs/povray-semantics.md 9), {{surface}} the texture-surface transformation as a matrix,
//! or nothing.
image_map { {{format}} {{file}} gamma {{gamma}}{{options}} }{{surface}}
