#include "tracked_planner/terrain/map_conditioning.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/column_runs.h"
#include "tracked_planner/terrain/octree_edit.h"

namespace tracked_planner::terrain {
namespace {

using Run = ColumnRuns::Run;

// Hole filling passes at most (each costs one pass over the columns).
constexpr int kMaxHolePasses = 8;
// Where below a hole's supports and the hole itself a drop is looked for (m): past range
// noise and stray voxels under a floor, within a trench's depth.
constexpr double kRimFrom = 0.2;
constexpr double kRimDepth = 1.0;

// Column (x, y) of a grid and the columns around it. Maps made from one another share the
// grid and its indices; a lookup by offset skips the bounds checks when every column within
// `margin` of (x, y) is on the grid (the lookups are most of conditioning's work).
class Around {
 public:
  Around(const ColumnRuns& grid, int x, int y, int margin)
      : x_(x),
        y_(y),
        ny_(grid.sizeY()),
        index_(static_cast<std::ptrdiff_t>(x - grid.x0()) * grid.sizeY() + (y - grid.y0())),
        inside_(x - margin >= grid.x0() && x + margin < grid.x0() + grid.sizeX() &&
                y - margin >= grid.y0() && y + margin < grid.y0() + grid.sizeY()) {}
  // The runs of column (x + dx, y + dy) of `map`, on this grid; |dx|, |dy| <= margin.
  ColumnRuns::Span runs(const ColumnRuns& map, int dx, int dy) const {
    return inside_ ? map.runsAt(static_cast<std::size_t>(index_ + dx * ny_ + dy))
                   : map.runs(x_ + dx, y_ + dy);
  }

 private:
  int x_, y_;
  std::ptrdiff_t ny_, index_;
  bool inside_;
};

// True when the column has a cell in lo .. hi.
bool anyCellIn(ColumnRuns::Span column, int lo, int hi) {
  for (const Run& r : column) {
    if (r.first > hi) return false;
    if (r.second >= lo) return true;
  }
  return false;
}

// True when the column has a top (a run's highest cell) in lo .. hi.
bool anyTopIn(ColumnRuns::Span column, int lo, int hi) {
  for (const Run& r : column) {
    if (r.second > hi) return false;
    if (r.second >= lo) return true;
  }
  return false;
}

// A top cell with at most one of its eight horizontal neighbours occupied and the nine cells
// above it empty: a return in the air (dust, vegetation, the robot's own returns) or a single
// noisy sample sticking one cell out of a floor. Unless it is sparse ground: at most one top
// near its level (within one cell) among the eight, but two or more in the ring out to `reach`
// columns, the reach of hole filling, which joins it to them (points further apart than the
// voxels leave most ground samples without neighbours).
bool isolatedTop(const ColumnRuns& columns, const Around& at, int z, int reach) {
  int lateral = 0, near_level = 0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const ColumnRuns::Span column = at.runs(columns, dx, dy);
      if (anyCellIn(column, z + 1, z + 1)) return false;
      if (dx == 0 && dy == 0) continue;
      if (anyCellIn(column, z, z) && ++lateral > 1) return false;
      if (anyTopIn(column, z - 1, z)) ++near_level;
    }
  }
  if (near_level > 1) return true;
  int ring = 0;
  for (int dx = -reach; dx <= reach; ++dx) {
    for (int dy = -reach; dy <= reach; ++dy) {
      if (std::max(std::abs(dx), std::abs(dy)) < 2) continue;
      if (anyTopIn(at.runs(columns, dx, dy), z - 1, z + 1) && ++ring > 1) return false;
    }
  }
  return true;
}

// The median of the tops on this level (own top and the neighbours' tops within one cell of
// it) over the 3 x 3 columns around (x, y), or z itself with fewer than five of them. A floor
// whose noise straddles a voxel boundary has tops one cell up or down at random; the median
// puts them back on the floor while edges of two cells or more are out of its reach.
int medianTop(const ColumnRuns& columns, const Around& at, int z) {
  int count[3] = {0, 0, 0};  // tops at z - 1, z, z + 1
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (const auto& run : at.runs(columns, dx, dy)) {
        if (std::abs(run.second - z) <= 1) {
          ++count[run.second - z + 1];
          break;
        }
      }
    }
  }
  // The (n / 2)-th smallest of n tops, by their counts.
  const int n = count[0] + count[1] + count[2];
  if (n < 5) return z;
  if (n / 2 < count[0]) return z - 1;
  return n / 2 < count[0] + count[1] ? z : z + 1;
}

