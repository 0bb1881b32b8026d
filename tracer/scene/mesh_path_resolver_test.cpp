// Where a scene's mesh is found when it is not where the scene says, in the documented order.
#include "tracer/scene/mesh_path_resolver.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tracer/util/test_folder.h"

namespace aperture {
namespace {

namespace fs = std::filesystem;

class MeshSearch : public ::testing::Test {
protected:
    void SetUp() override {
        // A folder of the test's own: CTest runs these cases as processes at once.
        root_ = testing::FreshTestFolder("aperture_mesh_search_");
        fs::create_directories(root_ / "scenes" / "meshes");
        fs::create_directories(root_ / "models");
        Touch(root_ / "scenes" / "beside.obj");
        Touch(root_ / "scenes" / "meshes" / "gem.obj");
        Touch(root_ / "models" / "bunny.obj");
        sceneDir_ = (root_ / "scenes").string();
    }
    void TearDown() override { fs::remove_all(root_); }
    static void Touch(const fs::path& p) { std::ofstream(p) << "v 0 0 0\n"; }
    std::string At(const std::string& rel) const { return (root_ / rel).generic_string(); }

    fs::path root_;
    std::string sceneDir_;
};

TEST_F(MeshSearch, AsWrittenFirst) {
    const MeshLookup l = FindMeshFile("meshes/gem.obj", sceneDir_);
    EXPECT_TRUE(l.found);
    EXPECT_EQ(l.path, At("scenes/meshes/gem.obj"));
    EXPECT_EQ(l.how, "");
    EXPECT_EQ(FindMeshFile("meshes\\gem.obj", sceneDir_).how, "");  // Windows separators
}

TEST_F(MeshSearch, BuildFolderRelativePathsFindTheSceneFolder) {
    // Written for a program run from build/, where ../scenes/ is the scene folder (which is
    // found as written); here the author's folder was called assets.
    EXPECT_EQ(FindMeshFile("../scenes/meshes/gem.obj", sceneDir_).how, "");
    const MeshLookup l = FindMeshFile("../assets/meshes/gem.obj", sceneDir_);
    EXPECT_TRUE(l.found);
    EXPECT_EQ(l.path, At("scenes/meshes/gem.obj"));
    EXPECT_EQ(l.how, "as meshes/gem.obj in the scene's folder");
}

TEST_F(MeshSearch, AnotherMachinesDrivePathByItsTrailingFolders) {
    const MeshLookup l =
        FindMeshFile("C:\\Users\\me\\Project3\\scenes\\meshes\\gem.obj", sceneDir_);
    EXPECT_TRUE(l.found);
    EXPECT_EQ(l.path, At("scenes/meshes/gem.obj"));
    EXPECT_EQ(l.how, "as scenes/meshes/gem.obj beside the scene's folder");
    // The drive path itself is never tried: it cannot be on this machine.
    for (const std::string& t : l.tried)
        EXPECT_EQ(t.find("C:"), std::string::npos) << t;
}

TEST_F(MeshSearch, ByBaseNameBesideTheSceneThenInMeshFolders) {
    const MeshLookup beside = FindMeshFile("D:/elsewhere/beside.obj", sceneDir_);
    EXPECT_EQ(beside.path, At("scenes/beside.obj"));
    EXPECT_EQ(beside.how, "by its base name beside the scene");
    const MeshLookup up = FindMeshFile("/obj/bunny.obj", sceneDir_);
    EXPECT_EQ(up.path, At("models/bunny.obj"));
    EXPECT_EQ(up.how, "by its base name in ../models/");
}

TEST_F(MeshSearch, NotFoundListsWhereItLooked) {
    const MeshLookup l = FindMeshFile("nothere.obj", sceneDir_);
    EXPECT_FALSE(l.found);
    EXPECT_EQ(l.path, At("scenes/nothere.obj"));
    EXPECT_EQ(l.tried.front(), At("scenes/nothere.obj"));
    EXPECT_EQ(DescribeMeshSearch(l).rfind("'" + At("scenes/nothere.obj") + "' and ", 0), 0u);
}

TEST(MeshExtensions, ObjGltfGlbInAnyCase) {
    EXPECT_TRUE(HasMeshExtension("a.OBJ"));
    EXPECT_TRUE(HasMeshExtension("dir/a.gltf"));
    EXPECT_TRUE(HasMeshExtension("a.GLB"));
    EXPECT_FALSE(HasMeshExtension(".obj"));
    EXPECT_FALSE(HasMeshExtension("a.fbx"));
}

}  // namespace
}  // namespace aperture
