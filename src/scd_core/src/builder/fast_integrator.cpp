#include "scd_core/builder/fast_integrator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <unordered_set>
#include <utility>

#include "brick_cover.h"
#include "morton_drain.h"
#include "morton_update.h"
#include "parallel_update.h"
#include "point_keys.h"
#include "projective_pass.h"
#include "ray_caster.h"
#include "ray_lanes.h"
#include "stage_clock.h"
#include "thread_team.h"
#include "voxel_marks.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
// 64 Mi one-byte cells (x, y extents rounded up to powers of two): e.g. 10 x 10 x 5 m at 2 cm.
// Scans spanning more use the (slower) hash map.
constexpr std::size_t kMaxGridCells = std::size_t(1) << 26;
// Rays a casting thread takes at a time: a few image rows at 640 px.
constexpr std::size_t kRaysPerChunk = 2048;
// Most slab classes of near keys (see Scan::slabClass); more threads share them in dedupe.
constexpr unsigned kMaxSlabClasses = 4;
// Points a thread turns into keys at a time: 32 image rows at 640 px.
constexpr std::size_t kPointsPerKeyChunk = 20480;

bool finite(const octomap::point3d& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

void grow(octomap::OcTreeKey* lo, octomap::OcTreeKey* hi, const octomap::OcTreeKey& k)
{
  for (unsigned i = 0; i < 3; ++i)
  {
    (*lo)[i] = std::min((*lo)[i], k[i]);
    (*hi)[i] = std::max((*hi)[i], k[i]);
  }
}
}  // namespace

/** Leaves new elements uninitialised: the casting loop sizes its output ahead and writes it itself. */
template <class T>
struct UninitialisedAllocator : std::allocator<T>
{
  template <class U>
  struct rebind
  {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <class U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept
  {
  }
  template <class U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using IndexList = std::vector<std::int64_t, UninitialisedAllocator<std::int64_t>>;
using KeyList = std::vector<octomap::OcTreeKey, UninitialisedAllocator<octomap::OcTreeKey>>;

/**
 * One thread's list, alone on its cache line(s): threads push to their lists at the same time, and
 * list headers side by side would bounce one cache line between the cores on every push.
 */
template <class T>
struct alignas(64) PerThread
{
  T list;
};

/** Per-scan lists, kept between scans so a scan allocates (and page-faults) nothing new. */
struct ScanBuffers
{
  struct Ray
  {
    octomap::point3d end;
    octomap::OcTreeKey key_end;
  };
  /** The keys of a run of points (consecutive repeats dropped), made on any thread. */
  struct KeyChunk
  {
    std::vector<KeyList> near;             // endpoint voxels inside the range cube, per slab class
    std::vector<octomap::OcTreeKey> far;   // endpoint voxels outside it (surely beyond max_range)
    octomap::OcTreeKey lo, hi;             // over the near keys and the far keys' cut ends
    std::size_t skipped;                   // points without a key
  };
  std::vector<KeyChunk> key_chunks;  // in point order; the first num_key_chunks are this scan's
  /** A helper thread's share of the endpoint dedupe, appended to the scan's lists after it. */
  struct DedupePart
  {
    std::vector<Ray> rays;
    std::vector<octomap::OcTreeKey> occupied;
    std::vector<std::int64_t> touched;
    std::size_t endpoints = 0;
  };
  std::size_t num_key_chunks = 0;
  std::vector<Ray> rays;                      // deduplicated rays to cast
  std::vector<octomap::OcTreeKey> occupied;
  std::vector<std::int64_t> touched;             // endpoint marks set while deduplicating
  std::vector<PerThread<IndexList>> free;     // per thread: mark indices of newly free voxels
  std::vector<PerThread<std::vector<std::uint64_t>>> parts;  // per thread: sorted update codes
  std::vector<std::uint64_t> codes, merged, scratch;
  // Sorting on the helper threads: their scratch and histograms, kept between scans like the rest.
  std::vector<PerThread<std::vector<std::uint64_t>>> thread_scratch;
  std::vector<PerThread<std::vector<std::size_t>>> thread_counts;
  std::vector<PerThread<DedupePart>> dedupe_parts;  // [0] unused: thread 0 writes the scan's lists
  DrainPieces drain;             // the grid's read-out on several threads
  std::vector<CodeRange> ranges;  // its pieces' codes, for the update (else the codes are in codes)