// Collects new columns on the grid of `like`, column by column in index order, each one's
// cells ascending.
class RunsBuilder {
 public:
  explicit RunsBuilder(const ColumnRuns& like) : like_(like) {
    const std::size_t columns = static_cast<std::size_t>(like.sizeX()) * like.sizeY();
    begin_.reserve(columns + 1);
    begin_.push_back(0);
    // About as many runs as `like` has: no regrowth.
    if (columns > 0) {
      runs_.reserve(
          static_cast<std::size_t>(like.runsAt(columns - 1).end() - like.runsAt(0).begin()) + 64);
    }
  }
  // Cells lo .. hi (none when hi < lo), above this column's cells so far.
  void addRange(int lo, int hi) {
    if (hi < lo) return;
    if (runs_.size() > begin_.back() && runs_.back().second + 1 == lo) {
      runs_.back().second = hi;
    } else {
      runs_.emplace_back(lo, hi);
    }
  }
  std::size_t numRuns() const { return runs_.size(); }
  // Columns from .. to - 1 of a map on this grid, as they are (a block copy).
  void copyColumns(const ColumnRuns& in, std::size_t from, std::size_t to) {
    if (from >= to) return;
    const Run* base = in.runsAt(from).begin();
    const std::size_t shift = runs_.size(), first = begin_.size();
    runs_.insert(runs_.end(), base, in.runsAt(to - 1).end());
    begin_.resize(first + (to - from));
    for (std::size_t c = from; c < to; ++c)
      begin_[first + (c - from)] = static_cast<std::uint32_t>(shift + (in.runsAt(c).end() - base));
  }
  void endColumn() { begin_.push_back(static_cast<std::uint32_t>(runs_.size())); }
  ColumnRuns finish() {
    return ColumnRuns(like_.x0(), like_.y0(), like_.sizeX(), like_.sizeY(), std::move(begin_),
                      std::move(runs_));
  }

 private:
  const ColumnRuns& like_;
  std::vector<std::uint32_t> begin_;
  std::vector<Run> runs_;
};

// Cells from `top` down to depth_cells below it, not into the run below (whose top is
// below_top), added to `out`.
void addSolid(int top, int bottom, int below_top, int depth_cells, RunsBuilder* out) {
  out->addRange(std::max({std::min(bottom, top - depth_cells + 1), below_top + 1}), top);
}

// Drops isolated tops and moves noisy ones (both decided on `in` as it is, so the result does
// not depend on the order of the columns), and makes every top solid depth_cells down.
// `evaluate` (grid order; empty: every column) limits the work to the flagged columns, the
// others are copied as they are. Flags in `changed` the columns whose tops it changed (moved,
// dropped, or merged into the run above).
ColumnRuns cleanTops(const ColumnRuns& in, bool drop_isolated, int reach, bool smooth_tops,
                     int depth_cells, const std::vector<char>& evaluate, std::vector<char>* changed,
                     ConditioningReport* report) {
  RunsBuilder out(in);
  changed->assign(static_cast<std::size_t>(in.sizeX()) * in.sizeY(), 0);
  std::size_t i = 0, copy_from = 0;  // columns copy_from .. i - 1 are copied as they are
  for (int x = in.x0(); x < in.x0() + in.sizeX(); ++x) {
    for (int y = in.y0(); y < in.y0() + in.sizeY(); ++y, ++i) {
      const ColumnRuns::Span runs = in.runsAt(i);
      if (runs.empty() || (!evaluate.empty() && !evaluate[i])) continue;
      out.copyColumns(in, copy_from, i);
      copy_from = i + 1;
      const Around at(in, x, y, std::max(1, reach));
      const std::size_t runs_before = out.numRuns();
      bool moved = false;
      int below_top = std::numeric_limits<int>::min();  // top of the (new) run below
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const auto [bottom, old_top] = runs[r];
        int top = old_top;
        if (drop_isolated && isolatedTop(in, at, top, reach)) {
          ++report->dropped;
          moved = true;
          if (top == bottom) continue;  // the run was that one cell
          --top;
        } else if (smooth_tops) {
          const int median = medianTop(in, at, top);
          // Raising must leave a free cell under the run above.
          if (median < top ||
              (median > top && (r + 1 == runs.size() || runs[r + 1].first > top + 2))) {
            ++report->moved;
            moved = true;
            top = median;
          }
        }
        addSolid(top, bottom, below_top, depth_cells, &out);
        below_top = top;
      }
      if (moved || out.numRuns() - runs_before != runs.size()) (*changed)[i] = 1;
      out.endColumn();
    }
  }
  out.copyColumns(in, copy_from, i);
  return out.finish();
}

