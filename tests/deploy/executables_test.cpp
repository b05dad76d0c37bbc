// Where the launcher finds the service executables: beside itself (installed), or in the
// build tree (services/<name>/trustfly-<name> under the build directory).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "tf/deploy/executables.hpp"

namespace {

namespace fs = std::filesystem;

struct TempTree {
  TempTree() : root(fs::temp_directory_path() / ("tf-deploy-exe-" + std::to_string(::getpid()))) {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~TempTree() { fs::remove_all(root); }
  void make_executable(const fs::path& rel, bool exec = true) const {
    fs::create_directories((root / rel).parent_path());
    std::ofstream(root / rel) << "#!/bin/sh\n";
    ::chmod((root / rel).c_str(), exec ? 0755 : 0644);
  }
  fs::path root;
};

TEST(Executables, KnownNamesIncludeTheLearner) {
  EXPECT_TRUE(tf::deploy::is_known_executable("trustfly-plant"));
  EXPECT_TRUE(tf::deploy::is_known_executable("trustfly-learner"));
  EXPECT_TRUE(tf::deploy::is_known_executable("trustfly-viewer"));
  EXPECT_FALSE(tf::deploy::is_known_executable("trustfly"));
  EXPECT_FALSE(tf::deploy::is_known_executable("/bin/sh"));
}

TEST(Executables, CandidatesAreInstalledDirThenBuildTree) {
  const auto c = tf::deploy::executable_candidates("trustfly-plant", "/b/services/trustfly/trustfly");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], fs::path("/b/services/trustfly/trustfly-plant"));
  EXPECT_EQ(c[1], fs::path("/b/services/plant/trustfly-plant"));
  EXPECT_THROW(tf::deploy::executable_candidates("bash", "/usr/bin/trustfly"), std::invalid_argument);
}

TEST(Executables, FindsTheBuildTreeBinary) {
  TempTree t;
  t.make_executable("services/trustfly/trustfly");
  t.make_executable("services/controller/trustfly-controller");
  EXPECT_EQ(tf::deploy::find_executable("trustfly-controller", t.root / "services/trustfly/trustfly"),
            t.root / "services/controller/trustfly-controller");
}

TEST(Executables, FindsTheInstalledBinaryFirst) {
  TempTree t;
  t.make_executable("bin/trustfly");
  t.make_executable("bin/trustfly-plant");
  EXPECT_EQ(tf::deploy::find_executable("trustfly-plant", t.root / "bin/trustfly"), t.root / "bin/trustfly-plant");
}

TEST(Executables, MissingOrNotExecutableIsAClearError) {
  TempTree t;
  t.make_executable("services/trustfly/trustfly");
  t.make_executable("services/plant/trustfly-plant", /*exec=*/false);
  try {
    tf::deploy::find_executable("trustfly-plant", t.root / "services/trustfly/trustfly");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot find the service executable 'trustfly-plant'"), std::string::npos) << what;
    EXPECT_NE(what.find((t.root / "services/plant/trustfly-plant").string()), std::string::npos) << what;
    EXPECT_NE(what.find((t.root / "services/trustfly/trustfly-plant").string()), std::string::npos) << what;
  }
}

}  // namespace
