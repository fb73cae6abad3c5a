//! A triangle mesh (translator/mesh_sdl.h writes {{body}}: its vectors and indices);
//! {{modifiers}} as for the sphere. Faces with per-vertex textures (Gouraud) keep them.
mesh2 { {{body}}
  {{modifiers}}
}