// The columns a median pass must evaluate after a pass whose changed tops are flagged in
// `changed`: those with a flagged column among their 3 x 3, and any with a run shorter than
// depth_cells (which the pass would make solid). Every other column took "stay" in the last
// pass on the same tops around it, and its runs are solid, so the pass would copy it.
std::vector<char> columnsToEvaluate(const ColumnRuns& in, const std::vector<char>& changed,
                                    int depth_cells) {
  const int nx = in.sizeX(), ny = in.sizeY();
  std::vector<char> out(changed.size(), 0);
  for (auto it = std::find(changed.begin(), changed.end(), 1); it != changed.end();
       it = std::find(it + 1, changed.end(), 1)) {
    const auto i = static_cast<std::size_t>(it - changed.begin());
    const int u = static_cast<int>(i / ny), v = static_cast<int>(i % ny);
    for (int a = std::max(0, u - 1); a <= std::min(nx - 1, u + 1); ++a) {
      for (int b = std::max(0, v - 1); b <= std::min(ny - 1, v + 1); ++b)
        out[static_cast<std::size_t>(a) * ny + b] = 1;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i]) continue;
    for (const Run& r : in.runsAt(i)) {
      if (r.second - r.first + 1 < depth_cells) out[i] = 1;
    }
  }
  return out;
}

// What a hole is: at most `max_cells` columns across; ground around it, not the rim of a drop.
struct HoleRule {
  int max_cells = 0;
  int rim_from = 0;  // cells below a top from which the map as it came must be empty ...
  int rim_to = 0;    // ... down to this many cells below it
};

// True when the map as it came has a cell in its column (`raw`) from rule.rim_from to
// rule.rim_to cells below z: the face of a drop (a trench's or step's wall, sampled) or its
// bottom. Ground is thin there; conditioning makes it solid only solid_depth down.
bool dropBelow(ColumnRuns::Span raw, int z, const HoleRule& rule) {
  return anyCellIn(raw, z - rule.rim_to, z - rule.rim_from);
}

