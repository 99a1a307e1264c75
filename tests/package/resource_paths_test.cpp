// Run-time lookup of the shipped data files (app/config/resource_paths.h): the build tree's
// share/cranelab, $CRANELAB_DATA_DIR, the order of the candidates, and (run from an installed
// tree by install_tree_test.sh) the installed layout bin/ -> share/cranelab.
#include "config/resource_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <QCoreApplication>

namespace fs = std::filesystem;
using cranelab::config::dataDirectoryCandidates;
using cranelab::config::executableDirectory;
using cranelab::config::findDataDirectory;
using cranelab::config::shippedDataDirectory;
using cranelab::config::shippedFile;

namespace {

// Sets (or unsets, with nullopt) an environment variable for the scope of one test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A fresh directory under the system's temporary directory, removed at the end of the test.
class TempTree {
 public:
  TempTree() {
    root_ = fs::temp_directory_path() /
            ("cranelab-resource-paths-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  ~TempTree() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  TempTree(const TempTree&) = delete;
  TempTree& operator=(const TempTree&) = delete;

  fs::path dir(const std::string& rel) const {
    fs::create_directories(root_ / rel);
    return fs::canonical(root_ / rel);
  }
  void file(const std::string& rel) const {
    fs::create_directories((root_ / rel).parent_path());
    std::ofstream(root_ / rel) << "{}\n";
  }
  fs::path root() const { return fs::canonical(root_); }

 private:
  fs::path root_;
};

std::string buildTreeData() {
  return fs::weakly_canonical(CRANELAB_BINARY_DIR "/share/cranelab").string();
}

}  // namespace

TEST(ResourcePaths, ExecutableDirectoryIsThisTestsDirectory) {
  const std::string expected = fs::canonical(CRANELAB_TEST_EXE_DIR).string();
  EXPECT_EQ(fs::canonical(executableDirectory()).string(), expected) << "from /proc/self/exe";
  int argc = 1;
  char name[] = "resource_paths_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  EXPECT_EQ(fs::canonical(executableDirectory()).string(), expected)
      << "from QCoreApplication::applicationDirPath()";
}

TEST(ResourcePaths, BuildTreeFindsTheShippedFiles) {
  ScopedEnv env("CRANELAB_DATA_DIR", std::nullopt);
  ASSERT_TRUE(fs::is_directory(CRANELAB_BINARY_DIR "/share/cranelab"))
      << "the build did not copy resources/ to " CRANELAB_BINARY_DIR "/share/cranelab";
  EXPECT_EQ(shippedDataDirectory(), buildTreeData());

  const std::string params = shippedFile("params/inteco-tower-crane.json");
  EXPECT_EQ(params, buildTreeData() + "/params/inteco-tower-crane.json");
  EXPECT_TRUE(fs::is_regular_file(params)) << params;
  const std::string gains = shippedFile("gains/ismc-default.json");
  EXPECT_EQ(gains, buildTreeData() + "/gains/ismc-default.json");
  EXPECT_TRUE(fs::is_regular_file(gains)) << gains;
  EXPECT_FALSE(shippedFile("gains/smc-default.json").empty());

  EXPECT_EQ(shippedFile("params/no-such-crane.json"), "");
}

TEST(ResourcePaths, BuildTreeCopyIsTheSourceResources) {
  for (const char* rel : {"params/inteco-tower-crane.json", "gains/ismc-default.json"}) {
    std::ifstream a(std::string(CRANELAB_SOURCE_DIR "/resources/") + rel);
    std::ifstream b(buildTreeData() + "/" + rel);
    const std::string source((std::istreambuf_iterator<char>(a)), {});
    const std::string copy((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(source.empty()) << rel;
    EXPECT_EQ(copy, source) << rel << ": the build tree's copy is stale";
  }
}

TEST(ResourcePaths, EnvironmentVariableOverrides) {
  TempTree tree;
  tree.file("data/params/lab-b.json");
  ScopedEnv env("CRANELAB_DATA_DIR", tree.root().string() + "/data");
  EXPECT_EQ(shippedDataDirectory(), (tree.root() / "data").string());
  EXPECT_EQ(shippedFile("params/lab-b.json"), (tree.root() / "data/params/lab-b.json").string());
  // Only the overriding directory is looked in, not the build tree's as well.
  EXPECT_EQ(shippedFile("params/inteco-tower-crane.json"), "");
}

TEST(ResourcePaths, EnvironmentVariableNamingNoDirectoryFallsBack) {
  TempTree tree;
  ScopedEnv env("CRANELAB_DATA_DIR", (tree.root() / "missing").string());
  EXPECT_EQ(shippedDataDirectory(), buildTreeData());
  ScopedEnv empty("CRANELAB_DATA_DIR", "");
  EXPECT_EQ(shippedDataDirectory(), buildTreeData());
}

TEST(ResourcePaths, CandidatesInOrder) {
  const auto c = dataDirectoryCandidates("/opt/data", "/usr/bin");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], "/opt/data");
  EXPECT_EQ(fs::path(c[1]).lexically_normal(), "/usr/share/cranelab");
  EXPECT_EQ(fs::path(c[2]).lexically_normal(), "/share/cranelab");
  EXPECT_EQ(dataDirectoryCandidates("", "/usr/bin").size(), 2u);
  EXPECT_TRUE(dataDirectoryCandidates("", "").empty());
}

TEST(ResourcePaths, InstalledLayoutAndBuildLayout) {
  TempTree tree;
  // An installed prefix: PREFIX/bin/cranelab -> PREFIX/share/cranelab.
  const fs::path share = tree.dir("usr/share/cranelab");
  EXPECT_EQ(findDataDirectory("", tree.dir("usr/bin").string()), share.string());
  // A build tree two levels down: BUILD/tests/package -> BUILD/share/cranelab.
  const fs::path build_share = tree.dir("build/share/cranelab");
  EXPECT_EQ(findDataDirectory("", tree.dir("build/tests/package").string()), build_share.string());
  // ../share wins over ../../share when both exist.
  const fs::path near = tree.dir("build/tests/share/cranelab");
  EXPECT_EQ(findDataDirectory("", tree.dir("build/tests/package").string()), near.string());
  // A file named like the directory does not count.
  tree.file("opt/share/cranelab");
  EXPECT_EQ(findDataDirectory("", tree.dir("opt/bin").string()), "");
  EXPECT_EQ(findDataDirectory((tree.root() / "nowhere").string(), tree.dir("opt/bin").string()),
            "");
}

// Run by tests/package/install_tree_test.sh from a copy of this executable in an installed
// PREFIX/bin, with CRANELAB_EXPECT_DATA_DIR=PREFIX/share/cranelab; skipped otherwise.
TEST(InstalledTree, FindsItsShareCranelab) {
  const char* expected = std::getenv("CRANELAB_EXPECT_DATA_DIR");
  if (expected == nullptr) GTEST_SKIP() << "only run from an installed tree";
  ScopedEnv env("CRANELAB_DATA_DIR", std::nullopt);
  EXPECT_EQ(shippedDataDirectory(), fs::canonical(expected).string());
  EXPECT_FALSE(shippedFile("params/inteco-tower-crane.json").empty());
  EXPECT_FALSE(shippedFile("gains/ismc-default.json").empty());
  EXPECT_FALSE(shippedFile("gains/smc-default.json").empty());
}
