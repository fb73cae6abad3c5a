// SPDX-License-Identifier: Apache-2.0
// The solids a ray is inside, for the relative index of refraction at each surface it meets
// and for fog, which acts only outside every solid; and the spectral band of a ray split by
// dispersion, which travels with it the same way.
#pragma once

namespace specula {

/// The solids a ray is inside, innermost last, with their indices of refraction. At most kMax
/// deep: a ray entering a seventeenth solid keeps the sixteen it is in.
struct Interior {
    static constexpr int kMax = 16;
    int objects[kMax];
    float iors[kMax];
    int count = 0;
    /// The centre of the band a dispersing surface split this ray into, in nm; 0 for white
    /// light. Every ray it spawns, reflected or refracted, copies it (POV-Ray's monochromatic
    /// ray), and refracts by that band's index at later dispersing surfaces without splitting
    /// again (renderer/dispersion.h).
    float wavelength = 0.0f;

    float here() const { return count ? iors[count - 1] : 1.0f; }
    bool contains(int obj) const {
        for (int i = 0; i < count; ++i)
            if (objects[i] == obj) return true;
        return false;
    }
    // The index beyond the surface of `obj`: its own when entering, else the next one out.
    float beyond(int obj, float ior, bool entering) const {
        if (entering) return ior;
        for (int i = count - 1; i >= 0; --i)
            if (objects[i] != obj) return iors[i];
        return 1.0f;
    }
    Interior crossed(int obj, float ior, bool entering) const {
        Interior n = *this;
        if (entering) {
            if (n.count < kMax) {
                n.objects[n.count] = obj;
                n.iors[n.count++] = ior;
            }
        } else {
            int w = 0;
            for (int i = 0; i < n.count; ++i)
                if (n.objects[i] != obj) {
                    n.objects[w] = n.objects[i];
                    n.iors[w++] = n.iors[i];
                }
            n.count = w;
        }
        return n;
    }
};

/// Threshold on |eta - 1| under which a surface does not bend the ray (POV-Ray's EPSILON).
inline constexpr float kSameIor = 1e-10f;

}  // namespace specula
