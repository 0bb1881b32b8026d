#include "tracer/model/gpu_scene.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <glm/gtc/matrix_access.hpp>
#include <stdexcept>
#include <string>

#include "tracer/model/material.h"
#include "tracer/model/world_test.h"

namespace aperture {

namespace {

void SetRows(glm::vec4 rows[3], const glm::mat4& m) {
    for (int r = 0; r < 3; ++r)
        rows[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
}

// World area of a canonical face of unit area with object normal n under the linear map m:
// |det m| |m^-T n| (Nanson's formula).
float MappedArea(const glm::mat3& m, glm::vec3 n) {
    return std::abs(glm::determinant(m)) * glm::length(glm::transpose(glm::inverse(m)) * n);
}

// Surface area of the ellipsoid with these semi-axes (Knud Thomsen's approximation, within
// 1.1%). Only used to weight the choice among emitters, so it need not be exact.
float EllipsoidArea(glm::vec3 a) {
    const float p = 1.6075f;
    const float ab = std::pow(a.x * a.y, p), ac = std::pow(a.x * a.z, p),
                bc = std::pow(a.y * a.z, p);
    return 4.0f * 3.14159265f * std::pow((ab + ac + bc) / 3.0f, 1.0f / p);
}

// World bounds of a shape: exact for the ellipsoid (half extent along axis i is 0.5 |row i|
// of the linear map), the transformed box for cubes and meshes.
Bounds3 ShapeWorldBounds(const Object& obj, const glm::mat4& toWorld, const MeshGeometry& meshes,
                         int mesh) {
    if (obj.type == ShapeType::Sphere) {
        const glm::mat3 m(toWorld);
        const glm::vec3 c(toWorld[3]);
        const glm::vec3 half =
            0.5f * glm::vec3(glm::length(glm::row(m, 0)), glm::length(glm::row(m, 1)),
                             glm::length(glm::row(m, 2)));
        Bounds3 b;
        b.Extend(c - half);
        b.Extend(c + half);
        return b;
    }
    Bounds3 object;
    if (obj.type == ShapeType::Mesh) {
        object = meshes.meshes[size_t(mesh)].bounds;
    } else {
        object.Extend(glm::vec3(-0.5f));
        object.Extend(glm::vec3(0.5f));
    }
    return TransformBounds(object, toWorld);
}

// Motion blur: a box around everything the shape covers while its TRS moves linearly from
// `a` to `b`: the translation stays in the box of the two, rotation keeps distances to the
// object origin, and no scale component exceeds the largest at either end, so the shape stays
// within the object's bounding radius times that scale of the translation (conservative).
Bounds3 SweptBounds(const Object& obj, const ObjectFrame& a, const ObjectFrame& b,
                    const glm::dvec3& origin, const MeshGeometry& meshes, int mesh) {
    float radius = obj.type == ShapeType::Sphere ? 0.5f : std::sqrt(0.75f);
    if (obj.type == ShapeType::Mesh) {
        const Bounds3& box = meshes.meshes[size_t(mesh)].bounds;
        radius = glm::length(glm::max(glm::abs(box.lo), glm::abs(box.hi)));
    }
    const glm::vec3 sa = glm::abs(a.scale), sb = glm::abs(b.scale);
    const float scale = std::max({sa.x, sa.y, sa.z, sb.x, sb.y, sb.z});
    const glm::vec3 ta(glm::dvec3(a.translate) - origin), tb(glm::dvec3(b.translate) - origin);
    // Widened by a few ulps of its extent: the shader composes the transform in float.
    const glm::vec3 reach =
        glm::vec3(radius * scale) * 1.0001f + 1e-6f * glm::max(glm::abs(ta), glm::abs(tb));
    Bounds3 bounds;
    bounds.Extend(glm::min(ta, tb) - reach);
    bounds.Extend(glm::max(ta, tb) + reach);
    return bounds;
}

bool SameFrame(const ObjectFrame& a, const ObjectFrame& b) {
    return a.translate == b.translate && a.rotateDeg == b.rotateDeg && a.scale == b.scale;
}

gpu::GpuShapeMotion ShapeMotion(const ObjectFrame& a, const ObjectFrame& b,
                                const glm::dvec3& origin) {
    gpu::GpuShapeMotion m{};
    const ObjectFrame* frames[2] = {&a, &b};
    for (int i = 0; i < 2; ++i) {
        m.translate[i] = glm::vec4(glm::vec3(glm::dvec3(frames[i]->translate) - origin), 0.0f);
        m.rotate[i] = glm::vec4(glm::radians(frames[i]->rotateDeg), 0.0f);
        m.scale[i] = glm::vec4(frames[i]->scale, 0.0f);
    }
    m.translate[0].w = 1.0f;
    return m;
}

// The camera's keyframes `open` and `close` for the shader (lens sizes as ComputeCameraBasis);
// up[0].w = 1 when they differ.
gpu::GpuCameraMotion CameraMotion(const Camera& camera, int open, int close,
                                  const glm::dvec3& origin, bool always) {
    gpu::GpuCameraMotion m{};
    const int frames[2] = {open, close};
    for (int i = 0; i < 2; ++i) {
        const CameraFrame& f = camera.frames[size_t(frames[i])];
        const CameraBasis b = ComputeCameraBasis(camera, frames[i], camera.width, camera.height);
        m.eye[i] = glm::vec4(glm::vec3(glm::dvec3(f.eye) - origin), b.focusDistance);
        m.view[i] = glm::vec4(f.view, b.lensRadius);
        m.up[i] = glm::vec4(f.up, 0.0f);
    }
    const bool moves = m.eye[0] != m.eye[1] || m.view[0] != m.view[1] || m.up[0] != m.up[1];
    m.up[0].w = moves || always ? 1.0f : 0.0f;
    return m;
}

// CDF over the mesh's triangles by world area (this frame's transform) for light sampling;
// returns the total world area.
float AppendTriangleCdf(const MeshGeometry& meshes, int mesh, const glm::mat4& toWorld,
                        std::vector<float>& cdf) {
    const MeshGeometry::Mesh& m = meshes.meshes[size_t(mesh)];
    const glm::dmat3 linear{glm::mat3(toWorld)};
    std::vector<double> running(m.triangleCount);
    double total = 0.0;
    for (uint32_t i = 0; i < m.triangleCount; ++i) {
        const gpu::GpuTriangle& t = meshes.triangles[m.firstTriangle + i];
        const glm::dvec3 e1 = linear * glm::dvec3(t.v1 - t.v0),
                         e2 = linear * glm::dvec3(t.v2 - t.v0);
        total += 0.5 * glm::length(glm::cross(e1, e2));
        running[i] = total;
    }
    for (uint32_t i = 0; i < m.triangleCount; ++i) {
        cdf.push_back(i + 1 == m.triangleCount ? 1.0f : float(running[i] / total));
    }
    return float(total);
}

}  // namespace

size_t GpuSceneData::Bytes() const {
    return shapes.size() * sizeof(gpu::GpuShape) + materials.size() * sizeof(gpu::GpuMaterial) +
           emitters.size() * sizeof(gpu::GpuEmitter) + topNodes.size() * sizeof(gpu::GpuBvhNode) +
           topShapes.size() * sizeof(uint32_t) + emitterCdf.size() * sizeof(float) +
           shapeMotion.size() * sizeof(gpu::GpuShapeMotion) +
           (HasMotion() ? sizeof(cameraMotion) : 0) + (meshes ? meshes->Bytes() : 0);
}

GpuSceneData BuildGpuScene(const Scene& scene, int frame, MotionBlur motion) {
    return BuildGpuScene(scene, frame, LoadSceneMeshes(scene), motion);
}

GpuSceneData BuildGpuScene(const Scene& scene, int frame,
                           std::shared_ptr<const MeshGeometry> meshes, MotionBlur motion) {
    GpuSceneData data;
    // The shutter closes at the next camera frame; the last frame has none and stays sharp.
    const int close = frame + 1 < int(scene.camera.frames.size()) ? frame + 1 : frame;
    const bool always = motion == MotionBlur::Always;
    std::vector<gpu::GpuShapeMotion> shapeMotion;
    bool anyMoves = false;
    data.origin = glm::dvec3(scene.camera.frames.at(size_t(frame)).eye);
    data.meshes = std::move(meshes);
    for (const Material& m : scene.materials)
        data.materials.push_back(ResolveMaterial(m));

    std::vector<float> power;
    std::vector<Bounds3> worldBounds;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& obj = scene.objects[i];
        const int mesh = obj.type == ShapeType::Mesh ? data.meshes->objectMesh.at(i) : -1;
        const glm::dmat4 toWorldExact = ObjectToWorldExact(obj.FrameAt(frame), data.origin);
        const glm::mat4 toWorld(toWorldExact);
        const uint32_t type =
            mesh >= 0 ? gpu::kShapeMesh
                      : (obj.type == ShapeType::Sphere ? gpu::kShapeSphere : gpu::kShapeCube);
        gpu::GpuShape shape{};
        SetRows(shape.toObject, glm::mat4(glm::inverse(toWorldExact)));
        SetRows(shape.toWorld, toWorld);
        const uint32_t root = mesh >= 0 ? data.meshes->meshes[size_t(mesh)].rootNode : 0u;
        shape.info = glm::uvec4(type, uint32_t(obj.material), gpu::kNoEmitter, root);
        SetWorldTest(toWorldExact, shape);
        worldBounds.push_back(ShapeWorldBounds(obj, toWorld, *data.meshes, mesh));
        if (motion != MotionBlur::Off) {
            const ObjectFrame& a = obj.FrameAt(frame);
            const ObjectFrame& b = obj.FrameAt(close);
            gpu::GpuShapeMotion m{};
            if (always || !SameFrame(a, b)) {
                m = ShapeMotion(a, b, data.origin);
                worldBounds.back() = SweptBounds(obj, a, b, data.origin, *data.meshes, mesh);
                anyMoves = true;
            }
            shapeMotion.push_back(m);
        }

        const Material& mat = scene.materials[obj.material];
        if (mat.IsEmitter()) {
            const glm::mat3 linear(toWorld);
            gpu::GpuEmitter em{};
            em.info = glm::uvec4(uint32_t(i), type, 0u, 0u);
            float area = 0.0f;
            if (type == gpu::kShapeMesh) {
                const MeshGeometry::Mesh& m = data.meshes->meshes[size_t(mesh)];
                em.info = glm::uvec4(uint32_t(i), type, m.firstTriangle, m.triangleCount);
                em.faceCdf0.x = std::bit_cast<float>(uint32_t(data.emitterCdf.size()));
                area = AppendTriangleCdf(*data.meshes, mesh, toWorld, data.emitterCdf);
                em.faceCdf1.z = area;
            } else if (type == gpu::kShapeCube) {
                float faces[6];
                for (int f = 0; f < 6; ++f) {
                    glm::vec3 n(0.0f);
                    n[f / 2] = (f & 1) ? 1.0f : -1.0f;
                    faces[f] = MappedArea(linear, n);
                    area += faces[f];
                }
                float cdf[6], running = 0.0f;
                for (int f = 0; f < 6; ++f)
                    cdf[f] = (running += faces[f]) / area;
                em.faceCdf0 = glm::vec4(cdf[0], cdf[1], cdf[2], cdf[3]);
                em.faceCdf1 = glm::vec4(cdf[4], 1.0f, area, 0.0f);
            } else {
                // The shader needs |det M| for the point-wise Jacobian; the area weights selection.
                const glm::vec3 semiAxes(0.5f * glm::length(linear[0]),
                                         0.5f * glm::length(linear[1]),
                                         0.5f * glm::length(linear[2]));
                area = EllipsoidArea(semiAxes);
                em.faceCdf1 = glm::vec4(0.0f, 0.0f, std::abs(glm::determinant(linear)), 0.0f);
            }
            shape.info.z = uint32_t(data.emitters.size());
            power.push_back(area * Luminance(glm::vec3(data.materials[obj.material].emission)));
            // --light-sampling solid-angle weighs emitters by radiance times solid angle.
            em.selectCdf.y = Luminance(glm::vec3(data.materials[obj.material].emission));
            em.selectCdf.z = area;
            data.emitters.push_back(em);
        }
        data.shapes.push_back(shape);
    }

