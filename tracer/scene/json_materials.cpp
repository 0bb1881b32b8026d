// The JSON edition's materials: the base code's three TYPEs and the students' common additions
// (docs/scene-editions.md, "JSON materials", has the table and the evidence).
#include <cmath>
#include <cstdio>

#include "tracer/scene/json_reader_context.h"

namespace aperture {
namespace {

enum class Family { Diffuse, Emitting, Mirror, Glass, Unknown };

std::string Lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return out;
}

struct TypeSpelling {
    const char* lower;
    Family family;
    const char* base;  // the base code's spelling when it has this type, else nullptr
};

// Lower-case spellings. The base reads only Diffuse, Emitting and Specular (case-sensitive);
// the rest are what the students' forks read (reference counts in docs/scene-editions.md).
constexpr TypeSpelling kTypes[] = {
    {"diffuse", Family::Diffuse, "Diffuse"},      {"lambertian", Family::Diffuse, nullptr},
    {"emitting", Family::Emitting, "Emitting"},   {"emissive", Family::Emitting, nullptr},
    {"light", Family::Emitting, nullptr},         {"specular", Family::Mirror, "Specular"},
    {"mirror", Family::Mirror, nullptr},          {"reflective", Family::Mirror, nullptr},
    {"reflect", Family::Mirror, nullptr},         {"purereflection", Family::Mirror, nullptr},
    {"perfectspecular", Family::Mirror, nullptr}, {"refractive", Family::Glass, nullptr},
    {"transmissive", Family::Glass, nullptr},     {"glass", Family::Glass, nullptr},
    {"dielectric", Family::Glass, nullptr},       {"refract", Family::Glass, nullptr},
    {"refraction", Family::Glass, nullptr},       {"transparent", Family::Glass, nullptr},
    {"puretransmission", Family::Glass, nullptr}, {"fresnelspecular", Family::Glass, nullptr},
};

const char* FamilyText(Family f) {
    switch (f) {
        case Family::Diffuse:
            return "diffuse RGB";
        case Family::Emitting:
            return "a light (RGB x EMITTANCE)";
        case Family::Mirror:
            return "a mirror tinted RGB (REFL 1)";
        case Family::Glass:
            return "glass (REFR 1, tinted RGB)";
        case Family::Unknown:
            break;
    }
    return "diffuse RGB";
}

bool In(std::string_view key, std::initializer_list<const char*> list) {
    for (const char* k : list)
        if (key == k)
            return true;
    return false;
}

}  // namespace

