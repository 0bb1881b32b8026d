// Motion blur (`aperture render --motion-blur`): the shutter opens at camera frame F and closes
// at F + 1; each sample draws its own time in [0, 1), and every moving shape's TRS and the
// camera's EYE/VIEW/UP are interpolated linearly at that time, component by component, then
// composed as the parser composes a keyframe (T * Rx * Ry * Rz * S).
//
// Everything here is behind the specialization constant kMotionBlur: MegakernelRenderer sets it only
// when something moves between the two frames, so other renders run none of this code and
// SceneShape / SceneEmitter / CameraAt fold to plain buffer and push-constant reads.
//
// It supplies SceneShape (APERTURE_SCENE_SHAPE) and SceneEmitter (APERTURE_SCENE_EMITTER) to
// lib/intersect.glsl, lib/bvh.glsl and lib/emitters.glsl; lib/scene.glsl, which declares the
// buffers and push constants it reads, includes it before anything that reads shapes.
#ifndef APERTURE_MOTION_GLSL
#define APERTURE_MOTION_GLSL

#include "lib/rng.glsl"

#include "shared/spec_constants.h"

layout(constant_id = kSpecMotionBlur) const bool kMotionBlur = false;

layout(std430, binding = kBindingShapeMotion) readonly buffer ShapeMotions {
    GpuShapeMotion shapeMotion[];
};
layout(std430, binding = kBindingCameraMotion) readonly buffer CameraMotions {
    GpuCameraMotion cameraMotion;
};

// The current sample's shutter time in [0, 1); set by the path before its camera ray.
float gShutterTime = 0.0;

// The time of one sample: a dimension block of its own, far past any the path consumes, so it
// neither depends on nor shifts the path's other random numbers.
float ShutterTime(uvec4 rng) {
    rng.w = 0xfffffff0u;
    return NextRand4(rng).x;
}

// Shape i at the current shutter time (its frame-F record when it does not move). On lavapipe
// both sides of these per-shape branches run (masked), so a trigonometry-free path for shapes
// whose ROTAT stays put made every shape test dearer (docs/notes/media-motion-blur.md): there is one path.
#define APERTURE_SCENE_SHAPE
GpuShape SceneShape(uint i) {
    if (!kMotionBlur) return PlacedShape(i);
    GpuShapeMotion m = shapeMotion[i];
    if (m.translate[0].w == 0.0) return PlacedShape(i);
    float u = gShutterTime;
    vec3 t = mix(m.translate[0].xyz, m.translate[1].xyz, u);
    vec3 s = mix(m.scale[0].xyz, m.scale[1].xyz, u);
    vec3 a = mix(m.rotate[0].xyz, m.rotate[1].xyz, u);
    vec3 c = cos(a), n = sin(a);
    // Column-major: Rx, Ry, Rz as glm::rotate builds them (right-handed, angle about the axis).
    mat3 rx = mat3(1.0, 0.0, 0.0, 0.0, c.x, n.x, 0.0, -n.x, c.x);
    mat3 ry = mat3(c.y, 0.0, -n.y, 0.0, 1.0, 0.0, n.y, 0.0, c.y);
    mat3 rz = mat3(c.z, n.z, 0.0, -n.z, c.z, 0.0, 0.0, 0.0, 1.0);
    mat3 r = rx * ry * rz;
    GpuShape shape = PlacedShape(i);
    shape.worldLo.w = 0.0;  // frame F's world bounds do not hold: the object-space test
    // toWorld = [R diag(s) | t]; toObject = [diag(1/s) R^T | -diag(1/s) R^T t].
    for (int k = 0; k < 3; ++k) {
        vec3 worldRow = vec3(r[0][k] * s.x, r[1][k] * s.y, r[2][k] * s.z);
        shape.toWorld[k] = vec4(worldRow, t[k]);
        vec3 objectRow = r[k] / s[k];
        shape.toObject[k] = vec4(objectRow, -dot(objectRow, t));
    }
    return shape;
}

// Emitter e with the area data its sampling density needs recomputed for the moving shape's
// current scale: cubes' face CDF and total area, spheres' |det M| (BuildGpuScene's formulas).
// Selection probabilities and mesh triangle CDFs stay those of frame F: they only choose, and
// the densities divide by the triangle's current world area, so the estimate stays unbiased.
#define APERTURE_SCENE_EMITTER
GpuEmitter SceneEmitter(uint e) {
    GpuEmitter em = emitters[e];
    if (!kMotionBlur || em.info.y == kShapeMesh || shapeMotion[em.info.x].translate[0].w == 0.0) {
        return em;
    }
    GpuShape s = SceneShape(em.info.x);
    float det = abs(determinant(mat3(s.toWorld[0].xyz, s.toWorld[1].xyz, s.toWorld[2].xyz)));
    if (em.info.y == kShapeSphere) {
        em.faceCdf1.z = det;
        return em;
    }
    // Nanson: a face of unit area with normal e_axis maps to |det M| |row axis of M^-1|.
    vec3 face = det * vec3(length(s.toObject[0].xyz), length(s.toObject[1].xyz),
                           length(s.toObject[2].xyz));
    float total = 2.0 * (face.x + face.y + face.z);
    em.faceCdf0 = vec4(face.x, 2.0 * face.x, 2.0 * face.x + face.y, 2.0 * (face.x + face.y)) / total;
    em.faceCdf1.xyz = vec3((2.0 * (face.x + face.y) + face.z) / total, 1.0, total);
    return em;
}

// The camera at the current shutter time, in the push constants' layout: eye (w: |VIEW|),
// forward (w: tan half fov x), right (w: tan half fov y), up (w: lens radius), focus distance.
struct CameraState {
    vec4 eye;
    vec4 forward;
    vec4 right;
    vec4 up;
    float focus;
};

CameraState CameraAt() {
    CameraState c = CameraState(pc.eye, pc.forward, pc.right, pc.up, pc.focusDistance);
    if (!kMotionBlur || cameraMotion.up[0].w == 0.0) return c;
    float u = gShutterTime;
    vec4 eye = mix(cameraMotion.eye[0], cameraMotion.eye[1], u);
    vec4 view = mix(cameraMotion.view[0], cameraMotion.view[1], u);
    vec3 up = mix(cameraMotion.up[0].xyz, cameraMotion.up[1].xyz, u);
    // As ComputeCameraBasis: forward = VIEW / |VIEW|, right from UP, up re-orthogonalised.
    float viewLength = length(view.xyz);
    vec3 forward = view.xyz / viewLength;
    vec3 right = normalize(cross(forward, up));
    c.eye = vec4(eye.xyz, viewLength);
    c.forward.xyz = forward;
    c.right.xyz = right;
    c.up = vec4(cross(right, forward), view.w);
    c.focus = eye.w;
    return c;
}

#endif
