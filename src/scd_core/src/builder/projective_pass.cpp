#include "projective_pass.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <thread>

#include "morton_update.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
// Bricks of 2^kBrickBits voxels per edge are the finest nodes (4^3 bricks took as long on the rack frames).
constexpr unsigned kKeyBits = 16, kBrickBits = 3, kBrickEdge = 1u << kBrickBits, kBrickVoxels = 1u << (3 * kBrickBits);
constexpr int kTileBits = 3;            // the depth pyramid's finest tiles: 8 x 8 px
constexpr int kMaxWindowTiles = 4;      // a window is read at the level where it spans <= 4 x 4 tiles
constexpr std::size_t kBricksPerChunk = 128;  // bricks a thread takes at a time
// Nodes reaching closer than this to the camera plane are not projected (their window is unbounded).
constexpr double kNearPlaneM = 1e-3;
// Half-widths [px] of the max-dilated depth images: a voxel is tested against the max depth of
// the largest window that fits its footprint, as a ray through any pixel of the footprint crosses it.
// Wider footprints (voxels nearer than ~0.25 m at VGA and 2 cm) take the last.
constexpr int kLevels = 11;
constexpr int kHalfWidth[kLevels] = { 0, 1, 2, 3, 4, 6, 8, 12, 16, 24, 32 };
constexpr int kPad = 32;  // the dilated images extend this far beyond the image, for voxels at its border
constexpr int kQuarterPx = 4 * 32 + 1;  // footprint half-widths in quarter pixels, up to the last level

/** The level whose half-width is nearest a footprint's, per quarter pixel. */
constexpr std::array<std::uint8_t, kQuarterPx> makeLevelOf()
{
  std::array<std::uint8_t, kQuarterPx> t{};
  for (int q = 0; q < kQuarterPx; ++q)
  {
    int best = 0;
    for (int k = 1; k < kLevels; ++k)
      if (std::abs(4 * kHalfWidth[k] - q) < std::abs(4 * kHalfWidth[best] - q))
        best = k;
    t[std::size_t(q)] = std::uint8_t(best);
  }
  return t;
}
constexpr std::array<std::uint8_t, kQuarterPx> kLevelOf = makeLevelOf();

/** Morton index within a brick of voxel (x, y, z), 0..7 each: x bit 0, y bit 1, z bit 2, ... */
constexpr std::array<std::uint16_t, 8> makeSpread()
{
  std::array<std::uint16_t, 8> t{};
  for (unsigned v = 0; v < 8; ++v)
    for (unsigned b = 0; b < 3; ++b)
      if (v & (1u << b))
        t[v] |= std::uint16_t(1u << (3 * b));
  return t;
}
constexpr std::array<std::uint16_t, 8> kSpread = makeSpread();

enum class NodeClass
{
  kCull,
  kAllFree,
  kPartial
};

struct Brick
{
  unsigned corner[3];  // key of the brick's low corner
  bool all_free;
  bool check_crop;  // the brick straddles the crop box's faces
};
}  // namespace

struct ProjectivePass::Impl
{
  // The frame.
  std::vector<float> depth;  // invalid pixels as 0, so that "in front of it" never holds
  int w = 0, h = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double to_cam[3][3];  // world -> optical (the transpose of the frame's rotation)
  double origin[3];
  double res = 0;
  ProjectiveLimits lim{};
  // Max and min depth per tile, level l: tiles of 2^(kTileBits + l) px.
  std::vector<std::vector<float>> dmax, dmin;
  std::vector<int> tiles_x, tiles_y;
  std::vector<Brick> bricks;
  std::vector<std::vector<std::uint64_t>> chunks;
  std::vector<float> dilated[kLevels], scratch;  // (w + 2 kPad) x (h + 2 kPad), pixel (u, v) at (u + kPad, v + kPad)
  int pw = 0, ph = 0;
  double footprint_px = 0.;  // a voxel's half-width in pixels times its depth [px m]

