// detect's JSON report stays valid JSON whatever the numbers are.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "result_json.h"

namespace scd = spatial_change_detection;

TEST(ResultJson, NonFiniteNumbersAreWrittenAsNullNotNan)
{
  scd::RunReport report;
  report.mode = "octree";
  report.resolution_m = std::numeric_limits<double>::quiet_NaN();
  report.load_s = std::numeric_limits<double>::infinity();
  scd::Cluster cluster;
  cluster.volume_m3 = std::nan("");
  report.result.clusters.push_back(cluster);
  std::ostringstream out;
  scd::writeReportJson(report, out);
  const std::string json = out.str();
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
  EXPECT_EQ(json.find("inf"), std::string::npos) << json;
  EXPECT_NE(json.find("\"resolution\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"volume\": null"), std::string::npos) << json;
}

TEST(ResultJson, TimingGivesTheMedianCpuTimeOfTheCycles)
{
  scd::RunReport report;
  // Binary fractions: written exactly by %.17g.
  report.cycles_s = { 1.5, 0.5, 0.75 };
  report.cycles_cpu_s = { 0.375, 0.125, 0.25 };
  std::ostringstream out;
  scd::writeReportJson(report, out);
  const std::string json = out.str();
  EXPECT_NE(json.find("\"median_total_s\": 0.75,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"median_cpu_s\": 0.25}"), std::string::npos) << json;
}
