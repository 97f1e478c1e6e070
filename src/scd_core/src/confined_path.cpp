#include "scd_core/confined_path.h"

#include <cstdlib>
#include <deque>
#include <filesystem>
#include <system_error>

namespace spatial_change_detection
{
namespace fs = std::filesystem;
namespace
{
constexpr int kMaxSymlinks = 40;  // as the kernel's ELOOP limit

std::string expandUser(const std::string& path)
{
  const char* home = std::getenv("HOME");
  if (home && (path == "~" || path.rfind("~/", 0) == 0))
    return std::string(home) + path.substr(1);
  return path;
}

/** Resolves every symlink of an absolute path, also where the rest does not exist (as
 *  Python's os.path.realpath), component by component. */
fs::path resolveLinks(const fs::path& absolute)
{
  std::deque<fs::path> todo(++absolute.begin(), absolute.end());
  fs::path done = "/";
  int links = 0;
  while (!todo.empty())
  {
    const fs::path part = todo.front();
    todo.pop_front();
    if (part.empty() || part == ".")
      continue;
    if (part == "..")  // only from a symlink's target: requests with ".." are refused before
    {
      done = done.parent_path();
      continue;
    }
    const fs::path next = done / part;
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(next, ec)))
    {
      done = next;
      continue;
    }
    const fs::path target = fs::read_symlink(next, ec);
    if (ec || ++links > kMaxSymlinks)
      throw PathError("cannot resolve the symlink " + next.string() + (ec ? ": " + ec.message() : ": too many links"));
    if (target.is_absolute())
      done = "/";
    const fs::path rel = target.relative_path();
    todo.insert(todo.begin(), rel.begin(), rel.end());
  }
  return done;
}
}  // namespace

std::string confinePath(const std::string& requested_in, const std::string& root_dir)
{
  if (root_dir.empty())
    throw PathError("no directory to confine file paths to (the directory param is empty)");
  if (requested_in.empty())
    throw PathError("empty file path");
  if (requested_in.find('\0') != std::string::npos)
    throw PathError("file path contains a NUL byte");
  const fs::path requested = expandUser(requested_in);
  // Refused even when it would resolve inside: a request never needs one, and a lexical rule
  // cannot be fooled by a symlinked parent the way '..'-then-check can.
  for (const fs::path& part : requested)
    if (part == "..")
      throw PathError("file path '" + requested_in + "' contains '..'");
  const fs::path root = resolveLinks(fs::absolute(expandUser(root_dir)).lexically_normal());
  const fs::path candidate = resolveLinks((root / requested).lexically_normal());  // '/' keeps an absolute path
  const std::string r = root.string(), c = candidate.string();
  const std::string prefix = r == "/" ? r : r + "/";
  if (c == r)
    throw PathError("file path '" + requested_in + "' is the allowed directory itself, not a file in it");
  if (c.compare(0, prefix.size(), prefix) != 0)
    throw PathError("file path '" + requested_in + "' is outside the allowed directory " + r + " (it resolves to " + c +
                    ")");
  return c;
}

std::string defaultConfinementDir(const std::string& dir, const std::string& default_file)
{
  if (!dir.empty())
    return fs::absolute(expandUser(dir)).lexically_normal().string();
  const fs::path file = fs::absolute(expandUser(default_file.empty() ? "x" : default_file)).lexically_normal();
  return file.parent_path().string();
}

}  // namespace spatial_change_detection