  void load(const DepthFrame& f, const octomap::OcTree& tree, const ProjectiveLimits& limits)
  {
    lim = limits;
    res = tree.getResolution();
    w = f.intrinsics.width;
    h = f.intrinsics.height;
    fx = f.intrinsics.fx;
    fy = f.intrinsics.fy;
    cx = f.intrinsics.cx;
    cy = f.intrinsics.cy;
    for (unsigned i = 0; i < 3; ++i)
    {
      origin[i] = f.origin(i);
      for (unsigned j = 0; j < 3; ++j)
        to_cam[i][j] = f.rotation[j][i];
    }
    depth.resize(std::size_t(w) * h);
    const auto* bytes = reinterpret_cast<const unsigned char*>(f.depth_m);
    for (int v = 0; v < h; ++v)
    {
      const float* row = reinterpret_cast<const float*>(bytes + std::size_t(v) * f.step_bytes);
      float* out = depth.data() + std::size_t(v) * w;
      for (int u = 0; u < w; ++u)
        out[u] = std::isfinite(row[u]) && row[u] > 0.f ? row[u] : 0.f;
    }
    buildPyramid();
    buildDilations();
    // A cube's projection is wider than its face (up to sqrt(3) / 2 of the edge), and discretized
    // rays go to endpoint voxel centres, up to half a voxel beside their pixel: 0.7 edges fit
    // insertPointCloud(discretize = true) best (free IoU, rack frames: 0.5 0.956, 0.6 0.959,
    // 0.7 0.964, 0.8 0.964 with twice the extra free voxels; 0.8 fails the gtest's frame).
    footprint_px = 0.7 * res * std::min(fx, fy);
  }

  /** out = max of in shifted by -o, 0, +o along rows (dx = 1) or columns (dy = 1); zero beyond the edges. */
  void maxShift(const std::vector<float>& in, int o, bool rows, std::vector<float>* out) const
  {
    out->resize(in.size());
    const float* a = in.data();
    float* b = out->data();
    if (rows)
      for (int y = 0; y < ph; ++y)
      {
        const float* r = a + std::size_t(y) * pw;
        float* q = b + std::size_t(y) * pw;
        for (int x = 0; x < o; ++x)
          q[x] = std::max(r[x], r[x + o]);
        for (int x = o; x < pw - o; ++x)
          q[x] = std::max(std::max(r[x - o], r[x]), r[x + o]);
        for (int x = pw - o; x < pw; ++x)
          q[x] = std::max(r[x - o], r[x]);
      }
    else
      for (int y = 0; y < ph; ++y)
      {
        // Whole rows at a time: contiguous, so the compiler vectorises it.
        const float* r = a + std::size_t(y) * pw;
        const float* up = y >= o ? r - std::size_t(o) * pw : r;
        const float* down = y + o < ph ? r + std::size_t(o) * pw : r;
        float* q = b + std::size_t(y) * pw;
        for (int x = 0; x < pw; ++x)
          q[x] = std::max(std::max(up[x], r[x]), down[x]);
      }
  }

  void buildDilations()
  {
    pw = w + 2 * kPad;
    ph = h + 2 * kPad;
    std::vector<float>& d0 = dilated[0];
    d0.assign(std::size_t(pw) * ph, 0.f);
    for (int v = 0; v < h; ++v)
      std::copy_n(depth.data() + std::size_t(v) * w, w, d0.data() + std::size_t(v + kPad) * pw + kPad);
    for (int k = 1; k < kLevels; ++k)
    {
      // The union of windows of half-width H(k-1) at offsets -o, 0, o is the window of half-width H(k).
      const int o = kHalfWidth[k] - kHalfWidth[k - 1];
      maxShift(dilated[k - 1], o, true, &scratch);
      maxShift(scratch, o, false, &dilated[k]);
    }
  }

