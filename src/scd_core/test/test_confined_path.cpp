// confinePath: caller-given paths stay inside the configured directory (as scd_common.paths).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scd_core/confined_path.h"

namespace fs = std::filesystem;
using spatial_change_detection::confinePath;
using spatial_change_detection::defaultConfinementDir;
using spatial_change_detection::PathError;

class ConfinedPath : public ::testing::Test
{
protected:
  void SetUp() override
  {
    base_ = fs::temp_directory_path() / ("scd_confined_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
    fs::create_directories(root() / "sub");
    fs::create_directories(base_ / "outside");
    std::ofstream(base_ / "outside" / "secret.ot") << "x";
  }
  void TearDown() override { fs::remove_all(base_); }
  fs::path root() const { return base_ / "allowed"; }
  std::string in(const std::string& name) const { return (root() / name).string(); }
  fs::path base_;
};

TEST_F(ConfinedPath, RelativeAndAbsolutePathsInsideAreAccepted)
{
  EXPECT_EQ(confinePath("map.ot", root()), in("map.ot"));
  EXPECT_EQ(confinePath("sub/map.bt", root()), in("sub/map.bt"));
  EXPECT_EQ(confinePath("./map.ot", root()), in("map.ot"));
  EXPECT_EQ(confinePath(in("sub/a.ot"), root()), in("sub/a.ot"));
  EXPECT_EQ(confinePath("map.ot", root().string() + "/"), in("map.ot"));
}

TEST_F(ConfinedPath, DotDotIsRefusedEvenWhenItWouldStayInside)
{
  for (const char* p : { "../outside/secret.ot", "sub/../../outside/x.ot", "sub/../map.ot", ".." })
  {
    try
    {
      confinePath(p, root());
      ADD_FAILURE() << p << " was accepted";
    }
    catch (const PathError& e)
    {
      EXPECT_NE(std::string(e.what()).find("'..'"), std::string::npos) << e.what();
    }
  }
}

TEST_F(ConfinedPath, AbsolutePathsOutsideAreRefused)
{
  for (const std::string p : { std::string("/etc/passwd"), (base_ / "outside" / "secret.ot").string(),
                               (base_ / "allowedX.ot").string(), std::string("/") })
    EXPECT_THROW(confinePath(p, root()), PathError) << p;
}

TEST_F(ConfinedPath, SymlinksThatLeadOutAreRefused)
{
  fs::create_symlink(base_ / "outside" / "secret.ot", root() / "file_link.ot");
  fs::create_symlink(base_ / "outside", root() / "dir_link");
  fs::create_symlink(base_ / "outside" / "new.ot", root() / "dangling.ot");  // a save would create it
  fs::create_symlink("../outside/new.ot", root() / "relative_out.ot");
  for (const char* p : { "file_link.ot", "dir_link/secret.ot", "dir_link/new.ot", "dangling.ot", "relative_out.ot" })
  {
    try
    {
      confinePath(p, root());
      ADD_FAILURE() << p << " was accepted";
    }
    catch (const PathError& e)
    {
      EXPECT_NE(std::string(e.what()).find("outside the allowed directory"), std::string::npos) << e.what();
    }
  }
}

TEST_F(ConfinedPath, SymlinksInsideAndASymlinkedRootAreAccepted)
{
  fs::create_symlink("sub/target.ot", root() / "inner_link.ot");
  EXPECT_EQ(confinePath("inner_link.ot", root()), in("sub/target.ot"));
  fs::create_symlink(root(), base_ / "root_link");
  EXPECT_EQ(confinePath((base_ / "root_link" / "a.ot").string(), (base_ / "root_link").string()), in("a.ot"));
}

TEST_F(ConfinedPath, EmptyNulTheDirectoryItselfAndLinkLoopsAreRefused)
{
  EXPECT_THROW(confinePath("", root()), PathError);
  EXPECT_THROW(confinePath(".", root()), PathError);
  EXPECT_THROW(confinePath(std::string("a\0b.ot", 6), root()), PathError);
  EXPECT_THROW(confinePath("a.ot", ""), PathError);
  fs::create_symlink("loop_b", root() / "loop_a");
  fs::create_symlink("loop_a", root() / "loop_b");
  EXPECT_THROW(confinePath("loop_a", root()), PathError);
}

TEST(ConfinementDir, IsTheDefaultFilesDirectoryUnlessSet)
{
  EXPECT_EQ(defaultConfinementDir("/data/maps/", "/x/y.ot"), "/data/maps/");
  EXPECT_EQ(defaultConfinementDir("", "/x/y.ot"), "/x");
  EXPECT_EQ(defaultConfinementDir("", "y.ot"), fs::current_path().string());
}
