/**
 * @file pcd_xyz.h
 * @brief Reads the x y z PCD files scd_common.pcd.write_pcd writes (binary float32), for the
 *        builder benchmark's real frame. Other layouts are rejected, not guessed.
 */
#ifndef SCD_CORE_BENCH_PCD_XYZ_H
#define SCD_CORE_BENCH_PCD_XYZ_H

#include <string>

#include <octomap/Pointcloud.h>

namespace bench
{
/**
 * @return the finite points of a `FIELDS x y z`, `SIZE 4 4 4`, `TYPE F F F`, `DATA binary` file [m]
 * @throws std::runtime_error naming the file if it cannot be read or has another layout
 */
octomap::Pointcloud readXyzPcd(const std::string& path);
}  // namespace bench

#endif  // SCD_CORE_BENCH_PCD_XYZ_H
