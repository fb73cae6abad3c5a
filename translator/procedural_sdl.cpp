// SPDX-License-Identifier: Apache-2.0
// Each function below mirrors one in materials/mapping/noise.cpp or materials/mapping/wave.h, operation for
// operation; POV-Ray's functions have no local variables, so a value used twice is passed on
// as a parameter of the next function.
#include "translator/procedural_sdl.h"

#include "translator/sdl.h"

namespace specula {
namespace {

constexpr const char* kFunctions =
    R"(// Specula's gradient noise and waves (materials/mapping/noise.h, materials/mapping/wave.h): its own
// arithmetic, not POV-Ray's noise, evaluated by POV-Ray's function VM in double.
#declare specula_mod289 = function(n) { n - 289*floor((n + 0.5)/289) }
#declare specula_perm = function(n) { specula_mod289((34*n + 1)*n) }
#declare specula_hash = function(i, j, k) {
  specula_perm(specula_perm(specula_perm(specula_mod289(i)) + specula_mod289(j)) + specula_mod289(k))
}
#declare specula_grad_e = function(k, e, x, y, z) {
  (1 - 2*(k - 2*e))*select(k - 7.5, x, y) + (1 - 2*(e - 2*floor(e*0.5)))*select(k - 3.5, y, z)
}
#declare specula_grad_k = function(k, x, y, z) { specula_grad_e(k, floor(k*0.5), x, y, z) }
#declare specula_grad = function(h, x, y, z) {
  specula_grad_k(h - 12*floor((h + 0.5)/12), x, y, z)
}
#declare specula_fade = function(a) { a*a*a*(a*(a*6 - 15) + 10) }
#declare specula_lerp = function(a, b, s) { a + s*(b - a) }
#declare specula_noise_c = function(i, j, k, x, y, z, fx, fy, fz) {
  specula_lerp(
    specula_lerp(
      specula_lerp(specula_grad(specula_hash(i, j, k), x, y, z),
                   specula_grad(specula_hash(i + 1, j, k), x - 1, y, z), fx),
      specula_lerp(specula_grad(specula_hash(i, j + 1, k), x, y - 1, z),
                   specula_grad(specula_hash(i + 1, j + 1, k), x - 1, y - 1, z), fx), fy),
    specula_lerp(
      specula_lerp(specula_grad(specula_hash(i, j, k + 1), x, y, z - 1),
                   specula_grad(specula_hash(i + 1, j, k + 1), x - 1, y, z - 1), fx),
      specula_lerp(specula_grad(specula_hash(i, j + 1, k + 1), x, y - 1, z - 1),
                   specula_grad(specula_hash(i + 1, j + 1, k + 1), x - 1, y - 1, z - 1), fx), fy),
    fz)
}
#declare specula_noise_f = function(i, j, k, x, y, z) {
  specula_noise_c(i, j, k, x, y, z, specula_fade(x), specula_fade(y), specula_fade(z))
}
#declare specula_noise = function(x, y, z) {
  NOISE_SCALE*specula_noise_f(floor(x), floor(y), floor(z), x - floor(x), y - floor(y), z - floor(z))
}
#declare specula_wrap = function(a) { select(a, a - floor(a), a) }
#declare specula_freq = function(a, f, p) { specula_wrap(mod(a*f + p, FREQUENCY_MODULUS)) }
#declare specula_cycloidal = function(a) {
  select(a, -sin(2*pi*(-a - floor(-a))), sin(2*pi*(a - floor(a))))
}
#declare specula_triangle_o = function(o) { select(o - 0.5, 2*o, 2*(1 - o)) }
#declare specula_triangle = function(a) { specula_triangle_o(a - floor(a)) }
#declare specula_cubic = function(a) { a*a*(3 - 2*a) }
#declare specula_length2 = function(a, b) { sqrt(a*a + b*b) }
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at))
        s.replace(at, from.size(), to);
    return s;
}

// "x*l" with l the octave's frequency factor, or the offset noise's "x*l + o".
std::string scaled(const char* axis, double l, double offset = 0) {
    std::string s = std::string(axis) + "*" + sdl_number(l);
    return offset == 0 ? s : s + " + " + sdl_number(offset);
}

}  // namespace