  void buildPyramid()
  {
    dmax.clear();
    dmin.clear();
    tiles_x.clear();
    tiles_y.clear();
    for (int l = 0;; ++l)
    {
      const int size = 1 << (kTileBits + l);
      const int tx = (w + size - 1) / size, ty = (h + size - 1) / size;
      std::vector<float> mx(std::size_t(tx) * ty), mn(mx.size());
      if (l == 0)
      {
        std::fill(mx.begin(), mx.end(), 0.f);
        std::fill(mn.begin(), mn.end(), INFINITY);
        for (int v = 0; v < h; ++v)
          for (int u = 0; u < w; ++u)
          {
            const float d = depth[std::size_t(v) * w + u];
            const std::size_t t = std::size_t(v >> kTileBits) * tx + (u >> kTileBits);
            mx[t] = std::max(mx[t], d);
            mn[t] = std::min(mn[t], d);
          }
      }
      else
      {
        const std::vector<float>&px = dmax.back(), &pn = dmin.back();
        const int ptx = tiles_x.back(), pty = tiles_y.back();
        for (int y = 0; y < ty; ++y)
          for (int x = 0; x < tx; ++x)
          {
            float a = 0.f, b = INFINITY;
            for (int j = 2 * y; j < std::min(2 * y + 2, pty); ++j)
              for (int i = 2 * x; i < std::min(2 * x + 2, ptx); ++i)
              {
                a = std::max(a, px[std::size_t(j) * ptx + i]);
                b = std::min(b, pn[std::size_t(j) * ptx + i]);
              }
            mx[std::size_t(y) * tx + x] = a;
            mn[std::size_t(y) * tx + x] = b;
          }
      }
      dmax.push_back(std::move(mx));
      dmin.push_back(std::move(mn));
      tiles_x.push_back(tx);
      tiles_y.push_back(ty);
      if (tx == 1 && ty == 1)
        return;
    }
  }

  /** Max and min depth over pixels [u0, u1] x [v0, v1] (inside the image). */
  void window(int u0, int u1, int v0, int v1, float* mx, float* mn) const
  {
    int l = 0;
    while (l + 1 < int(dmax.size()) &&
           (((u1 >> (kTileBits + l)) - (u0 >> (kTileBits + l)) >= kMaxWindowTiles) ||
            ((v1 >> (kTileBits + l)) - (v0 >> (kTileBits + l)) >= kMaxWindowTiles)))
      ++l;
    const int s = kTileBits + l, tx = tiles_x[l];
    float a = 0.f, b = INFINITY;
    for (int y = v0 >> s; y <= v1 >> s; ++y)
      for (int x = u0 >> s; x <= u1 >> s; ++x)
      {
        a = std::max(a, dmax[l][std::size_t(y) * tx + x]);
        b = std::min(b, dmin[l][std::size_t(y) * tx + x]);
      }
    *mx = a;
    *mn = b;
  }

  void toCam(const double p[3], double c[3]) const
  {
    for (unsigned i = 0; i < 3; ++i)
      c[i] = to_cam[i][0] * (p[0] - origin[0]) + to_cam[i][1] * (p[1] - origin[1]) + to_cam[i][2] * (p[2] - origin[2]);
  }

  /** Pixel index range of the slopes [lo, hi] of one image axis, clamped to [-1, size]. */
  static void pixelRange(double lo, double hi, double f, double c, int size, int* p0, int* p1)
  {
    const auto px = [&](double s) { return std::floor(std::min(std::max(f * s + c + 0.5, -1.), double(size))); };
    *p0 = int(px(lo));
    *p1 = int(px(hi));
  }

