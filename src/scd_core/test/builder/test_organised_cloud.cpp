// organisedDepthFrame: depth_image_proc-style organised clouds back to depth image + intrinsics.
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <string>
#include <cstdint>

#include "scd_core/builder/organised_cloud.h"

namespace sb = spatial_change_detection::builder;

namespace
{
/** An organised x y z float cloud of a slanted plane as depth_image_proc computes it from K, NaN holes. */
struct Cloud
{
  std::vector<std::uint8_t> bytes;
  sb::PackedCloud view;
};

Cloud makeCloud(int w, int h, double fx, double fy, double cx, double cy, bool optical = true)
{
  Cloud c;
  c.view.fields = { { "x", 0, sb::PackedField::kFloat32 }, { "y", 4, sb::PackedField::kFloat32 },
                    { "z", 8, sb::PackedField::kFloat32 } };
  c.view.width = w;
  c.view.height = h;
  c.view.point_step = 16;
  c.view.row_step = 16 * w;
  c.bytes.assign(std::size_t(c.view.row_step) * h, 0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
    {
      float z = float(1.5 + 0.002 * u + 0.001 * v);
      float p[3] = { float((u - cx) * z / fx), float((v - cy) * z / fy), z };
      if ((u * 7 + v * 3) % 11 == 0)
        p[0] = p[1] = p[2] = std::numeric_limits<float>::quiet_NaN();
      if (!optical)  // the same points in a body frame (x forward, y left, z up)
      {
        const float q[3] = { p[2], -p[0], -p[1] };
        std::memcpy(p, q, sizeof p);
      }
      std::memcpy(c.bytes.data() + std::size_t(v) * c.view.row_step + std::size_t(u) * 16, p, sizeof p);
    }
  c.view.data = c.bytes.data();
  c.view.data_size = c.bytes.size();
  return c;
}
}  // namespace

TEST(OrganisedCloud, RecoversIntrinsicsDepthAndPose)
{
  const Cloud c = makeCloud(64, 48, 57.3, 55.1, 31.2, 24.7);
  const octomath::Pose6D pose(0.5, -1.0, 1.2, 0.3, -0.2, 1.1);
  std::vector<float> depth;
  sb::DepthFrame f;
  std::string why;
  ASSERT_TRUE(sb::organisedDepthFrame(c.view, pose, &depth, &f, &why)) << why;
  EXPECT_EQ(f.intrinsics.width, 64);
  EXPECT_EQ(f.intrinsics.height, 48);
  EXPECT_NEAR(f.intrinsics.fx, 57.3, 1e-3);
  EXPECT_NEAR(f.intrinsics.fy, 55.1, 1e-3);
  EXPECT_NEAR(f.intrinsics.cx, 31.2, 1e-3);
  EXPECT_NEAR(f.intrinsics.cy, 24.7, 1e-3);
  EXPECT_TRUE(std::isnan(depth[0]));  // a hole: (0 * 7 + 0 * 3) % 11 == 0
  EXPECT_FLOAT_EQ(depth[1], 1.502f);
  // The frame's rotation and origin move optical points as the pose does.
  const octomath::Vector3 p(0.3, -0.2, 2.0), expected = pose.transform(p);
  for (unsigned i = 0; i < 3; ++i)
    EXPECT_NEAR(f.rotation[i][0] * p.x() + f.rotation[i][1] * p.y() + f.rotation[i][2] * p.z() + f.origin(i),
                expected(i), 1e-5);
  EXPECT_NO_THROW(f.validate());
}

TEST(OrganisedCloud, RefusesCloudsThatAreNoPinholeImage)
{
  std::vector<float> depth;
  sb::DepthFrame f;
  std::string why;
  const Cloud body = makeCloud(64, 48, 57.3, 55.1, 31.2, 24.7, false);
  EXPECT_FALSE(sb::organisedDepthFrame(body.view, octomath::Pose6D(), &depth, &f, &why));
  EXPECT_FALSE(why.empty());
  Cloud flat = makeCloud(64, 48, 57.3, 55.1, 31.2, 24.7);
  flat.view.width = 64 * 48;
  flat.view.height = 1;
  flat.view.row_step = 16 * 64 * 48;
  EXPECT_FALSE(sb::organisedDepthFrame(flat.view, octomath::Pose6D(), &depth, &f, &why));
  EXPECT_NE(why.find("not organised"), std::string::npos) << why;
  Cloud no_z = makeCloud(8, 8, 5, 5, 4, 4);
  no_z.view.fields.pop_back();
  EXPECT_THROW(sb::organisedDepthFrame(no_z.view, octomath::Pose6D(), &depth, &f, &why), std::invalid_argument);
}
