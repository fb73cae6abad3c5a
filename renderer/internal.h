// SPDX-License-Identifier: Apache-2.0
// What the renderer's rooms share among themselves and export to no program: hidden symbols,
// so that the calls between them are direct and may be inlined, as within one file (a
// default-visibility function of a shared library may be interposed, and is called through
// the PLT and never inlined).
#pragma once

#define SPECULA_RENDERER_INTERNAL [[gnu::visibility("hidden")]]
