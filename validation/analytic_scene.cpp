#include "validation/analytic_scene.h"

#include <cmath>
#include <numbers>

#include "tracer/scene/camera.h"

namespace aperture::validation {

namespace {

constexpr double kPi = std::numbers::pi;

struct Face {
    glm::dvec3 corner[4];  // in order around the face
    glm::dvec3 normal;     // outward, unit
    glm::dvec3 centre;
};

Face BoxFace(const glm::dmat4& m, int f) {
    const int axis = f / 2;
    const double side = (f & 1) ? 0.5 : -0.5;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const double uv[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    Face face;
    for (int k = 0; k < 4; ++k) {
        glm::dvec4 p(0.0, 0.0, 0.0, 1.0);
        p[axis] = side;
        p[a1] = uv[k][0];
        p[a2] = uv[k][1];
        face.corner[k] = glm::dvec3(m * p);
    }
    glm::dvec4 c(0.0, 0.0, 0.0, 1.0);
    c[axis] = side;
    face.centre = glm::dvec3(m * c);
    glm::dvec3 nObj(0.0);
    nObj[axis] = side > 0 ? 1.0 : -1.0;
    face.normal = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(m))) * nObj);
    return face;
}

}  // namespace

double SphereLightIrradiance(glm::dvec3 x, glm::dvec3 n, glm::dvec3 c, double r, double le) {
    const glm::dvec3 d = c - x;
    const double dist = glm::length(d);
    return kPi * le * (r / dist) * (r / dist) * glm::dot(n, d / dist);
}

double BoxLightIrradiance(glm::dvec3 x, glm::dvec3 n, const glm::dmat4& m, double le) {
    double e = 0.0;
    for (int f = 0; f < 6; ++f) {
        const Face face = BoxFace(m, f);
        if (glm::dot(face.normal, x - face.centre) <= 0.0)
            continue;  // faces away from x
        // Lambert: the projected solid angle of a polygon is half the sum, over its edges, of
        // the angle each edge subtends times n . (unit normal of the plane through x and it).
        double sum = 0.0;
        for (int k = 0; k < 4; ++k) {
            const glm::dvec3 a = glm::normalize(face.corner[k] - x);
            const glm::dvec3 b = glm::normalize(face.corner[(k + 1) % 4] - x);
            sum += std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) *
                   glm::dot(n, glm::normalize(glm::cross(a, b)));
        }
        e += 0.5 * le * std::abs(sum);
    }
    return e;
}

double SphereLightIrradianceNumeric(glm::dvec3 x, glm::dvec3 n, glm::dvec3 c, double r, double le) {
    const int nTheta = 800, nPhi = 1600;
    double e = 0.0;
    for (int i = 0; i < nTheta; ++i) {
        const double theta = kPi * (i + 0.5) / nTheta;
        for (int j = 0; j < nPhi; ++j) {
            const double phi = 2.0 * kPi * (j + 0.5) / nPhi;
            const glm::dvec3 ny(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                std::cos(theta));
            const glm::dvec3 y = c + r * ny;
            const glm::dvec3 d = y - x;
            const double dist2 = glm::dot(d, d), dist = std::sqrt(dist2);
            const double cosY = -glm::dot(ny, d) / dist, cosX = glm::dot(n, d) / dist;
            if (cosY <= 0.0 || cosX <= 0.0)
                continue;  // the far side is hidden by the near one
            e += le * cosX * cosY / dist2 * r * r * std::sin(theta) * (kPi / nTheta) *
                 (2.0 * kPi / nPhi);
        }
    }
    return e;
}

double BoxLightIrradianceNumeric(glm::dvec3 x, glm::dvec3 n, const glm::dmat4& m, double le) {
    const int res = 400;
    double e = 0.0;
    for (int f = 0; f < 6; ++f) {
        const Face face = BoxFace(m, f);
        const glm::dvec3 du = (face.corner[1] - face.corner[0]) / double(res);
        const glm::dvec3 dv = (face.corner[3] - face.corner[0]) / double(res);
        const double area = glm::length(glm::cross(du, dv));
        for (int i = 0; i < res; ++i) {
            for (int j = 0; j < res; ++j) {
                const glm::dvec3 y = face.corner[0] + (i + 0.5) * du + (j + 0.5) * dv;
                const glm::dvec3 d = y - x;
                const double dist2 = glm::dot(d, d), dist = std::sqrt(dist2);
                const double cosY = -glm::dot(face.normal, d) / dist, cosX = glm::dot(n, d) / dist;
                if (cosY <= 0.0 || cosX <= 0.0)
                    continue;
                e += le * cosX * cosY / dist2 * area;
            }
        }
    }
    return e;
}

double DielectricReflectance(double cosI, double eta, double* cosT) {
    const double sinT2 = (1.0 - cosI * cosI) / (eta * eta);
    const double ct = std::sqrt(1.0 - sinT2);
    const double rs = (cosI - eta * ct) / (cosI + eta * ct);
    const double rp = (eta * cosI - ct) / (eta * cosI + ct);
    if (cosT)
        *cosT = ct;
    return 0.5 * (rs * rs + rp * rp);
}

glm::dvec3 AbsorbingSlabTransmittance(double cosI, double thickness, glm::dvec3 sigmaA,
                                      double eta) {
    double cosT = 1.0;
    const double r = DielectricReflectance(cosI, eta, &cosT);
    const glm::dvec3 tau = glm::exp(-sigmaA * (thickness / cosT));
    return (1.0 - r) * (1.0 - r) * tau / (1.0 - r * r * tau * tau);
}

ImageRGB AnalyticImage(const Scene& scene, int res, const RadianceFn& radiance, int sub) {
    const CameraBasis basis = ComputeCameraBasis(scene.camera, 0, res, res);
    ImageRGB image = MakeImageRGB(res, res);
    for (int y = 0; y < res; ++y) {
        for (int x = 0; x < res; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < sub; ++j) {
                for (int i = 0; i < sub; ++i) {
                    const glm::vec2 film(x + (i + 0.5f) / sub, y + (j + 0.5f) / sub);
                    const Ray ray = GeneratePrimaryRay(basis, film, glm::vec2(0.0f), res, res);
                    sum +=
                        radiance(glm::dvec3(ray.origin), glm::normalize(glm::dvec3(ray.direction)));
                }
            }
            sum /= double(sub * sub);
            for (int c = 0; c < 3; ++c)
                image.Pixel(x, y)[c] = float(sum[c]);
        }
    }
    return image;
}

}  // namespace aperture::validation
