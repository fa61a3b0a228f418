// PathPolicy (core/path_policy.hpp): which roots a load gets and which named paths it refuses,
// on real folders and symbolic links in a temporary directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/path_policy.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;
using eclat::PathPolicy;

namespace {

class PathPolicyTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("eclat-path-policy-" + std::to_string(::getpid())) /
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "proj" / ".git");
        fs::create_directories(dir_ / "proj" / "models" / "deep");
        fs::create_directories(dir_ / "proj" / "textures");
        fs::create_directories(dir_ / "outside");
        fs::create_directories(dir_ / "proj2");
        std::ofstream(dir_ / "outside" / "secret.bin") << "x";
        std::ofstream(dir_ / "proj" / "models" / "m.gltf") << "{}";
        eclat::set_allowed_paths({});
    }
    void TearDown() override {
        eclat::set_allowed_paths({});
        fs::remove_all(dir_);
    }
    fs::path dir_;
};

TEST_F(PathPolicyTest, ProjectRootIsTheNearestAncestorWithGitOrScenes) {
    EXPECT_EQ(eclat::project_root(dir_ / "proj" / "models" / "deep" / "x.gltf"), dir_ / "proj");
    fs::create_directories(dir_ / "proj" / "models" / "scenes");
    EXPECT_EQ(eclat::project_root(dir_ / "proj" / "models" / "deep" / "x.gltf"), dir_ / "proj" / "models");
    // No marker anywhere above: the file's own folder.
    EXPECT_EQ(eclat::project_root(dir_ / "outside" / "secret.bin"), dir_ / "outside");
}

TEST_F(PathPolicyTest, RelativePathsInsideTheProjectResolveAsBefore) {
    const PathPolicy p = PathPolicy::for_file(dir_ / "proj" / "models" / "m.gltf");
    auto r = p.resolve(dir_ / "proj" / "models", "../textures/a.png");
    EXPECT_EQ(r.refusal, "");
    EXPECT_EQ(r.path, dir_ / "proj" / "textures" / "a.png");
    EXPECT_EQ(p.resolve(dir_ / "proj" / "models", "deep/../x.bin").refusal, "");
}

TEST_F(PathPolicyTest, EscapesAreRefusedNamingThePath) {
    const PathPolicy p = PathPolicy::for_file(dir_ / "proj" / "models" / "m.gltf");
    const fs::path base = dir_ / "proj" / "models";
    auto up = p.resolve(base, "../../outside/secret.bin");
    EXPECT_NE(up.refusal.find("'../../outside/secret.bin' resolves to " + (dir_ / "outside" / "secret.bin").string() +
                              ", outside the allowed roots ("),
              std::string::npos)
        << up.refusal;
    EXPECT_NE(up.refusal.find((dir_ / "proj").string()), std::string::npos) << "the roots are listed";
    EXPECT_NE(up.refusal.find("--allow-path DIR"), std::string::npos);
    EXPECT_NE(p.resolve(base, (dir_ / "proj" / "models" / "m.gltf").string()).refusal.find("is an absolute path"),
              std::string::npos)
        << "absolute even inside the project";
    EXPECT_NE(p.resolve(base, "file:///etc/hostname").refusal.find("URI scheme 'file:'"), std::string::npos);
    EXPECT_NE(p.resolve(base, "HTTPS://x/y").refusal.find("URI scheme 'https:'"), std::string::npos);
    // A sibling sharing the root's name as a prefix is not inside it.
    EXPECT_NE(p.resolve(base, "../../proj2/a.bin").refusal.find("resolves to"), std::string::npos);
}

TEST_F(PathPolicyTest, SymbolicLinksThatLeaveTheRootAreRefused) {
    fs::create_symlink(dir_ / "outside" / "secret.bin", dir_ / "proj" / "models" / "link.bin");
    fs::create_directory_symlink(dir_ / "outside", dir_ / "proj" / "models" / "out");
    fs::create_symlink(dir_ / "proj" / "textures", dir_ / "proj" / "models" / "tex");  // stays inside: fine
    const PathPolicy p = PathPolicy::for_file(dir_ / "proj" / "models" / "m.gltf");
    const fs::path base = dir_ / "proj" / "models";
    EXPECT_NE(
        p.resolve(base, "link.bin").refusal.find("through a symbolic link to " + (dir_ / "outside" / "secret.bin").string()),
        std::string::npos);
    EXPECT_NE(p.resolve(base, "out/secret.bin").refusal.find("through a symbolic link"), std::string::npos);
    EXPECT_NE(p.resolve(base, "out/not-there.bin").refusal.find("through a symbolic link"), std::string::npos);
    EXPECT_EQ(p.resolve(base, "tex/a.png").refusal, "");
    EXPECT_FALSE(p.allows(base / "link.bin"));
    EXPECT_TRUE(p.allows(base / "m.gltf"));
}

TEST_F(PathPolicyTest, AllowPathAddsExactlyThatFolder) {
    fs::create_directories(dir_ / "shared");
    fs::create_directories(dir_ / "shared2");
    eclat::set_allowed_paths({(dir_ / "shared").string()});
    const PathPolicy p = PathPolicy::for_file(dir_ / "proj" / "models" / "m.gltf");
    EXPECT_EQ(p.resolve(dir_ / "proj" / "models", "../../shared/a.bin").refusal, "");
    EXPECT_NE(p.resolve(dir_ / "proj" / "models", "../../shared2/a.bin").refusal, "");
    // A file inside an allowed folder gets no project root of its own above that folder (here
    // its nearest marker would be dir_, holding both proj/ and shared/).
    fs::create_directories(dir_ / "scenes");
    const PathPolicy q = PathPolicy::for_file(dir_ / "shared" / "m.gltf");
    EXPECT_NE(q.resolve(dir_ / "shared", "../proj/models/m.gltf").refusal, "");
    EXPECT_THROW(eclat::set_allowed_paths({(dir_ / "nope").string()}), eclat::Error);
}

TEST_F(PathPolicyTest, EclatShadersAndPassGraphsAreAlwaysAllowed) {
    const PathPolicy p = PathPolicy::for_file(dir_ / "proj" / "models" / "m.gltf");
    EXPECT_TRUE(p.allows(eclat::data_directory() / "shaders" / "phong.vert"));
    EXPECT_TRUE(p.allows(eclat::data_directory() / "scenes" / "pipelines" / "forward.json"));
}

TEST(UriScheme, FollowsRfc3986) {
    EXPECT_EQ(eclat::uri_scheme("http://a/b"), "http");
    EXPECT_EQ(eclat::uri_scheme("File:///x"), "file");
    EXPECT_EQ(eclat::uri_scheme("data:application/octet-stream;base64,AA=="), "data");
    EXPECT_EQ(eclat::uri_scheme("textures/a:b.png"), "") << "a colon after a slash is part of a path";
    EXPECT_EQ(eclat::uri_scheme("a.png"), "");
    EXPECT_EQ(eclat::uri_scheme("1http://x"), "") << "a scheme starts with a letter";
}

}  // namespace
