// writeOcTreeFile when the disk refuses: a full disk (a file-size limit cuts the write short, as a
// full file system does) and a read-only folder. The error names the reason; the old file stays.
#include <csignal>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/octree_io.h"

namespace scd = spatial_change_detection;

namespace
{
constexpr uid_t kNobody = 65534;

std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::unique_ptr<octomap::OcTree> bigTree()
{
  auto tree = scd_test::freeSpace(0.02, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  scd_test::fillBox(tree.get(), { 0.1, 0.1, 0.1 }, { 0.5, 0.5, 0.5 }, true);
  scd_test::finish(tree.get());
  return tree;
}

/** Runs writeOcTreeFile in a child (limits and uids must not leak into the test process);
 *  @return the child's error text, "" on success. */
std::string writeInChild(const octomap::OcTree& tree, const std::string& path, rlim_t limit_bytes, bool drop_root)
{
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0)
    return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    ::close(pipe_fd[0]);
    if (limit_bytes > 0)
    {
      std::signal(SIGXFSZ, SIG_IGN);  // so write() fails with EFBIG, as a full disk fails it with ENOSPC
      const rlimit lim{ limit_bytes, limit_bytes };
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    // Root ignores directory permissions; an unprivileged uid does not.
    if (drop_root && ::geteuid() == 0 && (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0))
      ::_exit(3);
    std::string error;
    const bool ok = scd::writeOcTreeFile(tree, path, &error);
    const std::string out = ok ? "" : (error.empty() ? "no error text" : error);
    if (!out.empty() && ::write(pipe_fd[1], out.data(), out.size()) < 0)
      ::_exit(4);
    ::_exit(ok ? 0 : 1);
  }
  ::close(pipe_fd[1]);
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fd[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) > 1)
    return "child failed with status " + std::to_string(status);
  return WEXITSTATUS(status) == 0 ? "" : text;
}

class OctreeWriteFaults : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = ::testing::TempDir() + "scd_write_faults_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    ::mkdir(dir_.c_str(), 0755);
    path_ = dir_ + "/map.bt";
    auto small = scd_test::freeSpace(0.1, { 0, 0, 0 }, { 0.2, 0.2, 0.2 });
    scd_test::finish(small.get());
    ASSERT_TRUE(scd::writeOcTreeFile(*small, path_));
    old_ = readAll(path_);
  }
  void TearDown() override
  {
    ::chmod(dir_.c_str(), 0755);
    std::remove(path_.c_str());
    ::rmdir(dir_.c_str());
  }
  /** The old file is there, byte for byte, and no temporary is left. */
  void expectOldFileOnly()
  {
    EXPECT_EQ(readAll(path_), old_);
    std::string error;
    EXPECT_TRUE(scd::readOcTreeFile(path_, &error)) << error;
    EXPECT_EQ(::rmdir(dir_.c_str()), -1);  // not empty: map.bt
    std::remove(path_.c_str());
    EXPECT_EQ(::rmdir(dir_.c_str()), 0) << "a temporary file was left in " << dir_;
    ::mkdir(dir_.c_str(), 0755);
  }
  std::string dir_, path_, old_;
};
}  // namespace

TEST_F(OctreeWriteFaults, DiskRefusingMoreBytesKeepsTheOldFile)
{
  auto tree = bigTree();
  std::ostringstream body;
  tree->writeBinaryConst(body);
  ASSERT_GT(body.str().size(), 2 * old_.size());
  // Room for half the new file: the write stops in the middle, as on a full disk.
  const std::string error = writeInChild(*tree, path_, body.str().size() / 2, false);
  ASSERT_FALSE(error.empty()) << "the write succeeded despite the limit";
  EXPECT_NE(error.find("cannot write octree file"), std::string::npos) << error;
  EXPECT_NE(error.find("too large"), std::string::npos) << "no system reason in: " << error;
  EXPECT_NE(error.find("old file is kept"), std::string::npos) << error;
  expectOldFileOnly();
}

TEST_F(OctreeWriteFaults, ReadOnlyFolderKeepsTheOldFile)
{
  // Root ignores the folder's mode: the writer runs as nobody, which owns the folder.
  if (::geteuid() == 0)
    ASSERT_EQ(::chown(dir_.c_str(), kNobody, kNobody), 0);
  ASSERT_EQ(::chmod(dir_.c_str(), 0555), 0);
  auto tree = bigTree();
  const std::string error = writeInChild(*tree, path_, 0, true);
  ASSERT_FALSE(error.empty()) << "the write into a read-only folder succeeded";
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  EXPECT_NE(error.find("old file is kept"), std::string::npos) << error;
  ::chmod(dir_.c_str(), 0755);
  EXPECT_EQ(readAll(path_), old_);
  EXPECT_EQ(writeInChild(*tree, path_, 0, true), "") << "the same writer fails in a writable folder";
}

TEST_F(OctreeWriteFaults, ANewFileIsCompleteAndReadableByOthers)
{
  auto tree = bigTree();
  ASSERT_EQ(writeInChild(*tree, path_, 0, false), "");
  struct stat st{};
  ASSERT_EQ(::stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  std::string error;
  auto back = scd::readOcTreeFile(path_, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->size(), tree->size());
}
