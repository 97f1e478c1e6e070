/**
 * @file simd.h
 * @brief Whether the builder's AVX2 paths run (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_SIMD_H
#define SCD_CORE_BUILDER_SIMD_H

#include <cstdlib>

namespace spatial_change_detection
{
namespace builder
{
/**
 * True if the CPU has AVX2 and the environment does not set SCD_BUILDER_NO_AVX2 (which runs the
 * scalar paths on such a CPU too: they give the same tree, and this is how to check it).
 */
inline bool useAvx2()
{
#if defined(__x86_64__)
  static const bool use = __builtin_cpu_supports("avx2") && std::getenv("SCD_BUILDER_NO_AVX2") == nullptr;
  return use;
#else
  return false;
#endif
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_SIMD_H
