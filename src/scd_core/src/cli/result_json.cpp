#include "result_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spatial_change_detection
{
namespace
{
std::string quote(const std::string& text)
{
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
      out += buffer;
    }
    else
      out += c;
  }
  return out + "\"";
}

std::string number(double value)
{
  if (!std::isfinite(value))
    return "null";  // JSON has no NaN or infinity: a parser would reject the whole report
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

std::string vec(const Vec3& v)
{
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

std::string pathOrNull(const std::string& path)
{
  return path.empty() ? "null" : quote(path);
}

double median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void writeCluster(const Cluster& c, std::ostream& out)
{
  out << "    {\"kind\": " << quote(toString(c.kind)) << ", \"center\": " << vec(c.center)
      << ", \"volume\": " << number(c.volume_m3) << ", \"min\": " << vec(c.min) << ", \"max\": " << vec(c.max)
      << ", \"cells\": " << c.cell_count << ", \"region_id\": " << quote(c.region_id)
      << ", \"region_name\": " << quote(c.region_name) << "}";
}

void writeRegistration(const Registration& g, std::ostream& out)
{
  const Vec3 rpy = g.target_to_model.rpy();
  const Vec3& t = g.target_to_model.translation;
  out << "  \"registration\": {\"applied\": " << (g.applied ? "true" : "false") << ", \"translation\": ["
      << number(t[0]) << ", " << number(t[1]) << ", " << number(t[2]) << "], \"rpy\": [" << number(rpy[0]) << ", "
      << number(rpy[1]) << ", " << number(rpy[2]) << "], \"pairs\": " << g.correspondences
      << ", \"iterations\": " << g.iterations << ", \"rms_before\": " << number(g.rms_before_m)
      << ", \"rms_after\": " << number(g.rms_after_m) << ", \"note\": " << quote(g.note) << "},\n";
}

void writeTiming(const RunReport& r, std::ostream& out)
{
  const Timing& t = r.result.timing;
  out << "  \"timing\": {\"load_s\": " << number(r.load_s) << ", \"compare_s\": " << number(t.compare_s)
      << ", \"cluster_s\": " << number(t.cluster_s) << ", \"total_s\": " << number(t.total_s)
      << ", \"repeat\": " << r.cycles_s.size() << ", \"median_total_s\": " << number(median(r.cycles_s))
      << ", \"min_total_s\": " << number(r.cycles_s.empty() ? 0.0 : *std::min_element(r.cycles_s.begin(), r.cycles_s.end()))
      << ", \"median_cpu_s\": " << number(median(r.cycles_cpu_s)) << "},\n";
}
}  // namespace

void writeReportJson(const RunReport& r, std::ostream& out)
{
  std::size_t exceeding = 0;
  for (const Cluster& c : r.result.clusters)
    exceeding += c.kind == Kind::Exceeding ? 1 : 0;
  out << "{\n  \"format\": \"spatial_change_detection/detect/1\",\n  \"mode\": " << quote(r.mode)
      << ",\n  \"model\": " << pathOrNull(r.model_path) << ",\n  \"target\": " << pathOrNull(r.target_path)
      << ",\n  \"regions\": " << pathOrNull(r.regions_path) << ",\n  \"searchable\": " << pathOrNull(r.searchable_path)
      << ",\n  \"frame_id\": " << quote(r.frame_id) << ",\n  \"resolution\": " << number(r.resolution_m)
      << ",\n  \"algorithm\": " << quote(toString(r.config.algorithm))
      << ",\n  \"exceeding_ratio\": " << number(r.config.exceeding_ratio)
      << ",\n  \"missing_ratio\": " << number(r.config.missing_ratio)
      << ",\n  \"volume_threshold\": " << number(r.config.volume_threshold_m3)
      << ",\n  \"min_extent\": " << number(r.config.min_extent_m)
      << ",\n  \"min_width\": " << number(r.config.min_width_m) << ",\n  \"min_cells\": " << r.config.min_cells
      << ",\n  \"unseen_growth\": " << number(r.config.unseen_growth_m)
      << ",\n  \"tolerance\": " << number(r.config.tolerance_m)
      << ",\n  \"free_max_probability\": " << number(r.config.free_max_probability)
      << ",\n  \"occupied_min_probability\": " << number(r.config.occupied_min_probability)
      << ",\n  \"registration_max_shift\": " << number(r.config.registration_max_shift_m)
      << ",\n  \"exceeding_firm_free_min_fraction\": " << number(r.config.exceeding_firm_free_min_fraction)
      << ",\n  \"model_firm_free_max_probability\": " << number(r.config.model_firm_free_max_probability)
      << ",\n  \"center_estimate\": " << quote(r.config.extent_center ? "extent" : "cells")
      << ",\n  \"extent_growth_max\": " << number(r.config.extent_growth_max_m) << ",\n  \"viewpoints\": [";
  for (std::size_t i = 0; i < r.config.viewpoints_m.size(); ++i)
    out << (i ? ", " : "") << vec(r.config.viewpoints_m[i]);
  out << "],\n";
  writeRegistration(r.result.registration, out);
  writeTiming(r, out);
  out << "  \"counts\": {\"exceeding\": " << exceeding << ", \"missing\": " << r.result.clusters.size() - exceeding
      << "},\n  \"clusters\": [";
  for (std::size_t i = 0; i < r.result.clusters.size(); ++i)
  {
    out << (i ? ",\n" : "\n");
    writeCluster(r.result.clusters[i], out);
  }
  out << (r.result.clusters.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

}  // namespace spatial_change_detection
