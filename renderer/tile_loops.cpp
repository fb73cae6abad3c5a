// SPDX-License-Identifier: Apache-2.0
// The render's tile loops (renderer/tile_loops.h): fixed and adaptive sampling.
#include "renderer/tile_loops.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "renderer/adaptive.h"
#include "renderer/flush_denormals.h"
#include "renderer/pixel_buffer.h"
#include "renderer/sampler.h"
#include "renderer/tiles.h"

namespace specula {

TileWorker::TileWorker(const TileContext& ctx)
    : m_ctx(ctx),
      m_seed(render_seed_mix(ctx.opts.seed)),
      m_tracer(ctx.prep.compiled, ctx.prep.geo, ctx.plan, ctx.prep.frame, ctx.prep.tol, m_count) {}

TileWorker::~TileWorker() {
    m_ctx.totals.camera += m_count.camera;
    m_ctx.totals.secondary += m_count.secondary;
    m_ctx.totals.shadow += m_count.shadow;
    m_ctx.totals.cut += m_count.cut;
    m_ctx.totals.skipped += m_count.skipped;
    m_ctx.totals.blocked += m_count.blocked;
}

template <class Pixel>
const glm::vec3* TileWorker::trace_pixels(int k, int count, Pixel pixel, glm::vec3* out,
                                          bool centre) {
    m_tracer.set_sample(k, centre ? 1 : m_ctx.light_base);
    const CameraFrame& cam = m_ctx.prep.cam;
    const glm::vec3 origin(cam.origin);
    const int width = m_ctx.prep.local.width, height = m_ctx.prep.local.height;
    m_rays.resize(count);
    m_rds.clear();
    for (int j = 0; j < count; ++j) {
        int x = 0, y = 0;
        const std::uint32_t index = pixel(j, x, y);
        const glm::vec2 s =
            centre ? glm::vec2(0.5f) : sample_position(k, m_ctx.position_count, index, m_seed);
        // The ray is built in double, as POV-Ray does, then handed over.
        const glm::dvec3 dd = camera_ray(cam, x + s.x, y + s.y, width, height);
        m_rays.set(j, origin, glm::vec3(glm::normalize(dd)), m_ctx.prep.tol.hit,
                   std::numeric_limits<float>::infinity());
        if (m_ctx.plan.derivatives)
            m_rds.push_back(camera_differential(glm::vec3(dd), glm::vec3(cam.right),
                                                glm::vec3(cam.up), width, height));
    }
    m_count.camera += std::uint64_t(count);
    if (!out) {
        m_colour.resize(std::size_t(count));
        out = m_colour.data();
    }
    m_tracer.trace_camera(m_rays, m_rds, m_ctx.at_camera, out);
    return out;
}

const glm::vec3* TileWorker::trace(int k, const TilePixels& t, glm::vec3* out) {
    const int across = t.x1 - t.x0;
    const std::uint32_t width = std::uint32_t(m_ctx.prep.local.width);
    // Row by row, stepping the coordinates: no division per pixel.
    int x = t.x0, y = t.y0;
    return trace_pixels(
        k, across * (t.y1 - t.y0),
        [&](int, int& px, int& py) {
            px = x;
            py = y;
            const std::uint32_t index = std::uint32_t(y) * width + std::uint32_t(x);
            if (++x == t.x1) {
                x = t.x0;
                ++y;
            }
            return index;
        },
        out);
}

const glm::vec3* TileWorker::trace(int k, const std::uint32_t* pixels, int count, bool centre) {
    const std::uint32_t width = std::uint32_t(m_ctx.prep.local.width);
    return trace_pixels(
        k, count,
        [&](int j, int& x, int& y) {
            x = int(pixels[j] % width);
            y = int(pixels[j] / width);
            return pixels[j];
        },
        nullptr, centre);
}

namespace {

// The image indices of a tile's pixels, row by row.
void tile_indices(const TilePixels& t, int width, std::vector<std::uint32_t>& out) {
    out.clear();
    for (int y = t.y0; y < t.y1; ++y)
        for (int x = t.x0; x < t.x1; ++x)
            out.push_back(std::uint32_t(y) * std::uint32_t(width) + std::uint32_t(x));
}

struct Grid {
    int width, height, tiles_x, tiles_y;
    explicit Grid(const Scene& s)
        : width(s.width),
          height(s.height),
          tiles_x(tiles_across(s.width)),
          tiles_y(tiles_across(s.height)) {}
    int tiles() const { return tiles_x * tiles_y; }
};

// Runs tile(worker, tile) over every tile, in parallel, or over squares of `across` x
// `across` tiles as one; progress reports the tiles counted in `done` (over all passes) out of
// `total`.
template <class F>
void each_tile(const TileContext& ctx, const Grid& g, std::atomic<int>& done, int total, F tile,
               int across = 1) {
    const int size = across * kTile;
    const int nx = (g.width + size - 1) / size, ny = (g.height + size - 1) / size;
    for_tiles(nx, ny, ctx.opts.threads, [&](const TileBlock& r) {
        // Flush denormals: pow() of tiny bases would otherwise crawl, and Embree asks for it.
        const FlushDenormals ftz;
        TileWorker worker(ctx);
        for (int ty = r.row_begin; ty < r.row_end; ++ty)
            for (int tx = r.col_begin; tx < r.col_end; ++tx) {
                const TilePixels t{tx * size, std::min(g.width, (tx + 1) * size), ty * size,
                                   std::min(g.height, (ty + 1) * size)};
                tile(worker, t);
                const int d = done += tiles_across(t.x1 - t.x0) * tiles_across(t.y1 - t.y0);
                if (ctx.opts.progress) ctx.opts.progress(d, total);
            }
    });
}

}  // namespace

void render_fixed(const TileContext& ctx, Image& img) {
    const Grid g(ctx.prep.local);
    const int spp = ctx.opts.spp;
    std::atomic<int> done{0};
    each_tile(ctx, g, done, g.tiles(), [&](TileWorker& w, const TilePixels& t) {
        const std::size_t n = std::size_t((t.x1 - t.x0) * (t.y1 - t.y0));
        glm::vec3* sum = w.sums(n);
        // One batch per sample: the tile's camera rays, row by row, summed in sample order;
        // the first lands in the sum itself.
        for (int k = 0; k < spp; ++k) {
            const glm::vec3* c = w.trace(k, t, k ? nullptr : sum);
            if (k)
                for (std::size_t i = 0; i < n; ++i)
                    sum[i] += c[i];
        }
        std::size_t i = 0;
        for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x)
                img.set(x, y, sum[i++] / float(spp));
    });
}

