#include "converters/povray_lights.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace aperture {

namespace {

constexpr double kPi = 3.14159265358979323846;

// POV-Ray's diffuse term is pigment * colour * attenuation * cos, with no 1/pi, and
// fade_power 2 attenuates by 2 / (1 + (d/fd)^2) ~ 2 fd^2 / d^2. So a source of radiant
// intensity I (W/sr) is the colour I / (2 pi fd^2) (measured in the validation notes 4.2).
glm::dvec3 PovColourForIntensity(glm::dvec3 intensity) {
    return intensity / (2.0 * kPi * kPovFadeDistance * kPovFadeDistance);
}

std::string Rgb(glm::dvec3 c) {
    return "rgb " + PovVec(glm::vec3(c));
}

bool Buried(glm::vec3 p, const std::vector<PovOccluder>& occluders) {
    for (const PovOccluder& o : occluders) {
        const glm::vec3 q(o.toObject * glm::vec4(p, 1.0f));
        const bool inside =
            o.shape == ShapeType::Sphere
                ? glm::dot(q, q) < 0.25f
                : std::abs(q.x) < 0.5f && std::abs(q.y) < 0.5f && std::abs(q.z) < 0.5f;
        if (inside)
            return true;
    }
    return false;
}

// One face as few area lights: POV-Ray spreads a light's colour over its sub-lights, which
// span the axes corner to corner; axes shortened by (n - 1) / n put them on the cell centres
// of the reference grid. A light covers the bounding rectangle of the cells outside every
// occluder. POV-Ray uses an area light's centre for the spotlight and shadow tests in places
// (measured: a face whose centre lay inside a thin ceiling left the ceiling black), so where
// that centre is buried the face splits into rows of cells, and a row whose centre is buried
// into single cells. Buried cells inside a rectangle stay (the occluder's surface shadows
// them); a face with every cell buried is left out.
struct CellRange {
    int i0, i1, j0, j1;  // inclusive
};

std::string AreaLightFace(const glm::mat4& toWorld, glm::vec3 c0, int ua, int va, int nu, int nv,
                          glm::vec3 wu, glm::vec3 wv, glm::vec3 normal, glm::dvec3 cellIntensity,
                          const std::vector<PovOccluder>& occluders, const std::string& fade) {
    auto cellCentre = [&](double i, double j) {
        glm::vec3 p = c0;
        p[ua] = float((i + 0.5) / nu - 0.5);
        p[va] = float((j + 0.5) / nv - 0.5);
        return glm::vec3(toWorld * glm::vec4(p, 1.0f));
    };
    // The bounding range of the unburied cells of r (i1 < i0 when there are none).
    auto visibleRange = [&](CellRange r) {
        CellRange v{r.i1 + 1, r.i0 - 1, r.j1 + 1, r.j0 - 1};
        for (int i = r.i0; i <= r.i1; ++i) {
            for (int j = r.j0; j <= r.j1; ++j) {
                if (Buried(cellCentre(i, j), occluders))
                    continue;
                v.i0 = std::min(v.i0, i), v.i1 = std::max(v.i1, i);
                v.j0 = std::min(v.j0, j), v.j1 = std::max(v.j1, j);
            }
        }
        return v;
    };
    auto centreOf = [&](CellRange r) {
        return cellCentre(0.5 * (r.i0 + r.i1), 0.5 * (r.j0 + r.j1));
    };
    std::ostringstream out;
    auto light = [&](CellRange r) {
        const int ni = r.i1 - r.i0 + 1, nj = r.j1 - r.j0 + 1;
        const glm::vec3 centre = centreOf(r);
        out << "light_source { " << PovVec(centre) << ", "
            << Rgb(PovColourForIntensity(cellIntensity * double(ni * nj))) << " spotlight point_at "
            << PovVec(centre + normal) << " radius 90 falloff 90 tightness 1";
        if (ni * nj > 1) {
            out << "\n  area_light " << PovVec(wu * float(ni - 1) / float(nu)) << ", "
                << PovVec(wv * float(nj - 1) / float(nv)) << ", " << ni << ", " << nj
                << (ni > 1 && nj > 1 ? " adaptive 1" : "");
        }
        out << fade << " }\n";
    };
    const CellRange face = visibleRange({0, nu - 1, 0, nv - 1});
    if (face.i1 < face.i0)
        return "// a face buried in an opaque object: left out\n";
    if (!Buried(centreOf(face), occluders)) {
        light(face);
        return out.str();
    }
    out << "// face centre inside an occluder: one light per row of cells\n";
    for (int j = face.j0; j <= face.j1; ++j) {
        const CellRange row = visibleRange({face.i0, face.i1, j, j});
        if (row.i1 < row.i0)
            continue;
        if (!Buried(centreOf(row), occluders)) {
            light(row);
            continue;
        }
        for (int i = row.i0; i <= row.i1; ++i) {
            if (!Buried(cellCentre(i, j), occluders))
                light({i, i, j, j});
        }
    }
    return out.str();
}

}  // namespace

std::string PovVec(glm::vec3 v) {
    return "<" + Num(v.x) + ", " + Num(v.y) + ", " + Num(v.z) + ">";
}

