// Closed-form radiance of the analytic validation scenes (scenes/validation/), on the host in
// double precision: irradiance from a uniform sphere light and from a box light (Lambert's
// polygon formula), numeric checks of both, and the exact image of a scene as the camera's
// box filter sees it (each pixel averaged over a stratified grid of primary rays).
#pragma once

#include <functional>
#include <glm/glm.hpp>

#include "tracer/io/image.h"
#include "tracer/scene/scene.h"

namespace aperture::validation {

/// Irradiance at x (normal n) from a sphere of radiance le, centre c and radius r that lies
/// wholly above x's horizon: pi le (r / D)^2 cos(theta).
double SphereLightIrradiance(glm::dvec3 x, glm::dvec3 n, glm::dvec3 c, double r, double le);

/// Irradiance at x (normal n) from the faces of a box light (object-to-world `toWorld`, the
/// canonical cube [-0.5, 0.5]^3) that face x; the box must lie above x's horizon.
double BoxLightIrradiance(glm::dvec3 x, glm::dvec3 n, const glm::dmat4& toWorld, double le);

/// The same two integrals by brute-force quadrature over the light's surface (for checking
/// the closed forms, not for use in tests' expected images).
double SphereLightIrradianceNumeric(glm::dvec3 x, glm::dvec3 n, glm::dvec3 c, double r, double le);
double BoxLightIrradianceNumeric(glm::dvec3 x, glm::dvec3 n, const glm::dmat4& toWorld, double le);

/// Unpolarized Fresnel reflectance of a smooth dielectric of relative index eta > 1, for light
/// arriving from outside at cos(theta_i); cosT receives cos(theta_t).
double DielectricReflectance(double cosI, double eta, double* cosT = nullptr);

/// Transmittance of an absorbing dielectric slab (thickness d, sigma_a per channel) for light
/// arriving at cos(theta_i), every internal reflection summed:
/// (1 - R)^2 tau / (1 - R^2 tau^2), tau = exp(-sigma_a d / cos theta_t).
glm::dvec3 AbsorbingSlabTransmittance(double cosI, double thickness, glm::dvec3 sigmaA, double eta);

/// Radiance along a primary ray (origin, unit direction).
using RadianceFn = std::function<glm::dvec3(glm::dvec3 origin, glm::dvec3 direction)>;

/// The expected image: each pixel is the mean of `radiance` over sub x sub stratified film
/// points (pinhole camera of keyframe 0 at res x res).
ImageRGB AnalyticImage(const Scene& scene, int res, const RadianceFn& radiance, int sub = 8);

}  // namespace aperture::validation
