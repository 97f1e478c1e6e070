/**
 * @file confined_path.h
 * @brief Confining caller-given file paths to one directory (the builder's ~save_dir).
 *
 * A service or a rosparam can be set by anything that reaches the master, so a path from one
 * must not let it overwrite files outside the directory the node was configured for. The Python
 * twin is scd_common.paths; both follow the same rules.
 */
#ifndef SCD_CORE_CONFINED_PATH_H
#define SCD_CORE_CONFINED_PATH_H

#include <stdexcept>
#include <string>

namespace spatial_change_detection
{
/** A refused path; what() says why and names the path. */
class PathError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

/**
 * The real path that @p requested means, if it lies inside @p root_dir.
 *
 * A relative @p requested is taken relative to @p root_dir; an absolute one must lie inside it.
 * Symlinks are resolved (a dangling last component too, as a save would follow it), so a link
 * inside @p root_dir that points out of it is refused. The file need not exist. Open the
 * returned path, not @p requested, so what was checked is what is used.
 *
 * @throws PathError empty path or root, a NUL byte, a ".." component, too many symlinks, or a
 *         path (after resolving symlinks) outside @p root_dir or equal to it.
 */
std::string confinePath(const std::string& requested, const std::string& root_dir);

/**
 * The directory to confine to: @p dir if set (made absolute), else the directory of
 * @p default_file (absolute, relative to the working directory), so the configured file is
 * always reachable and its siblings are the only others.
 */
std::string defaultConfinementDir(const std::string& dir, const std::string& default_file);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_CONFINED_PATH_H