// The height a hole at column (x, y) is filled at, or INT_MIN. A line through it (x, y or a
// diagonal) bridges it when the nearest tops on either side, at most `max_cells` columns of
// hole apart, lie within one cell of each other, neither is the rim of a drop, and the column
// has no cell within one cell of their interpolated height nor a drop below it. It takes two
// lines: a crack or a patch of dropout is crossed by several, a noisy sample of a trench's
// wall near its rim makes a bridge along one line only. The shortest bridge gives the height.
// A trench's rims are walls, so no trench is bridged, however it falls on the voxels (at
// 0.1 m a 0.3 m trench can leave a single empty column).
int holeFill(const ColumnRuns& in, const ColumnRuns& raw, const Around& at, const HoleRule& rule) {
  const int max_cells = rule.max_cells;
  const ColumnRuns::Span here = at.runs(in, 0, 0);
  static constexpr int kLines[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  int best = std::numeric_limits<int>::min(), best_span = max_cells + 1, lines = 0;
  for (const auto& d : kLines) {
    int line_span = max_cells + 1, line_height = 0;
    for (int a = 1; a <= max_cells && a < line_span; ++a) {
      for (const Run& p : at.runs(in, a * d[0], a * d[1])) {
        const int tp = p.second;
        if (anyCellIn(here, tp - 1, tp + 1)) continue;  // no hole at this level
        if (dropBelow(at.runs(raw, a * d[0], a * d[1]), tp, rule)) continue;
        for (int b = 1; a + b - 1 <= max_cells && a + b - 1 < line_span; ++b) {
          bool found = false;
          for (const Run& q : at.runs(in, -b * d[0], -b * d[1])) {
            const int tq = q.second;
            if (std::abs(tq - tp) > 1) continue;
            if (dropBelow(at.runs(raw, -b * d[0], -b * d[1]), tq, rule)) continue;
            const int h =
                static_cast<int>(std::lround(tp + static_cast<double>(tq - tp) * a / (a + b)));
            if (anyCellIn(here, h - 1, h + 1) || dropBelow(at.runs(raw, 0, 0), h, rule)) continue;
            line_height = h;
            line_span = a + b - 1;
            found = true;
            break;
          }
          if (found) break;
        }
      }
    }
    if (line_span > max_cells) continue;
    ++lines;
    if (line_span < best_span) best = line_height, best_span = line_span;
  }
  return lines >= 2 ? best : std::numeric_limits<int>::min();
}

// Fills every hole of `map` (holeFill(), decided on the map as it is) solid depth_cells
// down, looking only at the columns flagged in `active` (grid order; empty: all of them).
// Flags in `next` the columns a fill here can make bridgeable (within max_cells of one), and
// in `filled` (kept flags) the columns it filled. False when it filled none.
bool fillHoles(ColumnRuns* map, const ColumnRuns& raw, const HoleRule& rule, int depth_cells,
               const std::vector<char>& active, std::vector<char>* next, std::vector<char>* filled,
               ConditioningReport* report) {
  const ColumnRuns& in = *map;
  const int nx = in.sizeX(), ny = in.sizeY(), k = rule.max_cells;
  next->assign(static_cast<std::size_t>(nx) * ny, 0);
  const std::size_t size = static_cast<std::size_t>(nx) * ny;
  std::vector<std::pair<std::size_t, int>> fills;  // column index and height, ascending
  for (std::size_t i = 0; i < size; ++i) {
    if (!active.empty()) {  // to the next flagged column
      i = static_cast<std::size_t>(std::find(active.begin() + i, active.end(), 1) - active.begin());
      if (i == size) break;
    }
    const int cx = static_cast<int>(i / ny), cy = static_cast<int>(i % ny);
    const int h = holeFill(in, raw, Around(in, in.x0() + cx, in.y0() + cy, k), rule);
    if (h == std::numeric_limits<int>::min()) continue;
    fills.emplace_back(i, h);
    (*filled)[i] = 1;
    for (int u = std::max(0, cx - k); u <= std::min(nx - 1, cx + k); ++u) {
      for (int v = std::max(0, cy - k); v <= std::min(ny - 1, cy + k); ++v)
        (*next)[static_cast<std::size_t>(u) * ny + v] = 1;
    }
  }
  if (fills.empty()) return false;
  RunsBuilder out(in);
  std::size_t copy_from = 0;
  for (const auto& [i, h] : fills) {
    out.copyColumns(in, copy_from, i);
    copy_from = i + 1;
    const ColumnRuns::Span runs = in.runsAt(i);
    int below_top = std::numeric_limits<int>::min();
    bool done = false;  // the fill added
    for (const Run& r : runs) {
      if (!done && r.first > h) {  // the fill goes below this run
        addSolid(h, h, below_top, depth_cells, &out);
        below_top = h;
        done = true;
      }
      out.addRange(std::max(r.first, below_top + 1), r.second);
      below_top = std::max(below_top, r.second);
    }
    if (!done) addSolid(h, h, below_top, depth_cells, &out);
    out.endColumn();
  }
  out.copyColumns(in, copy_from, size);
  report->filled += fills.size();
  *map = out.finish();
  return true;
}

// Drops floating clusters: 26-connected sets of at most max_cells occupied cells whose runs
// stand gap_cells or more above the run below them, that touch no column's lowest run (nor a
// run resting on the one below) and have nothing from two to free_cells cells above their runs
// in the 3 x 3 columns around them. Decided on `in` as it is (a cluster's fate does not depend
// on the order of the columns); a flood stops as soon as its cluster proves too large or
// grounded, so the work is bounded by max_cells per run above another.
ColumnRuns dropFloating(const ColumnRuns& in, int max_cells, int free_cells, int gap_cells,
                        ConditioningReport* report) {
  const int nx = in.sizeX(), ny = in.sizeY();
  const std::size_t size = static_cast<std::size_t>(nx) * ny;
  if (size == 0 || max_cells <= 0) return in;
  const Run* base = in.runsAt(0).begin();
  const auto total = static_cast<std::size_t>(in.runsAt(size - 1).end() - base);
  enum : char { kUnknown = 0, kKeep, kDrop, kVisiting };
  std::vector<char> state(total, kUnknown);
  std::vector<std::size_t> cluster;  // global run indices of the current flood
  std::vector<int> cluster_x, cluster_y;
  bool any_dropped = false;
  for (int cx = 0; cx < nx; ++cx) {
    for (int cy = 0; cy < ny; ++cy) {
      const ColumnRuns::Span runs = in.runsAt(static_cast<std::size_t>(cx) * ny + cy);
      for (std::size_t r = 1; r < runs.size(); ++r) {  // a column's lowest run stands
        const auto start = static_cast<std::size_t>(&runs[r] - base);
        if (state[start] != kUnknown) continue;
        if (runs[r].first - runs[r - 1].second - 1 < gap_cells) continue;  // rests on the run below
        cluster.assign(1, start);
        cluster_x.assign(1, cx);
        cluster_y.assign(1, cy);
        state[start] = kVisiting;
        int cells = runs[r].second - runs[r].first + 1;
        bool keep = cells > max_cells;
        for (std::size_t k = 0; k < cluster.size() && !keep; ++k) {
          const Run& run = base[cluster[k]];
          const int x = cluster_x[k], y = cluster_y[k];
          for (int dx = -1; dx <= 1 && !keep; ++dx) {
            for (int dy = -1; dy <= 1 && !keep; ++dy) {
              if (x + dx < 0 || x + dx >= nx || y + dy < 0 || y + dy >= ny) continue;
              const ColumnRuns::Span col =
                  in.runsAt(static_cast<std::size_t>(x + dx) * ny + (y + dy));
              if (free_cells > 1 && anyCellIn(col, run.second + 2, run.second + free_cells)) {
                keep = true;  // something above: a structure, not a return in the air
                break;
              }
              for (std::size_t q = 0; q < col.size() && !keep; ++q) {
                if (col[q].first > run.second + 1) break;
                if (col[q].second < run.first - 1) continue;
                const auto id = static_cast<std::size_t>(&col[q] - base);
                if (state[id] == kVisiting) continue;
                if (q == 0 || state[id] == kKeep ||
                    col[q].first - col[q - 1].second - 1 < gap_cells) {
                  keep = true;  // grounded, or part of a cluster already kept
                  break;
                }
                cells += col[q].second - col[q].first + 1;
                if (cells > max_cells) {
                  keep = true;
                  break;
                }
                state[id] = kVisiting;
                cluster.push_back(id);
                cluster_x.push_back(x + dx);
                cluster_y.push_back(y + dy);
              }
            }
          }
        }
        for (std::size_t id : cluster)
          state[id] = keep ? kKeep : kDrop;
        if (!keep) {
          report->floating += static_cast<std::size_t>(cells);
          any_dropped = true;
        }
      }
    }
  }
  if (!any_dropped) return in;
  RunsBuilder out(in);
  for (std::size_t i = 0; i < size; ++i) {
    for (const Run& run : in.runsAt(i)) {
      if (state[static_cast<std::size_t>(&run - base)] != kDrop)
        out.addRange(run.first, run.second);
    }
    out.endColumn();
  }
  return out.finish();
}

// Appends to add/remove the cells of column (x, y) that `after` has and `before` has not, and
// the other way round; both sorted.
void diffColumn(const ColumnRuns& before, const ColumnRuns& after, int x, int y,
                std::vector<octomap::OcTreeKey>* add, std::vector<octomap::OcTreeKey>* remove) {
  auto key = [x, y](int z) {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                              static_cast<octomap::key_type>(z));
  };
  const ColumnRuns::Span a = before.runs(x, y), b = after.runs(x, y);
  std::size_t i = 0, j = 0;
  int za = a.empty() ? 0 : a[0].first, zb = b.empty() ? 0 : b[0].first;
  // Walks both cell sequences in step.
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && za < zb)) {
      remove->push_back(key(za));
      if (za++ == a[i].second && ++i < a.size()) za = a[i].first;
    } else if (i == a.size() || zb < za) {
      add->push_back(key(zb));
      if (zb++ == b[j].second && ++j < b.size()) zb = b[j].first;
    } else {
      if (za++ == a[i].second && ++i < a.size()) za = a[i].first;
      if (zb++ == b[j].second && ++j < b.size()) zb = b[j].first;
    }
  }
}

}  // namespace