  void clear()
  {
    num_key_chunks = 0;
    codes.clear();
    ranges.clear();
    rays.clear();
    occupied.clear();
    touched.clear();
  }
};

namespace
{
/** Where a thread's share of the endpoint dedupe goes. */
struct EndpointLists
{
  std::vector<ScanBuffers::Ray>* rays;
  std::vector<octomap::OcTreeKey>* occupied;
  std::vector<std::int64_t>* touched;
  std::size_t endpoints;
};

/** The per-scan work, on either mark store (dense grid or hash map). */
struct Scan
{
  using Ray = ScanBuffers::Ray;
  const octomap::OcTree& tree;
  octomap::point3d origin;
  octomap::OcTreeKey key_origin;
  double max_range;    // < 0: unlimited
  double carve_stop;   // [m] free carving ends this far before each endpoint
  KeyBox crop;
  bool crop_enabled;
  ScanBuffers& buf;
  bool clip = true;                 // rays need clipToBox (see beginRay)
  std::size_t endpoint_voxels = 0;  // distinct endpoint voxels (incl. those too close to carve)
  unsigned slab_classes = 1;        // near keys' classes (slabClass): a power of two <= threads

  Ray cutRay(const octomap::point3d& endpoint) const
  {
    const octomap::point3d direction = (endpoint - origin).normalized();
    Ray r;
    r.end = origin + direction * float(max_range);
    r.key_end = tree.coordToKey(r.end);
    return r;
  }

  /**
   * Keys of points[first, last) (pointKeys) into pass->near (within reach voxels of the origin on
   * every axis) or pass->far, growing pass->lo/hi (starting at the origin's key) over the near
   * keys and the far keys' cut ends. Near keys go to pass->near[slabClass(key, slab_classes)], so
   * that dedupe's threads each read only their own keys.
   */
  void keysOf(const octomap::Pointcloud& points, std::size_t first, std::size_t last, double factor, long reach,
              ScanBuffers::KeyChunk* pass) const
  {
    switch (slab_classes)
    {
      case 1:
        return keysOf<1>(points, first, last, factor, reach, pass);
      case 2:
        return keysOf<2>(points, first, last, factor, reach, pass);
      default:
        return keysOf<kMaxSlabClasses>(points, first, last, factor, reach, pass);
    }
  }

  /** keysOf for kClasses == slab_classes: the output pointers and the box stay in registers. */
  template <unsigned kClasses>
  void keysOf(const octomap::Pointcloud& points, std::size_t first, std::size_t last, double factor, long reach,
              ScanBuffers::KeyChunk* pass) const
  {
    pass->far.clear();
    pass->near.resize(kClasses);
    octomap::OcTreeKey* out[kClasses];
    for (unsigned c = 0; c < kClasses; ++c)
    {
      pass->near[c].resize(last - first);
      out[c] = pass->near[c].data();
    }
    PointKeysOut keys;
    keys.lo = keys.hi = key_origin;
    pointKeys<kClasses>(&points[first], last - first, factor, key_origin, reach, out, &keys,
                        [pass](const octomap::OcTreeKey& k) { pass->far.push_back(k); });
    octomap::OcTreeKey lo = keys.lo, hi = keys.hi;
    const std::size_t skipped = keys.skipped;
    // Only a far key's cut end (within max_range) needs to be inside the grid.
    for (const octomap::OcTreeKey& k : pass->far)
      grow(&lo, &hi, cutRay(tree.keyToCoord(k)).key_end);
    for (unsigned c = 0; c < kClasses; ++c)
      pass->near[c].resize(std::size_t(out[c] - pass->near[c].data()));
    pass->lo = lo;
    pass->hi = hi;
    pass->skipped = skipped;
  }


  /** The ray to an in-range endpoint voxel's centre, shortened by carve_stop. @return false: nothing to carve. */
  bool endpointRay(const octomap::point3d& centre, const octomap::OcTreeKey& k, Ray* r) const
  {
    if (carve_stop <= 0.)
    {
      *r = { centre, k };
      return true;
    }
    const octomap::point3d d = centre - origin;
    const double length = d.norm();
    if (length <= carve_stop)
      return false;
    r->end = origin + d * float(1. - carve_stop / length);
    r->key_end = tree.coordToKey(r->end);
    return true;
  }

