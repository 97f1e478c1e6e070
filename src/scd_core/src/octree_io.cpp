#include "scd_core/octree_io.h"

#include "octree_body.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <octomap/AbstractOccupancyOcTree.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTreeStamped.h>

namespace spatial_change_detection
{
namespace
{
// Leaves live at depth 16 in every liboctomap tree; a node there cannot have children.
constexpr int kTreeDepth = 16;

void setError(std::string* error, const std::string& text)
{
  if (error)
    *error = text;
}

/// Walks a byte buffer without copying; every take() is bounds-checked.
class ByteReader
{
public:
  ByteReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  const unsigned char* take(std::size_t n)
  {
    if (size_ - pos_ < n)
      return nullptr;
    const auto* out = reinterpret_cast<const unsigned char*>(data_ + pos_);
    pos_ += n;
    return out;
  }
  bool atEnd() const { return pos_ == size_; }

private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

/// Binary format: 2 bytes per inner node, 2 bits per child (11 = has children), children in order.
bool walkBinaryNode(ByteReader& reader, int depth)
{
  const unsigned char* codes = reader.take(2);
  if (!codes)
    return false;
  for (int i = 0; i < 8; ++i)
  {
    const unsigned byte = codes[i / 4];
    const int bit = (i % 4) * 2;
    const bool inner = ((byte >> bit) & 1u) && ((byte >> (bit + 1)) & 1u);
    if (inner && (depth + 1 >= kTreeDepth || !walkBinaryNode(reader, depth + 1)))
      return false;
  }
  return true;
}

/// Full format: node payload, then one byte with a bit per existing child, children in order.
bool walkFullNode(ByteReader& reader, std::size_t node_bytes, int depth)
{
  if (!reader.take(node_bytes))
    return false;
  const unsigned char* children = reader.take(1);
  if (!children)
    return false;
  if (*children != 0 && depth >= kTreeDepth)
    return false;
  for (int i = 0; i < 8; ++i)
  {
    if (((*children >> i) & 1u) && !walkFullNode(reader, node_bytes, depth + 1))
      return false;
  }
  return true;
}

/// Bytes one node writes in the full format, per tree class (value + extra payload).
std::size_t fullNodeBytes(const std::string& id)
{
  static const std::map<std::string, std::size_t> sizes = {
    { "OcTree", sizeof(float) },
    { "OcTreeStamped", sizeof(float) },  // the timestamp is not serialised by liboctomap
    { "ColorOcTree", sizeof(float) + 3 },
  };
  const auto it = sizes.find(id);
  return it == sizes.end() ? 0 : it->second;
}

bool validateBody(const std::string& id, bool binary, const char* data, std::size_t size, std::string* error)
{
  if (size == 0)
  {
    setError(error, "empty tree data");
    return false;
  }
  ByteReader reader(data, size);
  const std::size_t node_bytes = fullNodeBytes(id);
  if (!binary && node_bytes == 0)
  {
    setError(error, "unsupported tree id '" + id + "' (known: OcTree, ColorOcTree, OcTreeStamped)");
    return false;
  }
  const bool ok = binary ? walkBinaryNode(reader, 0) : walkFullNode(reader, node_bytes, 0);
  if (!ok || !reader.atEnd())
  {
    setError(error, std::string("malformed ") + (binary ? "binary" : "full") + " data for '" + id + "' (" +
                        std::to_string(size) + " bytes: " + (ok ? "trailing bytes" : "truncated or too deep") + ")");
    return false;
  }
  return true;
}

/// Creates an empty tree of a registered class without liboctomap printing to stderr.
std::unique_ptr<octomap::AbstractOcTree> createEmptyTree(const std::string& id, double resolution, std::string* error)
{
  if (!(std::isfinite(resolution) && resolution > 0.0))
  {
    setError(error, "resolution must be finite and > 0, got " + std::to_string(resolution));
    return nullptr;
  }
  if (id != "OcTree" && fullNodeBytes(id) == 0)
  {
    setError(error, "unsupported tree id '" + id + "' (known: OcTree, ColorOcTree, OcTreeStamped)");
    return nullptr;
  }
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::createTree(id, resolution));
  if (!tree)
    setError(error, "liboctomap cannot create a tree of id '" + id + "'");
  return tree;
}

struct FileHeader
{
  bool binary = false;
  std::string id;
  double resolution = 0.0;
};

bool readHeader(std::istream& in, FileHeader* header, std::string* error)
{
  std::string line;
  std::getline(in, line);
  if (line.rfind("# Octomap OcTree binary file", 0) == 0)
    header->binary = true;
  else if (line.rfind("# Octomap OcTree file", 0) != 0)
  {
    setError(error, "not an OctoMap file (first line: '" + line.substr(0, 60) + "')");
    return false;
  }
  std::string token;
  while (in >> token)
  {
    if (token == "data")
    {
      std::getline(in, line);  // the rest of the "data" line; the body starts after it
      if (header->binary && header->id.empty())
        header->id = "OcTree";  // old .bt files have no id line
      return true;
    }
    if (token == "id")
      in >> header->id;
    else if (token == "res")
      in >> header->resolution;
    else
      std::getline(in, line);  // comments, "size N", unknown keys
  }
  setError(error, "OctoMap file header has no 'data' line");
  return false;
}
}  // namespace

/// A binary body of one record with every child unknown: the root alone. The binary format keeps
/// no state for the root itself (liboctomap reads it back as log-odds 0, "occupied", one leaf
/// 2^16 voxels wide), so such a body means that nothing is known.
bool isBareRootBinary(const char* data, std::size_t size)
{
  return size == 2 && data[0] == 0 && data[1] == 0;
}

bool checkTreeBody(const std::string& id, double resolution, bool binary, const char* data, std::size_t size,
                   std::string* error)
{
  return createEmptyTree(id, resolution, error) && validateBody(id, binary, data, size, error);
}

bool readOctreeFileBody(const std::string& path, OctreeFileBody* out, std::string* error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    setError(error, "cannot open '" + path + "'");
    return false;
  }
  FileHeader header;
  std::string reason;
  if (!readHeader(in, &header, &reason))
  {
    setError(error, path + ": " + reason);
    return false;
  }
  out->binary = header.binary;
  out->id = header.id;
  out->resolution = header.resolution;
  out->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

std::unique_ptr<octomap::AbstractOcTree> decodeTree(const std::string& id, double resolution, bool binary,
                                                    const char* data, std::size_t size, std::string* error)
{
  std::unique_ptr<octomap::AbstractOcTree> tree = createEmptyTree(id, resolution, error);
  if (!tree || !validateBody(id, binary, data, size, error))
    return nullptr;
  std::istringstream stream(std::string(data, size));
  if (binary)
  {
    auto* occupancy = dynamic_cast<octomap::AbstractOccupancyOcTree*>(tree.get());
    if (!occupancy)
    {
      setError(error, "tree id '" + id + "' has no occupancy; cannot read binary data");
      return nullptr;
    }
    if (!isBareRootBinary(data, size))
      occupancy->readBinaryData(stream);
  }
  else
  {
    tree->readData(stream);
  }
  return tree;
}

bool encodeTree(const octomap::AbstractOcTree& tree, bool binary, std::string* bytes, std::string* error)
{
  std::ostringstream stream;
  if (binary)
  {
    const auto* occupancy = dynamic_cast<const octomap::AbstractOccupancyOcTree*>(&tree);
    if (!occupancy)
    {
      setError(error, "tree id '" + tree.getTreeType() + "' has no occupancy; cannot write binary data");
      return false;
    }
    occupancy->writeBinaryData(stream);
  }
  else
  {
    tree.writeData(stream);
  }
  *bytes = stream.str();
  return true;
}

std::unique_ptr<octomap::OcTree> toOcTree(std::unique_ptr<octomap::AbstractOcTree> tree, std::string* error)
{
  if (!tree)
  {
    setError(error, "no tree");
    return nullptr;
  }
  if (auto* octree = dynamic_cast<octomap::OcTree*>(tree.get()))
  {
    tree.release();
    return std::unique_ptr<octomap::OcTree>(octree);
  }
  std::string bytes;
  if (!encodeTree(*tree, true, &bytes, error))
    return nullptr;
  auto octree = std::make_unique<octomap::OcTree>(tree->getResolution());
  if (!bytes.empty() && !isBareRootBinary(bytes.data(), bytes.size()))
  {
    std::istringstream stream(bytes);
    octree->readBinaryData(stream);
  }
  return octree;
}

std::unique_ptr<octomap::OcTree> readOcTreeFile(const std::string& path, std::string* error)
{
  OctreeFileBody body;
  if (!readOctreeFileBody(path, &body, error))
    return nullptr;
  std::string reason;
  auto tree = decodeTree(body.id, body.resolution, body.binary, body.data.data(), body.data.size(), &reason);
  auto octree = toOcTree(std::move(tree), nullptr);
  if (!octree)
    setError(error, path + ": " + reason);
  return octree;
}

namespace
{
std::string errnoText(const std::string& what, const std::string& path)
{
  return what + " '" + path + "': " + std::strerror(errno);
}

/** Writes all of data to fd, then fsyncs it; false (errno set) on a short write or failure. */
bool writeAllAndSync(int fd, const std::string& data)
{
  std::size_t done = 0;
  while (done < data.size())
  {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    done += static_cast<std::size_t>(n);
  }
  return ::fsync(fd) == 0;
}
}  // namespace

bool writeOcTreeFile(const octomap::OcTree& tree, const std::string& path, std::string* error)
{
  auto endsWith = [&path](const char* suffix) {
    const std::string s(suffix);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  const bool binary = endsWith(".bt");
  if (!binary && !endsWith(".ot"))
  {
    setError(error, "octree file '" + path + "' must end in .bt (binary) or .ot (full)");
    return false;
  }
  // Serialised first, so a failing disk shows as a write() error with its errno (a full disk,
  // a read-only folder), not a stream's bare fail bit.
  std::ostringstream body;
  if (!(binary ? tree.writeBinaryConst(body) : tree.write(body)))
  {
    setError(error, "cannot serialise the tree for '" + path + "'");
    return false;
  }
  const std::string data = body.str();
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  // O_NOFOLLOW: a symlink planted at the temporary name must not redirect the write.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0)
  {
    setError(error, errnoText("cannot create the temporary file for", path) + " (the old file is kept)");
    return false;
  }
  ::fchmod(fd, 0644);  // whatever the umask: octrees are read by other nodes and users
  const bool written = writeAllAndSync(fd, data);
  const int write_errno = errno;
  ::close(fd);
  if (!written || std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const int saved = written ? errno : write_errno;
    std::remove(tmp.c_str());
    errno = saved;
    setError(error, errnoText(written ? "cannot rename the new octree onto" : "cannot write octree file", path) +
                        " (the old file is kept)");
    return false;
  }
  // The rename itself survives a power cut only once the directory is synced.
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0)
  {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
  return true;
}

}  // namespace spatial_change_detection