const std::string& pov_procedural_functions() {
    static const std::string text =
        replaced(replaced(kFunctions, "NOISE_SCALE", sdl_number(kNoiseScale)), "FREQUENCY_MODULUS",
                 sdl_number(kFrequencyModulus));
    return text;
}

void require_procedural_functions(const PovContext& ctx) {
    require_declaration(ctx, "specula_noise", pov_procedural_functions());
}

std::string pov_noise(const std::string& x, const std::string& y, const std::string& z) {
    return "specula_noise(" + x + ", " + y + ", " + z + ")";
}

std::string pov_turbulence(const Turbulence& t) {
    std::string sum;
    double o = 1, l = 1;
    for (int i = 0; i < t.octaves; ++i) {
        sum += (i ? " + " : "") + sdl_number(o) + "*abs(" +
               pov_noise(scaled("x", l), scaled("y", l), scaled("z", l)) + ")";
        o *= t.omega;
        l *= t.lambda;
    }
    return sum;
}

std::array<std::string, 3> pov_vector_turbulence(const Turbulence& t) {
    std::array<std::string, 3> sum;
    const double* offsets[3] = {nullptr, kOffsetY, kOffsetZ};
    double o = 1, l = 1;
    for (int i = 0; i < t.octaves; ++i) {
        for (int c = 0; c < 3; ++c) {
            const double* off = offsets[c];
            const std::string n =
                pov_noise(scaled("x", l, off ? off[0] : 0), scaled("y", l, off ? off[1] : 0),
                          scaled("z", l, off ? off[2] : 0));
            sum[c] += (i ? " + " : "") + sdl_number(o) + "*" + n;
        }
        o *= t.omega;
        l *= t.lambda;
    }
    return sum;
}

std::string pov_wave(const std::string& v, const Wave& w) {
    const std::string f = w.frequency == 0 ? v
                                           : "specula_freq(" + v + ", " + sdl_number(w.frequency) +
                                                 ", " + sdl_number(w.phase) + ")";
    switch (w.shape) {
        case Wave::Shape::Ramp:
            return f;
        case Wave::Shape::Triangle:
            return "specula_triangle(" + f + ")";
        case Wave::Shape::Sine:
            return "0.5*(1 + specula_cycloidal(" + f + "))";
        case Wave::Shape::Scallop:
            return "abs(specula_cycloidal(0.5*(" + f + ")))";
        case Wave::Shape::Cubic:
            return "specula_cubic(" + f + ")";
        case Wave::Shape::Poly:
            return "pow(max(0, " + f + "), " + sdl_number(w.exponent) + ")";
    }
    return f;
}

std::string pov_function_pattern(const std::string& value) {
    return "function { max(0, min(1, " + value + ")) }";
}

std::string pov_turbulence_modifiers(const ParamSet& p, bool always) {
    const PatternTurbulence t = PatternTurbulence::from(p);
    if (!t.any() && !always) return "";
    return " turbulence " + sdl_vector(t.amount) + " octaves " + std::to_string(t.pov.octaves) +
           " omega " + sdl_number(t.pov.omega) + " lambda " + sdl_number(t.pov.lambda);
}

void pov_builtin_pattern_args(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    for (const ParamSpec& s : Turbulence::params())
        a.erase(s.name);
    a["turbulence"] = pov_turbulence_modifiers(p);
    if (p.has("wave")) {  // {{wave}} is the wave's keyword, the poly wave's with its exponent
        a.erase("exponent");
        a["wave"] = pov_wave_modifier(Wave(p));
    }
}