  /**
   * Keys of points on num_threads threads, in chunks of kPointsPerKeyChunk taken as they go, into
   * buf.key_chunks; *lo, *hi: the keys' box (see keysOf); *skipped: the points without a key.
   */
  void keysOfAll(const octomap::Pointcloud& points, double factor, long reach, int num_threads,
                 octomap::OcTreeKey* lo, octomap::OcTreeKey* hi, std::size_t* skipped) const
  {
    const std::size_t n = points.size();
    buf.num_key_chunks = (n + kPointsPerKeyChunk - 1) / kPointsPerKeyChunk;
    if (buf.key_chunks.size() < buf.num_key_chunks)
      buf.key_chunks.resize(buf.num_key_chunks);
    forEachOnThreads(num_threads, buf.num_key_chunks, [&](int, std::size_t c) {
      keysOf(points, c * kPointsPerKeyChunk, std::min(n, (c + 1) * kPointsPerKeyChunk), factor, reach,
             &buf.key_chunks[c]);
    });
    *lo = *hi = key_origin;
    *skipped = 0;
    for (std::size_t c = 0; c < buf.num_key_chunks; ++c)
    {
      const ScanBuffers::KeyChunk& chunk = buf.key_chunks[c];
      grow(lo, hi, chunk.lo);
      grow(lo, hi, chunk.hi);
      *skipped += chunk.skipped;
    }
  }

  /** Deduplicates endpoints and cut rays; marks occupied voxels. Single-threaded. */
  template <class Marks>
  void dedupe(Marks& marks)
  {
    EndpointLists out{ &buf.rays, &buf.occupied, &buf.touched, 0 };
    for (std::size_t c = 0; c < buf.num_key_chunks; ++c)
      for (const KeyList& keys : buf.key_chunks[c].near)
        dedupeNear(marks, keys, &out);
    endpoint_voxels += out.endpoints;
    dedupeFar();
  }

  /**
   * dedupe on slab_classes threads (> 1), the grid only: thread t takes the near keys of slab
   * class t (slabClass), so each cell is set by one thread (setBits is no atomic
   * read-modify-write); the rays, occupied and touched lists of threads 1.. are appended to
   * thread 0's (the cast, the read-out and the update do not depend on the order of those lists).
   * The far keys then go as in dedupe.
   */
  void dedupeOnThreads(VoxelMarkGrid& marks)
  {
    const int num_threads = int(slab_classes);
    auto& parts = buf.dedupe_parts;
    parts.resize(std::size_t(num_threads));
    onThreads(num_threads, [&](int t) {
      ScanBuffers::DedupePart& part = parts[std::size_t(t)].list;
      part.rays.clear();
      part.occupied.clear();
      part.touched.clear();
      EndpointLists out{ &part.rays, &part.occupied, &part.touched, 0 };
      if (t == 0)
        out = { &buf.rays, &buf.occupied, &buf.touched, 0 };
      for (std::size_t c = 0; c < buf.num_key_chunks; ++c)
        dedupeNear(marks, buf.key_chunks[c].near[std::size_t(t)], &out);
      part.endpoints = out.endpoints;
    });
    for (int t = 0; t < num_threads; ++t)
    {
      const ScanBuffers::DedupePart& part = parts[std::size_t(t)].list;
      endpoint_voxels += part.endpoints;
      if (t == 0)
        continue;
      buf.rays.insert(buf.rays.end(), part.rays.begin(), part.rays.end());
      buf.occupied.insert(buf.occupied.end(), part.occupied.begin(), part.occupied.end());
      buf.touched.insert(buf.touched.end(), part.touched.begin(), part.touched.end());
    }
    dedupeFar();
  }

  /** Endpoints outside the grid: deduplicated in a hash set (rare for a depth camera). */
  void dedupeFar()
  {
    std::unordered_set<std::uint64_t> far_seen;
    for (std::size_t c = 0; c < buf.num_key_chunks; ++c)
      for (const octomap::OcTreeKey& k : buf.key_chunks[c].far)
        if (far_seen.insert(packKey(k)).second)
        {
          buf.rays.push_back(cutRay(tree.keyToCoord(k)));
          ++endpoint_voxels;
        }
  }