namespace {

// The largest squared error of the nets of pixel (x, y)'s 3 x 3 neighbourhood: the rank of a
// pixel in the round after its first net.
float neighbourhood_error(const PixelBuffer<PixelMoments>& m, const PixelBuffer<char>& centred,
                          int width, int height, int x, int y) {
    float e = 0.0f;
    for (int v = std::max(0, y - 1); v <= std::min(height - 1, y + 1); ++v)
        for (int u = std::max(0, x - 1); u <= std::min(width - 1, x + 1); ++u) {
            const std::size_t q = std::size_t(v) * std::size_t(width) + std::size_t(u);
            if (!centred[q]) e = std::max(e, m[q].squared_error());
        }
    return e;
}

}  // namespace

void render_adaptive(const TileContext& ctx, Image& img, RenderStats* stats) {
    const Grid g(ctx.prep.local);
    const int max_spp = ctx.opts.max_spp, threads = ctx.opts.threads;
    const int first = adaptive_first_pass(ctx.opts);
    const bool centres = adaptive_centre_pass(ctx.opts);
    const double target2 = ctx.opts.error_target * ctx.opts.error_target;
    const std::size_t pixels = std::size_t(g.width) * std::size_t(g.height);
    const auto index = [&](int x, int y) {
        return std::size_t(y) * std::size_t(g.width) + std::size_t(x);
    };
    // The passes between the rounds go row by row on every worker: each pixel's own state,
    // from what the round before left, so their order does not matter.
    const auto each_pixel = [&](auto&& pixel) {
        for_rows(g.height, threads, [&](int y) {
            for (int x = 0; x < g.width; ++x)
                pixel(x, y, index(x, y));
        });
    };
    const auto array = [&](const auto& value) {
        return PixelBuffer<std::decay_t<decltype(value)>>(g.width, g.height, threads, value);
    };
    PixelBuffer<PixelMoments> moments = array(PixelMoments{});
    PixelBuffer<float> rank = array(0.0f);
    // centred: known by its centre alone; fresh: took its first net in the last round (all
    // pixels, when the first round is a net).
    PixelBuffer<char> refine = array(char(0)), centred = array(char(centres)),
                      fresh = array(char(!centres));
    // Progress is counted in passes over the tiles; the number of rounds is not known ahead,
    // so the total grows as they come.
    std::atomic<int> done{0};
    int total = g.tiles();
    // The image holds each pixel's sum of samples until the last pass divides it by their
    // count. Each pass writes only its own tiles' pixels and reads others only between
    // passes, so the image does not depend on the order tiles run in.
    const auto sum = [&](std::size_t p) { return &img.rgb[3 * p]; };
    each_pixel([&](int, int, std::size_t p) { std::fill_n(sum(p), 3, 0.0f); });
    const auto add = [&](TileWorker& w, int k, const std::uint32_t* px, int n, bool centre) {
        const glm::vec3* c = w.trace(k, px, n, centre);
        for (int j = 0; j < n; ++j) {
            float* s = sum(px[j]);
            s[0] += c[j].r;
            s[1] += c[j].g;
            s[2] += c[j].b;
            moments[px[j]].add(c[j]);
        }
    };
    each_tile(ctx, g, done, total, [&](TileWorker& w, const TilePixels& t) {
        std::vector<std::uint32_t> px;
        tile_indices(t, g.width, px);
        if (centres) {
            add(w, 0, px.data(), int(px.size()), true);
            return;
        }
        for (int k = 0; k < first; ++k)
            add(w, k, px.data(), int(px.size()), false);
    });
    if (centres) {
        // A pixel's centre is its (clamped) mean; its estimate is written beside it, which
        // its neighbours do not read.
        const auto centre = [&](int x, int y) { return moments[index(x, y)].mean; };
        each_pixel([&](int x, int y, std::size_t p) {
            moments[p].prior = centre_error(centre, g.width, g.height, x, y);
            rank[p] = moments[p].prior;
        });
    }
    const auto rank_nets = [&] {
        each_pixel([&](int x, int y, std::size_t p) {
            if (centred[p]) return;
            rank[p] = fresh[p] ? neighbourhood_error(moments, centred, g.width, g.height, x, y)
                               : moments[p].squared_error();
        });
    };
    if (!centres) rank_nets();
    while (choose_refinements(moments, rank, g.width, target2, max_spp, threads, refine) > 0) {
        total += g.tiles();
        // A centre leaves the pixel's mean: its net is a sample set of its own.
        each_pixel([&](int, int, std::size_t p) {
            fresh[p] = 0;
            if (refine[p] && centred[p]) {
                std::fill_n(sum(p), 3, 0.0f);
                moments[p] = PixelMoments{{}, {}, 0, moments[p].prior};
                centred[p] = 0;
                fresh[p] = 1;
            }
        });
        const auto next = [&](std::size_t p) {
            return fresh[p] ? first : next_sample_count(moments[p].n, max_spp);
        };
        // A round's pixels are few and scattered (edges, shadow boundaries): they are batched
        // over squares of 4 x 4 tiles, so that their packets fill. A sample's colour is its
        // ray's alone, whichever batch it is traced in.
        each_tile(
            ctx, g, done, total,
            [&](TileWorker& w, const TilePixels& t) {
                std::vector<std::uint32_t> px, batch;
                tile_indices(t, g.width, px);
                // Each chosen pixel's samples [n, next), one batch per sample index.
                int from = max_spp, to = 0;
                std::vector<int> until(px.size());
                for (std::size_t i = 0; i < px.size(); ++i) {
                    const std::uint32_t p = px[i];
                    until[i] = refine[p] ? next(p) : 0;
                    if (refine[p]) {
                        from = std::min(from, moments[p].n);
                        to = std::max(to, until[i]);
                    }
                }
                for (int k = from; k < to; ++k) {
                    batch.clear();
                    for (std::size_t i = 0; i < px.size(); ++i)
                        if (k >= moments[px[i]].n && k < until[i]) batch.push_back(px[i]);
                    if (!batch.empty()) add(w, k, batch.data(), int(batch.size()), false);
                }
            },
            4);
        rank_nets();
    }
    each_pixel([&](int, int, std::size_t p) {
        const float n = float(moments[p].n);
        for (float* s = sum(p); s != sum(p) + 3; ++s)
            *s /= n;
    });
    if (stats) {
        // Summed row by row, then the rows in order: the same figure on any thread count.
        std::vector<double> row_sq(std::size_t(g.height), 0.0);
        std::vector<std::uint64_t> row_at_max(std::size_t(g.height), 0);
        each_pixel([&](int, int y, std::size_t p) {
            const double e = double(moments[p].squared_error());
            row_sq[std::size_t(y)] += e;
            if (moments[p].n >= max_spp && e > target2) ++row_at_max[std::size_t(y)];
        });
        double sq = 0;
        std::uint64_t at_max = 0;
        for (int y = 0; y < g.height; ++y) {
            sq += row_sq[std::size_t(y)];
            at_max += row_at_max[std::size_t(y)];
        }
        stats->estimated_rmse = std::sqrt(sq / double(pixels));
        stats->pixels_at_max = at_max;
    }
}

}  // namespace specula