namespace {

// What the procedural templates take: the whole pattern block; the parameters are spent here.
void set_pattern(TemplateArgs& a, const std::string& pattern) {
    for (const ParamSpec& s : Turbulence::params())
        a.erase(s.name);
    for (const ParamSpec& s : noise_choice_params())
        a.erase(s.name);
    for (const ParamSpec& s : wave_params())
        a.erase(s.name);
    a["pattern"] = pattern;
}

// A built-in pattern with its own modifiers, turbulence, noise generator (when it reads
// noise), frequency, phase and wave keywords.
std::string builtin(const std::string& name, const ParamSet& p, bool reads_noise,
                    const std::string& modifiers = "") {
    // The frequency and phase as given: POV-Ray rounds them to single precision as Wave does.
    return name + modifiers + pov_turbulence_modifiers(p) +
           (reads_noise ? " noise_generator " + sdl_number(p.number("noise_generator")) : "") +
           " frequency " + sdl_number(p.number("frequency")) + " phase " +
           sdl_number(p.number("phase")) + " " + pov_wave_modifier(Wave(p));
}

bool povray_noise(const ParamSet& p) {
    return p.str("noise") == "povray";
}

// Point + amount * D per component: Specula's vector turbulence at (x, y, z).
std::array<std::string, 3> displaced(const ParamSet& p) {
    const PatternTurbulence t = PatternTurbulence::from(p);
    std::array<std::string, 3> xyz = {"x", "y", "z"};
    if (!t.any()) return xyz;
    const std::array<std::string, 3> d = pov_vector_turbulence(t.specula);
    for (int c = 0; c < 3; ++c)
        if (t.amount[c] != 0)
            xyz[std::size_t(c)] += " + " + sdl_number(t.amount[c]) + "*(" + d[std::size_t(c)] + ")";
    return xyz;
}

// "e*f", with e in parentheses unless it is a bare axis.
std::string times(const std::string& e, const std::string& f) {
    return (e.size() == 1 ? e : "(" + e + ")") + "*" + f;
}

}  // namespace

void pov_builtin_pattern_block(const std::string& name, const std::string& modifiers,
                               const ParamSet& p, bool reads_noise, TemplateArgs& a) {
    set_pattern(a, builtin(name, p, reads_noise, modifiers));
}

void pov_noise_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    if (povray_noise(p)) return set_pattern(a, builtin("bozo", p, true));
    require_procedural_functions(ctx);
    const std::array<std::string, 3> q = displaced(p);
    const std::string n = pov_noise(q[0], q[1], q[2]);
    set_pattern(a, pov_function_pattern(pov_wave("0.5*" + n + " + 0.5", Wave(p))));
}

void pov_marble_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    const double t = p.vec("turbulence").x;
    if (t == 0 || povray_noise(p)) return set_pattern(a, builtin("marble", p, t != 0));
    require_procedural_functions(ctx);
    const std::string v = "x + " + sdl_number(t) + "*(" + pov_turbulence(Turbulence::from(p)) + ")";
    set_pattern(a, pov_function_pattern(pov_wave(v, Wave(p))));
}

void pov_wood_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    const PatternTurbulence t = PatternTurbulence::from(p);
    if (!t.any() || povray_noise(p)) return set_pattern(a, builtin("wood", p, false));
    require_procedural_functions(ctx);
    const std::array<std::string, 3> d = pov_vector_turbulence(t.specula);
    const std::string ra =
        "specula_cycloidal((x + (" + d[0] + "))*" + sdl_number(t.amount.x) + ") + x";
    const std::string rb =
        "specula_cycloidal((y + (" + d[1] + "))*" + sdl_number(t.amount.y) + ") + y";
    set_pattern(a,
                pov_function_pattern(pov_wave("specula_length2(" + ra + ", " + rb + ")", Wave(p))));
}

void pov_granite_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    if (povray_noise(p)) return set_pattern(a, builtin("granite", p, true));
    require_procedural_functions(ctx);
    const std::array<std::string, 3> q = displaced(p);
    std::string sum;
    double weight = 1, freq = 4;
    for (int i = 0; i < kGraniteOctaves; ++i) {
        const std::string f = sdl_number(freq);
        sum += (i ? " + " : "") + std::string("min(abs(") +
               pov_noise(times(q[0], f), times(q[1], f), times(q[2], f)) + "), 0.5)*" +
               sdl_number(weight);
        weight *= 0.5;
        freq *= 2;
    }
    set_pattern(a, pov_function_pattern(pov_wave(sum, Wave(p))));
}

}  // namespace specula