ConditioningReport conditionMap(octomap::OcTree& tree, const ConditioningSettings& settings) {
  if (!std::isfinite(settings.solid_depth) || settings.solid_depth < 0.0) {
    throw Error(Status::kInvalidInput, "solid_depth must be finite and >= 0");
  }
  if (!std::isfinite(settings.max_hole) || settings.max_hole < 0.0) {
    throw Error(Status::kInvalidInput, "max_hole must be finite and >= 0");
  }
  if (!std::isfinite(settings.floating_gap) || settings.floating_gap < 0.0 ||
      !std::isfinite(settings.floating_free_above) || settings.floating_free_above < 0.0) {
    throw Error(Status::kInvalidInput,
                "floating_gap and floating_free_above must be finite and >= 0");
  }
  if (settings.max_floating_cells < 0) {
    throw Error(Status::kInvalidInput, "max_floating_cells must be >= 0");
  }
  if (settings.median_passes < 1 || settings.median_passes > 10) {
    throw Error(Status::kInvalidInput, "median_passes must be 1 to 10");
  }
  ConditioningReport report;
  const ColumnRuns columns(tree);
  const double res = tree.getResolution();
  const auto in_cells = [res](double metres) {
    return static_cast<int>(std::ceil(metres / res - 1e-9));
  };
  const int depth_cells = in_cells(settings.solid_depth);
  HoleRule rule;
  rule.max_cells = static_cast<int>(std::floor(settings.max_hole / res + 1e-9));
  rule.rim_from = in_cells(kRimFrom) + 1;
  rule.rim_to = in_cells(kRimDepth);
  // Before anything else: making tops solid would join a return to the floor under it.
  const ColumnRuns grounded =
      dropFloating(columns, settings.max_floating_cells, in_cells(settings.floating_free_above),
                   std::max(1, in_cells(settings.floating_gap)), &report);
  std::vector<char> changed;  // columns whose tops changed since the last median pass
  ColumnRuns result = cleanTops(grounded, settings.drop_isolated, rule.max_cells,
                                settings.smooth_tops, depth_cells, {}, &changed, &report);
  // Each pass fills what the last one made bridgeable, so a patch is filled from its rim in;
  // a trench wider than the max hole gives no bridge in any pass.
  std::vector<char> active, next;  // empty: every column
  for (int pass = 0; rule.max_cells > 0 && pass < kMaxHolePasses; ++pass) {
    if (!fillHoles(&result, grounded, rule, depth_cells, active, &next, &changed, &report)) break;
    active.swap(next);
  }
  // Again on the filled map, whose holes no longer starve the median of neighbours: a top
  // left one cell off its floor by a cluster of such tops is outvoted once the cluster's
  // edge has moved. A pass gives the last pass's answer wherever the tops around a column
  // are unchanged, so it evaluates only the columns next to a change.
  for (int pass = 1; settings.smooth_tops && pass < settings.median_passes; ++pass) {
    const std::vector<char> evaluate = settings.incremental_median
                                           ? columnsToEvaluate(result, changed, depth_cells)
                                           : std::vector<char>{};  // every column
    result = cleanTops(result, /*drop_isolated=*/false, 0, true, depth_cells, evaluate, &changed,
                       &report);
  }
  report.cells_before = columns.numCells();
  report.cells_after = result.numCells();

  // A map as the loaders make it (every leaf occupied at the clamping maximum) gets only the
  // difference, any other is rebuilt from the new cells (its values become the maximum).
  std::vector<octomap::OcTreeKey> add, remove;
  for (int x = columns.x0(); x < columns.x0() + columns.sizeX(); ++x) {
    for (int y = columns.y0(); y < columns.y0() + columns.sizeY(); ++y)
      diffColumn(columns, result, x, y, &add, &remove);
  }
  if (add.empty() && remove.empty()) return report;  // unchanged, values and all
  if (columns.onlyFullyOccupied()) {
    editCells(tree, add, remove, columns.pruned());
    return report;
  }
  std::vector<octomap::OcTreeKey> cells;
  cells.reserve(result.numCells());
  for (int x = result.x0(); x < result.x0() + result.sizeX(); ++x) {
    for (int y = result.y0(); y < result.y0() + result.sizeY(); ++y) {
      for (const Run& r : result.runs(x, y)) {
        for (int z = r.first; z <= r.second; ++z) {
          cells.emplace_back(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                             static_cast<octomap::key_type>(z));
        }
      }
    }
  }
  tree.clear();
  editCells(tree, cells, {}, /*pruned=*/true);  // from the empty tree
  return report;
}

}  // namespace tracked_planner::terrain
