#include "converters/cis2014_writer.h"

#include <charconv>
#include <filesystem>
#include <sstream>

namespace aperture {
namespace {

// The shortest text that reads back as exactly this float (0.35, not 0.349999994).
std::string Num(float v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return ec == std::errc() ? std::string(text, end) : std::string("0");
}

std::string Vec(const glm::vec3& v) {
    return Num(v.x) + " " + Num(v.y) + " " + Num(v.z);
}

std::string MeshPath(const std::string& path, const std::string& outputDir) {
    namespace fs = std::filesystem;
    if (outputDir.empty())
        return path;
    const fs::path mesh(path), dir(outputDir);
    if (mesh.is_absolute() != dir.is_absolute())
        return fs::absolute(mesh).lexically_normal().generic_string();
    const fs::path relative = mesh.lexically_relative(dir);
    return relative.empty() ? path : relative.generic_string();
}

}  // namespace

std::string WriteCis2014(const Scene& scene, const Cis2014WriteOptions& options) {
    std::ostringstream out;
    out << "// " << (scene.path.empty() ? "A scene" : scene.path)
        << " as a 2014 scene file (aperture convert --to cis2014)\n\n";
    for (size_t m = 0; m < scene.materials.size(); ++m) {
        const Material& mat = scene.materials[m];
        out << "MATERIAL " << m << "\n"
            << "RGB         " << Vec(mat.rgb) << "\n"
            << "SPECEX      " << Num(mat.specExponent) << "\n"
            << "SPECRGB     " << Vec(mat.specRgb) << "\n"
            << "REFL        " << Num(mat.refl) << "\n"
            << "REFR        " << Num(mat.refr) << "\n"
            << "REFRIOR     " << Num(mat.ior) << "\n"
            << "SCATTER     " << Num(mat.scatter) << "\n"
            << "ABSCOEFF    " << Vec(mat.absCoeff) << "\n"
            << "RSCTCOEFF   " << Num(mat.rsctCoeff) << "\n"
            << "EMITTANCE   " << Num(mat.emittance) << "\n\n";
    }
    const Camera& c = scene.camera;
    out << "CAMERA\n"
        << "RES         " << c.width << " " << c.height << "\n"
        << "FOVY        " << Num(c.fovyDeg) << "\n"
        << "ITERATIONS  " << c.iterations << "\n";
    if (c.maxDepth > 0)
        out << "DEPTH       " << c.maxDepth << "\n";
    out << "FILE        " << c.file << "\n";
    for (size_t f = 0; f < c.frames.size(); ++f) {
        const CameraFrame& frame = c.frames[f];
        out << "frame " << f << "\n"
            << "EYE         " << Vec(frame.eye) << "\n"
            << "VIEW        " << Vec(frame.view) << "\n"
            << "UP          " << Vec(frame.up) << "\n";
        // Written only when set, so a pinhole file stays the plain 2014 form.
        if (frame.dof != 0.0f || frame.aperture != 0.0f)
            out << "DOF         " << Num(frame.dof) << "\n"
                << "APERATURE   " << Num(frame.aperture) << "\n";
    }
    out << "\n";
    for (size_t o = 0; o < scene.objects.size(); ++o) {
        const Object& obj = scene.objects[o];
        out << "OBJECT " << o << "\n";
        switch (obj.type) {
            case ShapeType::Cube:
                out << "cube\n";
                break;
            case ShapeType::Sphere:
                out << "sphere\n";
                break;
            case ShapeType::Mesh:
                out << MeshPath(obj.meshPath, options.outputDir) << "\n";
                break;
        }
        out << "material " << obj.material << "\n";
        for (size_t f = 0; f < obj.frames.size(); ++f) {
            const ObjectFrame& frame = obj.frames[f];
            out << "frame " << f << "\n"
                << "TRANS       " << Vec(frame.translate) << "\n"
                << "ROTAT       " << Vec(frame.rotateDeg) << "\n"
                << "SCALE       " << Vec(frame.scale) << "\n";
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace aperture
