// The camera ray of a film position: pinhole, or a thin lens (DOF, kHasThinLens) sampled by
// the concentric disk, with the camera at the sample's shutter time (lib/motion.glsl).
#ifndef APERTURE_CAMERA_GLSL
#define APERTURE_CAMERA_GLSL

#include "lib/scene.glsl"  // the buffers, push constants and SceneShape it reads

#include "lib/features.glsl"
#include "lib/sampling.glsl"

vec3 CameraRay(vec4 u, uvec2 pixel, out vec3 origin) {
    CameraState cam = CameraAt();  // the push constants' camera unless it moves (motion.glsl)
    vec2 film = vec2(pixel) + u.xy;
    float sx = 2.0 * film.x / float(pc.width) - 1.0;
    float sy = 1.0 - 2.0 * film.y / float(pc.height);
    vec3 onPlane = cam.eye.xyz + cam.eye.w * (cam.forward.xyz + cam.right.xyz * (cam.forward.w * sx) +
                                              cam.up.xyz * (cam.right.w * sy));
    float lensRadius = cam.up.w;
    if (kHasThinLens && lensRadius > 0.0) {
        vec3 focus = cam.eye.xyz + normalize(onPlane - cam.eye.xyz) * cam.focus;
        vec2 d = SampleConcentricDisk(u.zw);
        origin = onPlane + lensRadius * (cam.right.xyz * d.x + cam.up.xyz * d.y);
        return normalize(focus - origin);
    }
    origin = cam.eye.xyz;
    return normalize(onPlane - cam.eye.xyz);
}

#endif