  /** Near keys into *out (a thread's share of dedupe). */
  template <class Marks>
  void dedupeNear(Marks& marks, const KeyList& keys, EndpointLists* out) const
  {
    for (const octomap::OcTreeKey& k : keys)
    {
      const auto i = marks.index(k);
      if (marks.setBits(i, kMarkEndpointSeen) & kMarkEndpointSeen)
        continue;
      out->touched->push_back(i);
      ++out->endpoints;
      // Like insertPointCloud(discretize = true): the ray goes to the voxel centre.
      const octomap::point3d centre = tree.keyToCoord(k);
      if (max_range < 0. || (centre - origin).norm() <= max_range)
      {
        if (crop.contains(k))
        {
          marks.setBits(i, kMarkOccupied);
          out->occupied->push_back(k);
        }
        Ray r;
        if (endpointRay(centre, k, &r))
          out->rays->push_back(r);
      }
      else
        out->rays->push_back(cutRay(centre));  // deduplicated by endpoint voxel, as liboctomap does
    }
  }

  /**
   * Casts rays[first, last) on the grid, marking the voxels they cross free (drainMorton reads
   * them out: no list), the rays side by side (ray_lanes.h).
   */
  __attribute__((noinline)) void castOnGrid(VoxelMarkGrid& marks, std::size_t first, std::size_t last) const
  {
    GridStrides grid;
    marks.strides(grid.strides);
    grid.origin_index = marks.index(key_origin);
    std::uint8_t scratch = 0;
    const VoxelMarkGrid::FreeMarker marker = marks.freeMarker(&scratch);
    const std::vector<Ray>& rays = buf.rays;
    const auto begin = [&](std::size_t r, RayWalk* w) {
      const Ray& ray = rays[r];
      const std::int64_t end_index = marks.contains(ray.key_end) ? marks.index(ray.key_end) : -1;
      const RayStart start = beginRay(tree, origin, key_origin, ray.end, ray.key_end, end_index, crop, clip, grid, w);
      if (start == kNoVoxel)
        return false;
      marker.markFree(w->index);
      return start == kMoreVoxels;
    };
    walkRays(first, last, begin, marker);
  }

