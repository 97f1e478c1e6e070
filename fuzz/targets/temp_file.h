// The loaders under test read paths, as the nodes and the CLI call them; each input goes through a
// real file (in /dev/shm when there is one, so a million runs do not wear a disk).
#ifndef SCD_FUZZ_TEMP_FILE_H
#define SCD_FUZZ_TEMP_FILE_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace scd_fuzz
{
inline const std::string& tempPath(const char* suffix)
{
  static const std::string path = [suffix] {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/scd_fuzz_" + std::to_string(getpid()) + suffix;
  }();
  static const bool cleaned_at_exit = std::atexit([] { std::remove(path.c_str()); }) == 0;
  (void)cleaned_at_exit;
  return path;
}

/// Writes prefix + data to the target's file; aborts if it cannot (a broken harness, not a finding).
inline const std::string& writeInput(const char* suffix, const std::string& prefix, const uint8_t* data,
                                     std::size_t size)
{
  const std::string& path = tempPath(suffix);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file || std::fwrite(prefix.data(), 1, prefix.size(), file) != prefix.size() ||
      (size && std::fwrite(data, 1, size, file) != size) || std::fclose(file) != 0)
  {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}
}  // namespace scd_fuzz

#endif  // SCD_FUZZ_TEMP_FILE_H