  /** The node of edge 2^level voxels at key corner k. */
  NodeClass classify(const unsigned k[3], unsigned level, bool* inside_crop) const
  {
    const unsigned edge = 1u << level;
    *inside_crop = true;
    if (lim.crop)
    {
      for (unsigned a = 0; a < 3; ++a)
      {
        if (k[a] > lim.crop->hi[a] || k[a] + edge - 1 < lim.crop->lo[a])
          return NodeClass::kCull;
        *inside_crop = *inside_crop && k[a] >= lim.crop->lo[a] && k[a] + edge - 1 <= lim.crop->hi[a];
      }
    }
    double centre[3], c[3];
    for (unsigned a = 0; a < 3; ++a)
      centre[a] = (double(k[a]) - 32768. + 0.5 * edge) * res;
    toCam(centre, c);
    // Conservative: the node's circumsphere, and voxel centres lie half a voxel inside the node.
    // The circumsphere of the node's voxels: their footprints lie in its window.
    const double r = 0.5 * std::sqrt(3.) * edge * res;
    const double dist = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (lim.max_range_m >= 0. && dist - r > lim.max_range_m)
      return NodeClass::kCull;
    if (c[2] + r <= 0.)
      return NodeClass::kCull;
    if (c[2] - r <= kNearPlaneM)
      return NodeClass::kPartial;
    const double zn = c[2] - r, zf = c[2] + r;
    int u0, u1, v0, v1;
    pixelRange((c[0] - r) / (c[0] - r >= 0. ? zf : zn), (c[0] + r) / (c[0] + r >= 0. ? zn : zf), fx, cx, w, &u0, &u1);
    pixelRange((c[1] - r) / (c[1] - r >= 0. ? zf : zn), (c[1] + r) / (c[1] + r >= 0. ? zn : zf), fy, cy, h, &v0, &v1);
    if (u1 < 0 || u0 >= w || v1 < 0 || v0 >= h)
      return NodeClass::kCull;
    const bool in_image = u0 >= 0 && u1 < w && v0 >= 0 && v1 < h;
    float mx, mn;
    window(std::max(u0, 0), std::min(u1, w - 1), std::max(v0, 0), std::min(v1, h - 1), &mx, &mn);
    if (zn >= double(mx) - lim.margin_m)
      return NodeClass::kCull;
    if (in_image && mn > 0.f && zf < double(mn) - lim.margin_m && *inside_crop &&
        (lim.max_range_m < 0. || dist + r <= lim.max_range_m))
      return NodeClass::kAllFree;
    return NodeClass::kPartial;
  }

  void collect(const unsigned k[3], unsigned level, bool all_free)
  {
    const unsigned edge = 1u << level;
    for (unsigned a = 0; a < 3; ++a)
      if (k[a] > lim.hi[a] || k[a] + edge - 1 < lim.lo[a])
        return;
    bool inside_crop = true;
    if (!all_free)
    {
      const NodeClass nc = classify(k, level, &inside_crop);
      if (nc == NodeClass::kCull)
        return;
      all_free = nc == NodeClass::kAllFree;
    }
    if (level == kBrickBits)
    {
      bricks.push_back({ { k[0], k[1], k[2] }, all_free, !inside_crop });
      return;
    }
    const unsigned half = edge >> 1;
    for (unsigned c = 0; c < 8; ++c)
    {
      const unsigned child[3] = { k[0] + (c & 1u) * half, k[1] + ((c >> 1) & 1u) * half,
                                  k[2] + ((c >> 2) & 1u) * half };
      collect(child, level - 1, all_free);
    }
  }