    if (motion != MotionBlur::Off) {
        data.cameraMotion = CameraMotion(scene.camera, frame, close, data.origin, always);
        if (anyMoves || data.cameraMotion.up[0].w != 0.0f)
            data.shapeMotion = std::move(shapeMotion);
    }

    // Choose emitters in proportion to their power (uniformly if none has any).
    float totalPower = 0.0f;
    for (float p : power)
        totalPower += p;
    float running = 0.0f;
    for (size_t e = 0; e < data.emitters.size(); ++e) {
        const float p = totalPower > 0.0f ? power[e] / totalPower : 1.0f / float(power.size());
        running += p;
        data.emitters[e].faceCdf1.w = p;
        data.emitters[e].selectCdf.x = e + 1 == data.emitters.size() ? 1.0f : running;
    }

    // Top level: the shapes' world bounds, so a ray visits only the shapes near it. A node
    // visit (two boxes, the stack) costs about four shape tests on lavapipe, so scenes of a
    // dozen shapes like the sample become one leaf: as fast as the plain loop over shapes.
    const Bvh top = BuildBvh(worldBounds, {.maxLeafSize = 16, .traversalCost = 4.0f});
    AppendGpuNodes(top, 0, 0, data.topNodes);
    data.topShapes = top.primitives;
    return data;
}

void FillCamera(const CameraBasis& b, int width, int height, gpu::GpuPushConstants& pc) {
    pc.eye = glm::vec4(b.eye, b.viewLength);
    pc.forward = glm::vec4(b.forward, b.tanHalfX);
    pc.right = glm::vec4(b.right, b.tanHalfY);
    pc.up = glm::vec4(b.up, b.lensRadius);
    pc.focusDistance = b.focusDistance;
    pc.width = uint32_t(width);
    pc.height = uint32_t(height);
}

}  // namespace aperture