Material ReadJsonMaterial(JsonReadContext& cx, const nlohmann::json& value,
                          const std::string& pointer, const std::string& name) {
    Material m;
    m.loc = cx.Loc(pointer);
    const std::string where = "material " + Quoted(name);
    if (!value.is_object())
        cx.Error(pointer, where + " is not a JSON object");

    Family family = Family::Unknown;
    const std::string typePointer = JsonPointerChild(pointer, "TYPE");
    if (!value.contains("TYPE")) {
        family = value.contains("EMITTANCE") ? Family::Emitting : Family::Diffuse;
        cx.Tolerate(pointer, where + " has no TYPE",
                    std::string("read as ") + FamilyText(family) +
                        (family == Family::Emitting ? " (it has an EMITTANCE)" : ""),
                    {"no-type", "materials without a TYPE read by their keys"});
    } else if (!value["TYPE"].is_string()) {
        cx.Error(typePointer, "TYPE of " + where + " is not a string");
    } else {
        const std::string type = value["TYPE"].get<std::string>();
        const std::string lower = Lower(type);
        for (const TypeSpelling& t : kTypes)
            if (lower == t.lower) {
                family = t.family;
                if (t.base && type != t.base)
                    cx.Tolerate(typePointer,
                                "TYPE " + Quoted(type) + " of " + where + " is not " +
                                    Quoted(t.base) + " (the base code's TYPEs are case-sensitive)",
                                std::string("read as ") + t.base);
                else if (!t.base)
                    cx.Note(typePointer, "TYPE " + Quoted(type) + " (a fork's type) read as " +
                                             FamilyText(family));
            }
        if (family == Family::Unknown) {
            family = Family::Diffuse;
            cx.Tolerate(typePointer,
                        "unknown TYPE " + Quoted(type) + " of " + where +
                            " (expected Diffuse, Emitting, Specular or a glass type such as "
                            "Refractive)",
                        "read as diffuse RGB (the base code made it black)",
                        {"type:" + lower, "TYPE " + Quoted(type) + " read as diffuse"});
        }
    }

    glm::vec3 rgb(0.5f);
    const std::string rgbPointer = JsonPointerChild(pointer, "RGB");
    if (!value.contains("RGB")) {
        cx.Tolerate(pointer, where + " has no RGB", "read as 0.5 0.5 0.5");
    } else if (value["RGB"].is_string()) {
        cx.Tolerate(rgbPointer, "RGB of " + where + " names a texture (Aperture has none)",
                    "read as 0.5 0.5 0.5, mid grey", {"texture", "textures read as mid grey"});
    } else {
        rgb = cx.Vec3(value["RGB"], rgbPointer, "RGB of " + where);
        for (int k = 0; k < 3; ++k)
            if (rgb[k] < 0.0f) {
                cx.Tolerate(rgbPointer, "negative RGB value in " + where + " (expected >= 0)",
                            "clamped to 0");
                rgb[k] = 0.0f;
            }
    }
    m.rgb = rgb;
    m.specRgb = rgb;

    float roughness = 0.0f;
    float refractFraction = -1.0f, reflectFraction = -1.0f;  // the forks' fraction keys
    for (const auto& [key, v] : value.items()) {
        const std::string keyPointer = JsonPointerChild(pointer, key);
        if (key == "TYPE" || key == "RGB")
            continue;
        if (key == "EMITTANCE") {
            m.emittance = float(cx.Number(v, keyPointer, "EMITTANCE of " + where));
            if (m.emittance < 0.0f) {
                cx.Tolerate(keyPointer, "negative EMITTANCE in " + where, "clamped to 0");
                m.emittance = 0.0f;
            }
        } else if (In(key, {"REFRACTIVE", "TRANSMISSION", "TRANSMISSIVE", "TRANSPARENCY",
                            "HAS_REFRACTIVE", "HASREFRACTIVE"})) {
            // Fractions (or 0/1 flags) of glass, like the text editions' REFR (two or more
            // forks each).
            refractFraction = float(cx.Number(v, keyPointer, key + " of " + where));
            cx.Note(keyPointer, "read " + Quoted(key) + " as REFR, the fraction that is glass");
        } else if (In(key, {"REFLECTIVE", "HASREFLECTIVE"})) {
            reflectFraction = float(cx.Number(v, keyPointer, key + " of " + where));
            cx.Note(keyPointer, "read " + Quoted(key) + " as REFL, the fraction that is mirror");
        } else if (key == "ROUGHNESS") {
            roughness = float(cx.Number(v, keyPointer, "ROUGHNESS of " + where));
        } else if (In(key, {"IOR", "ETA", "INDEXOFREFRACTION", "IOF", "REFRIOR"})) {
            // IOR is what 26 forks wrote; the others are single forks' spellings.
            m.ior = float(cx.Number(v, keyPointer, key + " of " + where));
            if (key != "IOR")
                cx.Note(keyPointer, "read " + Quoted(key) + " as the index of refraction (IOR)");
        } else if (In(key, {"TEXTURE",  // image files: Aperture has no textures "NORMALMAP",
                                        // "BUMP_MAP", "BUMP", "DIFFUSE", "NORMAL",
                            "METALLIC_ROUGHNESS"})) {
            cx.Warn(keyPointer,
                    Quoted(key) + " of " + where + " (a texture) is not supported; ignored",
                    {"texture-key", "texture keys ignored"});
        } else {
            cx.Warn(keyPointer, "unknown key " + Quoted(key) + " in " + where + "; ignored",
                    {"material-key:" + key, Quoted(key) + " in materials ignored"});
        }
    }

    switch (family) {
        case Family::Diffuse:
        case Family::Unknown:
            if (!value.contains("EMITTANCE"))
                m.emittance = 0.0f;
            break;
        case Family::Emitting:
            if (!value.contains("EMITTANCE"))
                cx.Tolerate(pointer, where + " is Emitting but has no EMITTANCE", "read as 1");
            if (!value.contains("EMITTANCE"))
                m.emittance = 1.0f;
            break;
        case Family::Mirror:
            if (roughness > 0.0f) {
                // Rough mirrors as a Phong lobe of the exponent that matches a Beckmann
                // roughness alpha: n = 2 / alpha^2 - 2 (Walter et al. 2007, eq. 30).
                const float exponent = 2.0f / (roughness * roughness) - 2.0f;
                char text[64];
                std::snprintf(text, sizeof text, "%g", exponent);
                cx.Warn(JsonPointerChild(pointer, "ROUGHNESS"),
                        "ROUGHNESS has no counterpart in the 2014 model; " + where +
                            (exponent > 0.0f ? " approximated by a Phong lobe of exponent " +
                                                   std::string(text) + " (n = 2 / r^2 - 2)"
                                             : std::string(" read as diffuse (roughness >= 1)")),
                        {"roughness", "ROUGHNESS approximated"});
                if (exponent > 0.0f) {
                    m.specExponent = exponent;
                    m.rgb = glm::vec3(0.0f);
                }
            } else {
                m.refl = 1.0f;
            }
            m.emittance = 0.0f;
            break;
        case Family::Glass:
            m.refr = 1.0f;
            if (m.ior <= 0.0f) {
                if (m.ior < 0.0f || value.contains("IOR"))
                    cx.Tolerate(pointer, "IOR of " + where + " must be > 0", "read as 1.5");
                else
                    cx.Note(pointer, where + " is glass without an IOR; 1.5, ordinary glass");
                m.ior = 1.5f;
            }
            m.emittance = 0.0f;
            break;
    }
    if (family != Family::Emitting && (refractFraction >= 0.0f || reflectFraction >= 0.0f)) {
        const auto clamp01 = [](float x) { return x < 0.0f ? 0.0f : x > 1.0f ? 1.0f : x; };
        if (refractFraction >= 0.0f)
            m.refr = clamp01(refractFraction);
        if (reflectFraction >= 0.0f)
            m.refl = clamp01(reflectFraction);
        if (m.refl + m.refr > 1.0f)  // the glass part first, as REFR 1 on a Specular means
            m.refl = 1.0f - m.refr;
        if (m.refr > 0.0f && m.ior <= 0.0f)
            m.ior = 1.5f;
        family = m.refr > 0.0f ? Family::Glass : family;
    }
    if (family != Family::Emitting && value.contains("EMITTANCE") && m.emittance > 0.0f)
        cx.Warn(JsonPointerChild(pointer, "EMITTANCE"),
                "EMITTANCE of " + where + " is ignored: only TYPE Emitting emits (as in the base)");
    if (family != Family::Emitting)
        m.emittance = 0.0f;
    if (family != Family::Glass)
        m.ior = 0.0f;
    return m;
}

}  // namespace aperture
