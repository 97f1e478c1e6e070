/**
 * @file octree_io.h
 * @brief Safe (de)serialisation of OctoMap trees: message bodies and .ot/.bt files. ROS-free.
 *
 * liboctomap's readData/readBinaryData trust their input: a truncated or garbage body makes them
 * recurse without a depth limit and allocate until the process dies. Every decoder here first
 * walks the byte stream with a validator that checks the structure (node sizes, depth <= 16,
 * exact length) and only then lets liboctomap build the tree.
 */
#ifndef SCD_CORE_OCTREE_IO_H
#define SCD_CORE_OCTREE_IO_H

#include <cstddef>
#include <memory>
#include <string>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

namespace spatial_change_detection
{
/**
 * Decodes a serialised tree body (no file header), as carried by an Octomap message.
 * @param id          tree class name, e.g. "OcTree", "ColorOcTree", "OcTreeStamped"
 * @param resolution  leaf edge length [m], finite and > 0
 * @param binary      true: OcTree::writeBinaryData format (.bt body); false: writeData (.ot body)
 * @param data,size   the body bytes
 * @param error       set to a human-readable reason on failure (may be null)
 * @return the tree, or nullptr on an unknown id, bad resolution, empty or malformed data.
 */
std::unique_ptr<octomap::AbstractOcTree> decodeTree(const std::string& id, double resolution, bool binary,
                                                    const char* data, std::size_t size, std::string* error);

/**
 * Serialises a tree body (no file header).
 * @param binary  true needs an occupancy tree (AbstractOccupancyOcTree); false works for any tree
 * @param bytes   receives the body
 * @return false (and *error) if binary was requested for a tree without occupancy.
 */
bool encodeTree(const octomap::AbstractOcTree& tree, bool binary, std::string* bytes, std::string* error);

/**
 * Turns any occupancy tree into a plain OcTree (a no-op for an OcTree). Other occupancy trees
 * (ColorOcTree, OcTreeStamped) are converted through the binary format, so only the
 * free/occupied state of each leaf survives, which is all the detector uses.
 * @return nullptr (and *error) for a null tree or a tree without occupancy.
 */
std::unique_ptr<octomap::OcTree> toOcTree(std::unique_ptr<octomap::AbstractOcTree> tree, std::string* error);

/**
 * Reads an OctoMap file: ".bt" (binary) or ".ot" (full; any registered occupancy tree class),
 * chosen by the header, validated like decodeTree, converted with toOcTree.
 * @return nullptr (and *error) if the file cannot be opened, has a bad header or body, or is empty.
 */
std::unique_ptr<octomap::OcTree> readOcTreeFile(const std::string& path, std::string* error);

/**
 * Writes a tree to a file, atomically and durably (a temporary file beside it, fsynced, renamed
 * over the target, the directory fsynced: a reader, a crash or a SIGKILL leaves the old file or
 * the whole new one): binary format for ".bt", full format for ".ot"; mode 0644.
 * @return false (and *error, with the system's reason, e.g. "No space left on device") for
 *         another extension or if the file cannot be written; the old file is then untouched.
 */
bool writeOcTreeFile(const octomap::OcTree& tree, const std::string& path, std::string* error = nullptr);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_OCTREE_IO_H
