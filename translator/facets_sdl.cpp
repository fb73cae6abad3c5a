// SPDX-License-Identifier: Apache-2.0
#include "translator/facets_sdl.h"

#include "materials/mapping/facets.h"
#include "translator/conventions.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// One polygon as a prism: POV-Ray's linear_spline prism is closed by repeating the first
// point, its 2-D points are (x, z), and its sweep runs along y from -depth to +depth; the
// matrix's rows are the images of x, y and z and the translation (row vectors).
std::string prism(const FacetPolygon& f, double depth) {
    std::string s = "prism { linear_sweep linear_spline " + sdl_number(-depth) + ", " +
                    sdl_number(depth) + ", " + std::to_string(f.points.size() + 1);
    for (std::size_t i = 0; i <= f.points.size(); ++i) {
        const glm::dvec2& p = f.points[i % f.points.size()];
        s += ", <" + sdl_number(p.x) + ", " + sdl_number(p.y) + ">";
    }
    const glm::dvec3 rows[4] = {to_pov(f.e1), to_pov(f.n), to_pov(f.e2), to_pov(f.origin)};
    s += "\n    matrix <";
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c)
            s += (r || c ? ", " : "") + sdl_number(rows[r][c]);
    return s + "> }";
}

}  // namespace

std::string facet_texture(const ObjectDesc& o, std::size_t index,
                          const std::vector<std::string>& ids, std::string& declarations) {
    std::string texture = "texture { " + ids[o.material] + " }";
    // Built from the last set outwards, so that the first set's pattern is tested first.
    for (std::size_t k = o.facets.size(); k-- > 0;) {
        const FacetSet& set = o.facets[k];
        const std::string id = "F_" + std::to_string(index) + "_" + std::to_string(k);
        std::string body;
        for (const std::vector<glm::dvec3>& v : set.polygons)
            body += "\n  " + prism(facet_polygon(v, set.depth), set.depth);
        // A union of one object is legal but warned about; a lone prism needs none.
        declarations += "#declare " + id + " =" +
                        (set.polygons.size() > 1 ? " union {" + body + "\n}" : body) + "\n";
        texture = "texture { object { " + id + " " + texture + " texture { " + ids[set.material] +
                  " } } }";
    }
    return texture;
}

}  // namespace specula
