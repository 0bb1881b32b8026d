// The dimension layout of a camera path: which dimension of the sampler (lib/sampler.glsl)
// each random decision reads. Declared once, here: the megakernel and the wavefront path
// step must agree on it. Every decision has a dimension (or a 2D pair) of its own, within
// a bounce and across bounces, so a low-discrepancy sampler never hands one number to two
// decisions (the reuse of the lobe choice for the Fresnel choice, or one bounce's numbers
// for the next, is what biases a glass furnace under QMC).
#ifndef APERTURE_SAMPLER_LAYOUT_GLSL
#define APERTURE_SAMPLER_LAYOUT_GLSL

// Camera ray.
const uint kDimFilm = 0u;   // 2D: point in the pixel
const uint kDimLens = 2u;   // 2D: point on the lens (depth of field)
const uint kDimTime = 4u;   // shutter time (motion blur)
const uint kDimFirstBounce = 5u;

// Offsets within one bounce (a vertex of the path).
const uint kDimLobe = 0u;              // mirror, dielectric or the remainder
const uint kDimSubLobe = 1u;           // Fresnel reflection or refraction; Phong or diffuse
const uint kDimBsdf = 2u;              // 2D: direction within the lobe
const uint kDimLightChoice = 4u;       // which emitter next-event estimation samples
const uint kDimLightPart = 5u;         // cube face or mesh triangle of that emitter
const uint kDimLightPoint = 6u;        // 2D: point on it (or direction in its cone)
const uint kDimMediumChannel = 8u;     // colour channel that samples the free flight
const uint kDimMediumDistance = 9u;    // free-flight distance
const uint kDimMediumDirection = 10u;  // 2D: isotropic scattering direction
const uint kDimRoulette = 12u;         // Russian roulette
const uint kDimsPerBounce = 13u;

uint BounceDim(uint bounce) { return kDimFirstBounce + bounce * kDimsPerBounce; }

#endif
