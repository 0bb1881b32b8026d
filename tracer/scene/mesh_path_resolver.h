// Where a scene's mesh file really is. Scene files name meshes relative to the folder their
// author's program ran in (`../scenes/teapot.obj` from build/), by an absolute Windows path of
// the author's machine (`C:\Users\...\data\diamond.obj`), or relative to the scene itself; the
// mesh usually sits beside the scene or in a folder near it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace aperture {

struct MeshLookup {
    bool found = false;
    std::string path;                // the file found (generic separators), else the first try
    std::string how;                 // for the note: "by its base name beside the scene"; "" when
                                     // found as written
    std::vector<std::string> tried;  // every candidate, in order
};

/// Looks for the mesh `written` (as the scene spells it) in this order:
///  1. as written: relative to `sceneDir` (absolute paths as they are), `\` read as `/`;
///  2. the written path's trailing parts (drive letter and leading `..` dropped), longest
///     first, relative to the scene's folder and to its parent: `C:\...\data\scenes\gem.obj`
///     finds `scenes/gem.obj` next to the scene's folder, `../scenes/gem.obj` finds
///     `gem.obj` in a scene folder called scenes;
///  3. its base name beside the scene and in the usual mesh folders (meshes, models, obj,
///     objs, data, resources, assets, scenes) of the scene's folder and of its parent.
MeshLookup FindMeshFile(std::string_view written, const std::string& sceneDir);

/// "'first candidate' and N more places near the scene (...)": for "not found" errors.
std::string DescribeMeshSearch(const MeshLookup& lookup);

/// `path` ends in .obj, .gltf or .glb (any case).
bool HasMeshExtension(std::string_view path);

}  // namespace aperture
