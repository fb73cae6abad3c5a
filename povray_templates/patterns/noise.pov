//! Pattern `noise`: {{pattern}} is a function pattern evaluating Specula's own noise
//! (translator/procedural_sdl.h), whose functions the scene declares once. Not POV-Ray's bozo.
{{pattern}}