  /**
   * Casts rays[first, last) on the hash map, marking the voxels they cross free and appending
   * the mark indices of newly free voxels to *free_indices (with a crop box, also the odd voxel
   * just outside it at a face tie: sortedCodes drops those).
   * Each voxel is written to the output and the output advanced only if the voxel is new: the
   * branch on "new" was mispredicted often enough to cost a third of the casting time.
   */
  template <class Marks>
  __attribute__((noinline)) void cast(Marks& marks, std::size_t first, std::size_t last,
                                      IndexList* free_indices) const
  {
    static_assert(!std::is_same<Marks, VoxelMarkGrid>::value, "the grid casts in castOnGrid");
    GridStrides grid;
    marks.strides(grid.strides);
    grid.origin_index = marks.index(key_origin);
    std::uint8_t scratch = 0;
    auto marker = marks.freeMarker(&scratch);
    // The output in locals, not behind the vector (see VoxelMarkGrid::FreeMarker).
    std::size_t used = free_indices->size();
    free_indices->resize(std::max(free_indices->capacity(), used + 4096));
    std::int64_t* out = free_indices->data() + used;
    std::int64_t* out_end = free_indices->data() + free_indices->size();
    const auto visit = [&](std::int64_t i) {
      *out = i;
      out += marker.markFree(i);
    };
    const std::vector<Ray>& rays = buf.rays;
    for (std::size_t r = first; r < last; ++r)
    {
      const Ray& ray = rays[r];
      RayWalk w;
      const std::int64_t end_index = marks.contains(ray.key_end) ? marks.index(ray.key_end) : -1;
      const RayStart start = beginRay(tree, origin, key_origin, ray.end, ray.key_end, end_index, crop, clip, grid, &w);
      if (start == kNoVoxel)
        continue;
      // Room for every voxel the ray can cross: one per key step on each axis (and one more per
      // axis at a floating-point tie), plus the first.
      std::size_t room = 8;
      for (unsigned a = 0; a < 3; ++a)
        room += std::size_t(std::abs(int(ray.key_end[a]) - int(key_origin[a])));
      if (std::size_t(out_end - out) < room)
      {
        used = std::size_t(out - free_indices->data());
        free_indices->resize(std::max(2 * free_indices->size(), used + room));
        out = free_indices->data() + used;
        out_end = free_indices->data() + free_indices->size();
      }
      visit(w.index);
      if (start != kMoreVoxels)
        continue;
      RayWalk walk = w;  // w's address went to beginRay: a copy stays in registers
      for (std::int64_t n = walk.safe_steps; n > 0; --n)
      {
        stepOnly(walk);
        visit(walk.index);
      }
      while (stepWalk(walk, visit))
      {
      }
    }
    free_indices->resize(std::size_t(out - free_indices->data()));
  }
};

/** A block of rays' next chunk, alone on its cache line (the threads take chunks from it). */
struct alignas(64) ChunkCursor
{
  std::atomic<std::size_t> next;
  std::size_t end;
};

/**
 * Rays on n threads (n - 1 helpers, one is the caller); each thread deduplicates via the marks.
 * Threads take chunks of kRaysPerChunk consecutive rays (rays are in image order: a few image
 * rows), so neighbouring rays, which cross mostly the same voxels, are cast by the same thread and
 * the threads rarely write the same cache lines of the marks (interleaved rays did, all the time).
 * Thread t starts on block t of n blocks of chunks, as far from the other threads' images rows
 * as can be (chunks taken in turn from one list put the threads on neighbouring rows, whose new
 * marks share cache lines); a thread done with its block takes chunks from the next blocks,
 * which balances long and short rays and a thread that waits for a core.
 */
template <class Marks, class First>
void castAll(const Scan& scan, Marks& marks, int n, const First& first_on_thread0)
{
  auto& free = scan.buf.free;
  free.resize(n);
  for (auto& f : free)
    f.list.clear();
  const std::size_t num_rays = scan.buf.rays.size();
  const std::size_t chunks = (num_rays + kRaysPerChunk - 1) / kRaysPerChunk;
  std::vector<ChunkCursor> blocks(static_cast<std::size_t>(n));
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    blocks[b].next.store(chunks * b / blocks.size(), std::memory_order_relaxed);
    blocks[b].end = chunks * (b + 1) / blocks.size();
  }
  onThreads(n, [&](int t) {
    if (t == 0)
      first_on_thread0();
    for (std::size_t k = 0; k < blocks.size(); ++k)
    {
      ChunkCursor& block = blocks[(std::size_t(t) + k) % blocks.size()];
      for (std::size_t c = block.next.fetch_add(1, std::memory_order_relaxed); c < block.end;
           c = block.next.fetch_add(1, std::memory_order_relaxed))
      {
        const std::size_t first = c * kRaysPerChunk, last = std::min(first + kRaysPerChunk, num_rays);
        if constexpr (std::is_same<Marks, VoxelMarkGrid>::value)
          scan.castOnGrid(marks, first, last);
        else
          scan.cast(marks, first, last, &free[t].list);
      }
    }
  });
}

/** Turns one thread's free voxels (and, for thread 0, the occupied keys) into sorted codes; clears their marks. */
template <class Marks>
void sortedCodes(const IndexList& free_indices, const std::vector<octomap::OcTreeKey>* occupied,
                 const KeyBox* crop, Marks& marks, std::vector<std::uint64_t>* codes, std::vector<std::uint64_t>* scratch,
                 std::vector<std::size_t>* count = nullptr)
{
  codes->clear();
  codes->reserve(free_indices.size() + (occupied ? occupied->size() : 0));
  for (std::int64_t i : free_indices)
  {
    const octomap::OcTreeKey k = marks.keyOf(i);
    if (!crop || crop->contains(k))
      codes->push_back(updateCode(k, false));
    marks.clear(i);
  }
  if (occupied)
    for (const octomap::OcTreeKey& k : *occupied)
      codes->push_back(updateCode(k, true));
  if (count)
    sortCodes(codes, scratch, count);
  else
    sortCodes(codes, scratch);
}

/** Builds the sorted update codes (per thread, then merged) into buf.codes and leaves the marks all zero again. */
template <class Marks>
void collectCodes(Scan& scan, Marks& marks, bool parallel, IntegrationStats* stats)
{
  ScanBuffers& buf = scan.buf;
  const std::size_t n = buf.free.size();
  buf.parts.resize(n);
  std::vector<std::thread> threads;
  auto& scratch = buf.thread_scratch;
  auto& counts = buf.thread_counts;
  scratch.resize(n > 1 ? n - 1 : 0);
  counts.resize(scratch.size());
  const KeyBox* crop = scan.crop_enabled ? &scan.crop : nullptr;
  for (std::size_t t = 1; t < n; ++t)
  {
    if (parallel)
      threads.emplace_back(
          [&, t] {
            sortedCodes(buf.free[t].list, nullptr, crop, marks, &buf.parts[t].list, &scratch[t - 1].list,
                        &counts[t - 1].list);
          });
    else
      sortedCodes(buf.free[t].list, nullptr, crop, marks, &buf.parts[t].list, &buf.scratch);
  }
  sortedCodes(buf.free[0].list, &buf.occupied, crop, marks, &buf.parts[0].list, &buf.scratch);
  for (std::thread& t : threads)
    t.join();
  marks.clearEach(buf.touched);
  buf.codes.swap(buf.parts[0].list);
  for (std::size_t t = 1; t < n; ++t)
  {
    const std::vector<std::uint64_t>& part = buf.parts[t].list;
    buf.merged.resize(buf.codes.size() + part.size());
    std::merge(buf.codes.begin(), buf.codes.end(), part.begin(), part.end(), buf.merged.begin());
    buf.codes.swap(buf.merged);
  }
  if (n > 1)  // two threads may have marked the same voxel free at the same moment (markFree)
    buf.codes.erase(std::unique(buf.codes.begin(), buf.codes.end()), buf.codes.end());
  stats->occupied_updates = buf.occupied.size();
  stats->free_updates = buf.codes.size() - buf.occupied.size();
}

template <class Marks>
void runScan(Scan& scan, Marks& marks, int threads, IntegrationStats* stats, StageClock* t)
{
  scan.dedupe(marks);
  stats->unique_endpoints = scan.endpoint_voxels;
  double prepare_ms, prepare_cpu_ms;
  t->lap(&prepare_ms, &prepare_cpu_ms);
  stats->prepare_ms += prepare_ms;
  stats->prepare_cpu_ms += prepare_cpu_ms;
  castAll(scan, marks, threads, [] {});
  t->lap(&stats->cast_ms, &stats->cast_cpu_ms);
  // Clearing marks from several threads is safe: every thread only writes zeros (relaxed stores).
  collectCodes(scan, marks, threads > 1, stats);
  t->lap(&stats->sort_ms, &stats->sort_cpu_ms);
}

/** The grid holds every marked voxel: read them out in order instead of sorting cast lists. */
void runScan(Scan& scan, VoxelMarkGrid& marks, int threads, IntegrationStats* stats, StageClock* t)
{
  if (scan.slab_classes > 1)
    scan.dedupeOnThreads(marks);
  else
    scan.dedupe(marks);
  stats->unique_endpoints = scan.endpoint_voxels;
  double prepare_ms, prepare_cpu_ms;
  t->lap(&prepare_ms, &prepare_cpu_ms);
  stats->prepare_ms += prepare_ms;
  stats->prepare_cpu_ms += prepare_cpu_ms;
  // The cover pass reads the rays and endpoint marks only, never a cell: beside the casting.
  castAll(scan, marks, threads, [&] {
    double origin_key[3];
    for (unsigned a = 0; a < 3; ++a)
      origin_key[a] = double(scan.origin(a)) / scan.tree.getResolution() + 32768.;
    coverBricks(marks, origin_key, scan.buf.rays, [](const ScanBuffers::Ray& r) { return r.key_end; },
                scan.buf.touched);
  });
  t->lap(&stats->cast_ms, &stats->cast_cpu_ms);
  ScanBuffers& buf = scan.buf;
  buf.codes.clear();
  buf.ranges.clear();
  const KeyBox* crop = scan.crop_enabled ? &scan.crop : nullptr;
  std::size_t updates = 0;
  if (threads > 1)
  {
    drainMortonPieces(marks, crop, threads, &buf.drain);
    for (std::size_t i = 0; i < buf.drain.corners.size(); ++i)
    {
      const std::vector<std::uint64_t>& piece = buf.drain.codes[i];
      buf.ranges.push_back({ piece.data(), piece.data() + piece.size() });
    }
    updates = buf.drain.total;
  }
  else
  {
    drainMorton(marks, crop, &buf.codes);
    updates = buf.codes.size();
  }
  stats->occupied_updates = buf.occupied.size();
  stats->free_updates = updates - buf.occupied.size();
  t->lap(&stats->sort_ms, &stats->sort_cpu_ms);
}
}  // namespace

FastIntegrator::FastIntegrator(const IntegratorConfig& config)
  : config_(config)
  , grid_(new VoxelMarkGrid)
  , buffers_(new ScanBuffers)
  , projective_(new ProjectivePass)
  , update_(new ParallelUpdate)
{
  config_.validate();
}

FastIntegrator::~FastIntegrator() = default;

std::unique_ptr<octomap::OcTree> FastIntegrator::makeTree() const
{
  auto tree = std::make_unique<octomap::OcTree>(config_.resolution_m);
  applySensorModel(*tree);
  return tree;
}

void FastIntegrator::applySensorModel(octomap::OcTree& tree) const
{
  tree.setProbHit(config_.sensor_model.prob_hit);
  tree.setProbMiss(config_.sensor_model.prob_miss);
  tree.setClampingThresMin(config_.sensor_model.clamp_min);
  tree.setClampingThresMax(config_.sensor_model.clamp_max);
}

void FastIntegrator::setSensorModel(const SensorModelConfig& model)
{
  IntegratorConfig next = config_;
  next.sensor_model = model;
  next.validate();
  config_ = next;
}

IntegrationStats FastIntegrator::integrate(const octomap::Pointcloud& points_world, const octomap::point3d& origin,
                                           octomap::OcTree& tree, std::vector<CellChange>* changes)
{
  if (changes)
    changes->clear();
  if (std::fabs(tree.getResolution() - config_.resolution_m) > 1e-9)
    throw std::invalid_argument("FastIntegrator: tree resolution " + std::to_string(tree.getResolution()) +
                                " m differs from the configured " + std::to_string(config_.resolution_m) + " m");
  buffers_->clear();
  Scan scan{ tree,  origin, {}, config_.sensor_model.max_range_m, config_.carve_stop_before_endpoint_m, {},
             bool(config_.crop), *buffers_ };
  if (!finite(origin) || !tree.coordToKeyChecked(origin, scan.key_origin))
    throw std::invalid_argument("FastIntegrator: sensor origin is not finite or outside the tree's range");

  octomap::OcTreeKey crop_lo(0, 0, 0), crop_hi(0xffff, 0xffff, 0xffff);
  if (config_.crop && !(tree.coordToKeyChecked(config_.crop->min, crop_lo) &&
                        tree.coordToKeyChecked(config_.crop->max, crop_hi)))
    throw std::invalid_argument("FastIntegrator: crop box is outside the tree's coordinate range");
  scan.crop = KeyBox::fromKeys(tree, crop_lo, crop_hi);

  IntegrationStats stats;
  StageClock t;
  stats.input_points = points_world.size();
  // Voxels farther than this from the origin (Chebyshev, in voxels) are surely beyond max_range.
  const long reach = scan.max_range < 0. ? 1L << 17 : long(std::ceil(scan.max_range / tree.getResolution())) + 2;
  const double factor = 1. / tree.getResolution();
  // Chunks taken as the threads go: a static half each made the frame wait up to 10 ms for a
  // thread that waited for a core on a busy machine.
  while (scan.slab_classes * 2 <= std::min(unsigned(config_.num_threads), kMaxSlabClasses))
    scan.slab_classes *= 2;
  octomap::OcTreeKey lo, hi;
  scan.keysOfAll(points_world, factor, reach, config_.num_threads, &lo, &hi, &stats.skipped_points);

  t.lap(&stats.prepare_ms, &stats.prepare_cpu_ms);
  for (unsigned i = 0; i < 3; ++i)
  {
    // One voxel of margin: traversals may overshoot their end voxel by one at floating-point ties.
    lo[i] = lo[i] > 0 ? lo[i] - 1 : 0;
    hi[i] = hi[i] < 0xffff ? hi[i] + 1 : 0xffff;
  }
  // Uncropped, the box is the whole key space: rays whose voxels stay a few keys inside it lie
  // inside its faces by far more than any rounding.
  scan.clip = scan.crop_enabled;
  for (unsigned i = 0; i < 3; ++i)
    scan.clip = scan.clip || lo[i] < 4 || hi[i] > 0xffff - 4;
  if (grid_->reset(lo, hi, kMaxGridCells))
    runScan(scan, *grid_, config_.num_threads, &stats, &t);
  else
  {
    VoxelMarkMap map;  // not thread-safe: one thread
    runScan(scan, map, 1, &stats, &t);
  }
  if (buffers_->ranges.empty())
    update_->apply(tree, buffers_->codes, config_.num_threads, changes);
  else
    update_->apply(tree, buffers_->ranges, config_.num_threads, changes);
  t.lap(&stats.update_ms, &stats.update_cpu_ms);
  return stats;
}

}  // namespace builder
}  // namespace spatial_change_detection