std::string PovLightEquivalent(ShapeType shape, const glm::mat4& toWorld, glm::vec3 emission,
                               int samples, const std::vector<PovOccluder>& occluders,
                               NoteList& notes, PovQuality quality) {
    const bool preview = quality == PovQuality::Preview;
    std::ostringstream out;
    const std::string fade = " fade_distance " + Num(kPovFadeDistance) + " fade_power 2";
    const glm::vec3 centre(toWorld[3]);
    if (shape == ShapeType::Sphere) {
        // A uniform sphere of radius R and radiance Le lights every point that sees it whole
        // as a point of intensity pi R^2 Le at its centre (exact). For the penumbra, a disc
        // of sub-lights facing each receiver (`orient`) samples the sphere's silhouette.
        const glm::vec3 axes(glm::length(glm::vec3(toWorld[0])), glm::length(glm::vec3(toWorld[1])),
                             glm::length(glm::vec3(toWorld[2])));
        double radius = 0.5 * std::cbrt(double(axes.x) * axes.y * axes.z);
        if (std::max({axes.x, axes.y, axes.z}) > 1.0001f * std::min({axes.x, axes.y, axes.z})) {
            notes.Add(
                "ellipsoidal emitters light as spheres of the same volume (POV-Ray lights are "
                "isotropic)");
        }
        const glm::dvec3 intensity = kPi * radius * radius * glm::dvec3(emission);
        const int n = std::max(3, samples | 1);  // odd: one sub-light on the centre
        out << "light_source { " << PovVec(centre) << ", " << Rgb(PovColourForIntensity(intensity))
            << "\n  area_light " << PovVec({float(2 * radius), 0, 0}) << ", "
            << PovVec({0, float(2 * radius), 0}) << ", " << n << ", " << n << " circular orient"
            << (preview ? " adaptive 1" : "") << fade << " }\n";
        return out.str();
    }
    // Cube: each face is a Lambertian parallelogram. A cell of area A and radiance Le is, seen
    // from far, a point of intensity Le A cos(theta) about the face normal: a POV spotlight
    // with radius = falloff = 90 degrees and tightness 1 has exactly that cos(theta) profile.
    // The midpoint rule on an n x m grid converges as (cell / distance)^2.
    notes.Add(preview
                  ? "cube emitters light through one adaptive area light of cos-weighted "
                    "spotlights per face (midpoint quadrature of the Lambertian face, sub-lights "
                    "skipped where the adaptive test finds the penumbra smooth)"
                  : "cube emitters light through a grid of cos-weighted spotlights per face "
                    "(midpoint quadrature of the Lambertian face)");
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = -1; side <= 1; side += 2) {
            const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
            glm::vec3 c0(0.0f), eu(0.0f), ev(0.0f);
            c0[axis] = 0.5f * float(side);
            eu[ua] = 1.0f;
            ev[va] = 1.0f;
            const glm::mat3 linear(toWorld);
            const glm::vec3 wu = linear * eu, wv = linear * ev;
            const glm::vec3 normalDir = glm::transpose(glm::inverse(linear)) *
                                        (float(side) * glm::vec3(axis == 0, axis == 1, axis == 2));
            const glm::vec3 normal = glm::normalize(normalDir);
            // In double: a face of a cube scaled by 1e21 (legal in the format) squares past
            // float's range, and an infinite length made the cell count NaN (found by
            // scene_converter_fuzzer; fuzz/regressions/scene_converter_fuzzer/).
            const glm::dvec3 du(wu), dv(wv);
            const double lu = glm::length(du), lv = glm::length(dv);
            const double area = glm::length(glm::cross(du, dv));
            if (!(area > 0.0) || !std::isfinite(area) || !std::isfinite(lu) || !std::isfinite(lv))
                continue;
            const double longest = std::max(lu, lv);
            const int nu = std::max(2, int(std::ceil(samples * lu / longest - 1e-6)));
            const int nv = std::max(2, int(std::ceil(samples * lv / longest - 1e-6)));
            const glm::dvec3 intensity = glm::dvec3(emission) * (area / double(nu * nv));
            const std::string colour = Rgb(PovColourForIntensity(intensity));
            if (preview) {
                out << AreaLightFace(toWorld, c0, ua, va, nu, nv, wu, wv, normal, intensity,
                                     occluders, fade);
                continue;
            }
            out << "// face " << (side < 0 ? "-" : "+") << "xyz"[axis] << ": " << nu << " x " << nv
                << " cells, those inside other objects left out\n";
            for (int i = 0; i < nu; ++i) {
                for (int j = 0; j < nv; ++j) {
                    glm::vec3 p = c0;
                    p[ua] = float((i + 0.5) / nu - 0.5);
                    p[va] = float((j + 0.5) / nv - 0.5);
                    const glm::vec3 w = glm::vec3(toWorld * glm::vec4(p, 1.0f));
                    if (Buried(w, occluders))
                        continue;
                    out << "light_source { " << PovVec(w) << ", " << colour
                        << " spotlight point_at " << PovVec(w + normal)
                        << " radius 90 falloff 90 tightness 1" << fade << " }\n";
                }
            }
        }
    }
    return out.str();
}

}  // namespace aperture
