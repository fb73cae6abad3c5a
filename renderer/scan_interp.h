// SPDX-License-Identifier: Apache-2.0
// The classic screen-space interpolation, as the scanline rasterizer runs it. Along an edge from
// (y1, I1) to (y2, I2) the value at scan line y is
//     I = I1 (y - y2) / (y1 - y2) + I2 (y1 - y) / (y1 - y2),
// and one scan line further (y - 1, the classic method's y grows upwards) it changes by the constant
//     I' = I + (I2 - I1) / (y1 - y2);
// along a scan line between the span's ends (xa, Ia), (xb, Ib) each pixel adds
// (Ib - Ia) / (xb - xa) the same way. Intensities (Gouraud), normals (Phong, renormalised
// after) and positions use the same stepper. Screen space is not the surface: these values
// are not perspective-correct (docs/meshes.md measures the difference).
#pragma once

namespace specula {

/// I at y on the edge (y1, I1)-(y2, I2): the classic direct formula.
template <class T>
T edge_value(double y, double y1, const T& I1, double y2, const T& I2) {
    return I1 * ((y - y2) / (y1 - y2)) + I2 * ((y1 - y) / (y1 - y2));
}

/// An incremental value: starts at `value` and adds `step` at each next() (one scan line, or
/// one pixel along a span). n steps accumulate about n rounding errors of the value's size:
/// tests/renderer/scan_interp_test.cpp bounds it.
template <class T>
struct Stepper {
    T value;
    T step;
    void next() { value = value + step; }
};

/// The stepper along the edge from (ya, Ia) to (yb, Ib) in the direction of increasing y,
/// started at y0 (a scan line's centre): its value there is the direct one, its step the
/// classic (Ib - Ia) / (yb - ya) per unit of y.
template <class T>
Stepper<T> edge_stepper(double y0, double ya, const T& Ia, double yb, const T& Ib) {
    const T step = T((Ib - Ia) * (1.0 / (yb - ya)));
    return {T(Ia + step * (y0 - ya)), step};
}

}  // namespace specula
