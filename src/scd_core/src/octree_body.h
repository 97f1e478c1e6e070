// Internal: an OctoMap file's header and body, and the body's validation, shared by the two readers
// (liboctomap trees in octree_io.cpp, compact trees in compact_octree.cpp).
#ifndef SCD_CORE_SRC_OCTREE_BODY_H
#define SCD_CORE_SRC_OCTREE_BODY_H

#include <cstddef>
#include <string>

namespace spatial_change_detection
{
struct OctreeFileBody
{
  bool binary = false;  ///< .bt body (writeBinaryData), else .ot (writeData)
  std::string id;       ///< tree class
  double resolution = 0.0;
  std::string data;
};

/// Reads the header and the body bytes; false (and *error, naming the path) if unreadable.
bool readOctreeFileBody(const std::string& path, OctreeFileBody* out, std::string* error);

/// decodeTree's checks without building a tree: known id, resolution finite and > 0, body well formed.
bool checkTreeBody(const std::string& id, double resolution, bool binary, const char* data, std::size_t size,
                   std::string* error);

/// A binary body that is the root alone with every child unknown: nothing is known.
bool isBareRootBinary(const char* data, std::size_t size);

}  // namespace spatial_change_detection

#endif