  void brick(const Brick& b, std::vector<std::uint64_t>* out) const
  {
    const octomap::OcTreeKey corner(octomap::key_type(b.corner[0]), octomap::key_type(b.corner[1]),
                                    octomap::key_type(b.corner[2]));
    const std::uint64_t base = updateCode(corner, false);
    if (b.all_free)
    {
      for (std::uint64_t m = 0; m < kBrickVoxels; ++m)
        out->push_back(base | (m << 1));
      return;
    }
    // Per voxel, in homogeneous pixel coordinates (U, V, Z) = (fx X + cu Z, fy Y + cv Z, Z) of the
    // camera-frame centre (X, Y, Z): linear in the key, so stepped by additions; u = U / Z, v = V / Z.
    double p[3], c0[3];
    for (unsigned a = 0; a < 3; ++a)
      p[a] = (double(b.corner[a]) - 32768. + 0.5) * res;
    toCam(p, c0);
    const double cu = cx + 0.5 + kPad, cv = cy + 0.5 + kPad;
    const auto homogeneous = [&](const double c[3], float out[3]) {
      out[0] = float(fx * c[0] + cu * c[2]);
      out[1] = float(fy * c[1] + cv * c[2]);
      out[2] = float(c[2]);
    };
    float h0[3], step[3][3];  // step[a]: one key along world axis a
    homogeneous(c0, h0);
    for (unsigned a = 0; a < 3; ++a)
    {
      const double e[3] = { to_cam[0][a] * res, to_cam[1][a] * res, to_cam[2][a] * res };
      homogeneous(e, step[a]);
    }
    const bool ranged = lim.max_range_m >= 0.;
    const double max_r2 = ranged ? lim.max_range_m * lim.max_range_m : 0.;
    const float margin = float(lim.margin_m), level_scale = float(4. * footprint_px);
    const float max_u = float(pw), max_v = float(ph), max_q = float(kQuarterPx - 1);
    std::uint64_t mask[(kBrickVoxels + 63) / 64] = {};
    for (unsigned z = 0; z < kBrickEdge; ++z)
      for (unsigned y = 0; y < kBrickEdge; ++y)
      {
        float hv[3];
        for (unsigned i = 0; i < 3; ++i)
          hv[i] = h0[i] + float(y) * step[1][i] + float(z) * step[2][i];
        const unsigned yz = (kSpread[y] << 1) | (kSpread[z] << 2);
        for (unsigned x = 0; x < kBrickEdge; ++x, hv[0] += step[0][0], hv[1] += step[0][1], hv[2] += step[0][2])
        {
          const float zc = hv[2];
          if (!(zc > 0.f))
            continue;
          const float inv = 1.f / zc, u = hv[0] * inv, v = hv[1] * inv;
          if (!(u >= 0.f && u < max_u && v >= 0.f && v < max_v))
            continue;
          const int level = kLevelOf[std::size_t(std::min(level_scale * inv, max_q))];
          const float d = dilated[level][std::size_t(v) * std::size_t(pw) + std::size_t(u)];
          if (!(zc < d - margin))
            continue;
          const unsigned key[3] = { b.corner[0] + x, b.corner[1] + y, b.corner[2] + z };
          if (b.check_crop)
          {
            bool in = true;
            for (unsigned a = 0; a < 3; ++a)
              in = in && key[a] >= lim.crop->lo[a] && key[a] <= lim.crop->hi[a];
            if (!in)
              continue;
          }
          if (ranged)
          {
            double q[3], c[3];
            for (unsigned a = 0; a < 3; ++a)
              q[a] = (double(key[a]) - 32768. + 0.5) * res;
            toCam(q, c);
            if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] > max_r2)
              continue;
          }
          const unsigned m = kSpread[x] | yz;
          mask[m >> 6] |= std::uint64_t(1) << (m & 63u);
        }
      }
    for (unsigned word = 0; word < (kBrickVoxels + 63) / 64; ++word)
      for (std::uint64_t bits = mask[word]; bits != 0; bits &= bits - 1)
        out->push_back(base | ((std::uint64_t(word) * 64 + unsigned(__builtin_ctzll(bits))) << 1));
  }
};

ProjectivePass::ProjectivePass() : impl_(new Impl) {}
ProjectivePass::~ProjectivePass() = default;

void ProjectivePass::freeCodes(const DepthFrame& frame, const octomap::OcTree& tree, const ProjectiveLimits& limits,
                               int threads, std::vector<std::uint64_t>* codes)
{
  Impl& s = *impl_;
  s.load(frame, tree, limits);
  s.bricks.clear();
  const unsigned root[3] = { 0, 0, 0 };
  s.collect(root, kKeyBits, false);
  const std::size_t n_chunks = (s.bricks.size() + kBricksPerChunk - 1) / kBricksPerChunk;
  if (s.chunks.size() < n_chunks)
    s.chunks.resize(n_chunks);
  std::atomic<std::size_t> next{ 0 };
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < n_chunks;)
    {
      std::vector<std::uint64_t>& out = s.chunks[i];
      out.clear();
      const std::size_t end = std::min(s.bricks.size(), (i + 1) * kBricksPerChunk);
      for (std::size_t b = i * kBricksPerChunk; b < end; ++b)
        s.brick(s.bricks[b], &out);
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t)
    helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers)
    t.join();
  for (std::size_t i = 0; i < n_chunks; ++i)
    codes->insert(codes->end(), s.chunks[i].begin(), s.chunks[i].end());
}

}  // namespace builder
}  // namespace spatial_change_detection
