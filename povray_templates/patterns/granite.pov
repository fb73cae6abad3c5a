//! Pattern `granite`: {{pattern}} is a function pattern evaluating POV-Ray's granite sum with
//! Specula's own noise (translator/procedural_sdl.h). Not POV-Ray's own granite.
{{pattern}}
