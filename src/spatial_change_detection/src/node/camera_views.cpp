#include "camera_views.h"

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/exceptions.h>

namespace spatial_change_detection
{
namespace
{
// Twice the 10 Hz of a pass's clouds, so the newest view lags the camera little; the view set
// keeps only poses 2 cm or 5 deg apart anyway.
constexpr double kSamplePeriodS = 0.05;
}

CameraViewTracker::CameraViewTracker(ros::NodeHandle nh, const std::string& fixed_frame,
                                     const std::string& camera_frame)
  : fixed_frame_(fixed_frame), camera_frame_(camera_frame), listener_(buffer_)
{
  timer_ = nh.createTimer(ros::Duration(kSamplePeriodS), &CameraViewTracker::sample, this);
}

void CameraViewTracker::sample(const ros::TimerEvent& /*event*/)
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = buffer_.lookupTransform(fixed_frame_, camera_frame_, ros::Time(0));
  }
  catch (const tf2::TransformException& e)
  {
    // Offline runs (maps from files) have no camera at all: say it once, not at 20 Hz.
    if (!told_missing_)
      ROS_INFO("no tf %s -> %s yet (%s): missing clusters are not checked for head-on views until it comes",
               fixed_frame_.c_str(), camera_frame_.c_str(), e.what());
    told_missing_ = true;
    return;
  }
  const auto& q = t.transform.rotation;
  const tf2::Matrix3x3 r(tf2::Quaternion(q.x, q.y, q.z, q.w));
  CameraView view;
  view.position_m = { { t.transform.translation.x, t.transform.translation.y, t.transform.translation.z } };
  for (int i = 0; i < 3; ++i)
  {
    view.right[i] = r[i][0];  // columns: the optical axes in the fixed frame
    view.down[i] = r[i][1];
    view.forward[i] = r[i][2];
  }
  views_.add(view);
}

}  // namespace spatial_change_detection
