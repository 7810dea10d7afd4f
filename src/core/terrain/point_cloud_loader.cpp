#include "tracked_planner/terrain/point_cloud_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <vector>

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/path_utils.h"
#include "tracked_planner/terrain/voxel_insert.h"

namespace tracked_planner::terrain {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw Error(Status::kInvalidInput, path + ": " + why);
}

// Parses a whole unsigned decimal number (no sign, no exponent), or fails.
std::uint64_t parseCount(const std::string& text, const std::string& path,
                         const std::string& what) {
  if (text.empty() || text.size() > 19 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    fail(path, "malformed PCD " + what + " '" + text + "'");
  }
  return std::stoull(text);
}

// PCL's header parser does not stop at DATA: it goes on reading lines, skipping empty lines,
// comments and VERSION, and parses the next one as a header line if it starts with a keyword
// (by prefix), so binary data beginning with "FIELDS" or "WIDTH" redefines the cloud (PCL
// then crashes). Such data cannot be handed to PCL; leaves `file` where it was.
void checkNoHeaderAfterData(std::ifstream& file, const std::string& path) {
  const std::streampos data_start = file.tellg();
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty()) continue;
    const std::string first = line.substr(0, line.find_first_of("\t\r "));
    auto starts = [&first](const char* key) { return first.rfind(key, 0) == 0; };
    if (starts("#") || starts("VERSION")) continue;
    for (const char* key : {"FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
                            "VIEWPOINT", "POINTS", "DATA"}) {
      if (starts(key)) fail(path, std::string("PCD data starts like a header line (") + key + ")");
    }
    break;
  }
  file.clear();
  file.seekg(data_start);
}

// Checks a PCD file completely before PCL reads it. PCL 1.13 is not safe on malformed files:
// its header parser throws std::out_of_range through a noexcept path on a bad DATA line (the
// process terminates), it dereferences an empty mapping when the header announces no points,
// and it sizes buffers from the header's counts. So: a well-formed header in PCL's order,
// consistent FIELDS/SIZE/TYPE/COUNT, float32 x, y and z, WIDTH * HEIGHT == POINTS > 0, and
// data large enough for POINTS (binary: exactly; compressed: the sizes it declares; ASCII: at
// least two bytes per value), which bounds what PCL allocates by the file's size.
void checkPcdFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot open file");
  std::vector<std::string> fields, sizes, types, counts;
  std::uint64_t width = 0, height = 0, points = 0;
  bool has_width = false, has_height = false, has_points = false;
  std::string data;
  std::string line;
  std::size_t header_bytes = 0;
  while (data.empty() && std::getline(file, line)) {
    header_bytes += line.size() + 1;
    if (header_bytes > 65536) fail(path, "PCD header is longer than 64 KiB");
    // PCL ends its header at a line starting with a blank (a lone "\r" too) and would then
    // read a cloud without fields or size; so such a line is refused.
    if (!line.empty() && (line[0] == ' ' || line[0] == '\t' || line[0] == '\r')) {
      fail(path, "PCD header line starts with a blank");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    std::vector<std::string> values;
    for (std::string w; words >> w;)
      values.push_back(w);
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      fields = values;
    } else if (key == "SIZE") {
      sizes = values;
    } else if (key == "TYPE") {
      types = values;
    } else if (key == "COUNT") {
      counts = values;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (values.size() != 1) fail(path, "malformed PCD header line '" + line + "'");
      const std::uint64_t n = parseCount(values[0], path, key);
      if (key == "WIDTH") width = n, has_width = true;
      if (key == "HEIGHT") height = n, has_height = true;
      if (key == "POINTS") points = n, has_points = true;
    } else if (key == "VIEWPOINT") {
      if (values.size() != 7) fail(path, "PCD VIEWPOINT needs 7 numbers");
    } else if (key == "DATA") {
      if (values.size() != 1 ||
          (values[0] != "ascii" && values[0] != "binary" && values[0] != "binary_compressed")) {
        fail(path, "PCD DATA must be ascii, binary or binary_compressed");
      }
      data = values[0];
    } else {
      fail(path, "unknown PCD header line '" + line + "'");
    }
  }
  if (data.empty()) fail(path, "malformed PCD header (no DATA line)");
  checkNoHeaderAfterData(file, path);
  if (fields.empty()) fail(path, "PCD header has no FIELDS");
  if (counts.empty()) counts.assign(fields.size(), "1");
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      counts.size() != fields.size()) {
    fail(path, "PCD FIELDS, SIZE, TYPE and COUNT differ in length");
  }
  if (!has_width || !has_height) fail(path, "PCD header has no WIDTH or HEIGHT");
  // Counts are below 10^19 each, so long double products are exact enough and cannot wrap.
  const long double announced = static_cast<long double>(width) * height;
  if (has_points && announced != points) fail(path, "PCD POINTS differs from WIDTH * HEIGHT");
  if (announced == 0) fail(path, "point cloud is empty (the PCD header announces no points)");
  long double point_bytes = 0, values_per_point = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::uint64_t size = parseCount(sizes[i], path, "SIZE");
    const std::uint64_t count = parseCount(counts[i], path, "COUNT");
    const std::string& type = types[i];
    const bool valid =
        (type == "F" && (size == 4 || size == 8)) ||
        ((type == "I" || type == "U") && (size == 1 || size == 2 || size == 4 || size == 8));
    if (!valid || count == 0) fail(path, "PCD field '" + fields[i] + "' has a bad SIZE/TYPE/COUNT");
    const bool axis = fields[i] == "x" || fields[i] == "y" || fields[i] == "z";
    if (axis && (type != "F" || size != 4 || count != 1)) {
      fail(path, "PCD field '" + fields[i] + "' must be one float32 (F 4 1)");
    }
    point_bytes += static_cast<long double>(size) * count;
    values_per_point += count;
  }
  for (const char* axis : {"x", "y", "z"}) {
    if (std::find(fields.begin(), fields.end(), axis) == fields.end()) {
      fail(path, std::string("PCD has no field ") + axis);
    }
  }
  file.seekg(0, std::ios::end);
  const long double data_bytes = static_cast<long double>(file.tellg()) - header_bytes;
  const long double expected = announced * point_bytes;
  if (data == "binary" && data_bytes < expected) {
    fail(path, "PCD binary data is shorter than WIDTH * HEIGHT points");
  }
  if (data == "ascii" && data_bytes < announced * values_per_point * 2 - 1) {
    fail(path, "PCD ascii data is shorter than WIDTH * HEIGHT points");
  }
  if (data == "binary_compressed") {
    std::uint32_t declared[2] = {0, 0};  // compressed, uncompressed
    file.clear();
    file.seekg(static_cast<std::streamoff>(header_bytes));
    if (!file.read(reinterpret_cast<char*>(declared), sizeof(declared))) {
      fail(path, "PCD compressed data is truncated");
    }
    if (declared[0] > data_bytes - sizeof(declared) || declared[1] != expected) {
      fail(path, "PCD compressed sizes do not match the file and WIDTH * HEIGHT points");
    }
  }
}

// Bytes of one PLY scalar type (both the old and the sized type names), 0 if unknown.
std::size_t plyTypeBytes(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes{
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

// Checks a PLY header before PCL's parser sees the file: PCL converts a cloud without vertices
// through &points[0] of an empty vector, and sizes its buffers from the header's counts. So
// the header must be well formed, declare at least one vertex with scalar x, y and z, and the
// data must be large enough for every declared element (at least one byte per ASCII value,
// plus a separator), which bounds what PCL allocates by the file's size.
void checkPlyHeader(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string line;
  if (!std::getline(file, line) || (line != "ply" && line != "ply\r")) {
    fail(path, "not a PLY file");
  }
  std::string format;
  std::uint64_t vertices = 0;
  bool has_vertex = false, in_vertex = false, ended = false;
  std::set<std::string> vertex_fields;
  long double min_bytes = 0.0L;  // long double: counts up to 2^64 times sizes cannot overflow
  std::uint64_t count = 0;
  std::size_t header_bytes = line.size() + 1;
  while (!ended && std::getline(file, line)) {
    header_bytes += line.size() + 1;
    if (header_bytes > 65536) fail(path, "PLY header is longer than 64 KiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string version;
      words >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        fail(path, "PLY format '" + format + "' is not ascii or binary");
      }
    } else if (key == "element") {
      std::string name, count_text;
      words >> name >> count_text;
      if (name.empty() || count_text.empty() ||
          count_text.find_first_not_of("0123456789") != std::string::npos ||
          count_text.size() > 19) {
        fail(path, "malformed PLY element line '" + line + "'");
      }
      count = std::stoull(count_text);
      in_vertex = name == "vertex";
      if (in_vertex) {
        if (has_vertex) fail(path, "PLY declares the vertex element twice");
        has_vertex = true;
        vertices = count;
      }
    } else if (key == "property") {
      std::string type, name;
      words >> type;
      std::size_t bytes = 0;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> name;
        bytes = plyTypeBytes(count_type);  // an empty list still stores its count
        if (bytes == 0 || plyTypeBytes(item_type) == 0)
          fail(path, "bad PLY property '" + line + "'");
      } else {
        words >> name;
        bytes = plyTypeBytes(type);
        if (bytes == 0) fail(path, "bad PLY property '" + line + "'");
        if (in_vertex) vertex_fields.insert(name);
      }
      if (name.empty()) fail(path, "bad PLY property '" + line + "'");
      min_bytes += static_cast<long double>(count) * (format == "ascii" ? 2 : bytes);
    } else if (key == "end_header") {
      ended = true;
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      fail(path, "unknown PLY header line '" + line + "'");
    }
  }
  if (!ended) fail(path, "PLY header has no end_header");
  if (format.empty()) fail(path, "PLY header has no format line");
  if (!has_vertex || vertices == 0) fail(path, "PLY has no vertices");
  for (const char* axis : {"x", "y", "z"}) {
    if (!vertex_fields.count(axis)) fail(path, std::string("PLY vertices have no ") + axis);
  }
  file.seekg(0, std::ios::end);
  const auto data_bytes = static_cast<long double>(file.tellg()) - header_bytes;
  if (data_bytes < min_bytes) fail(path, "PLY data is shorter than its header declares");
}

}  // namespace

double medianPointSpacing(const pcl::PointCloud<pcl::PointXYZ>& cloud, double box,
                          std::uint64_t seed) {
  if (cloud.size() < 2 || !(box > 0.0)) return 0.0;
  constexpr int kBoxes = 8;
  constexpr std::size_t kQueries = 2000;
  std::mt19937_64 rng(seed);
  std::array<Eigen::Vector3f, kBoxes> centre;
  for (auto& c : centre)
    c = cloud[static_cast<std::size_t>(rng() % cloud.size())].getVector3fMap();
  const auto half = static_cast<float>(box / 2.0), inner = static_cast<float>(box / 4.0);
  pcl::PointCloud<pcl::PointXYZ>::Ptr inside(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<std::size_t> queries;  // indices into `inside`
  for (const auto& p : cloud.points) {
    for (const auto& c : centre) {
      const float d = (p.getVector3fMap() - c).cwiseAbs().maxCoeff();
      if (d > half) continue;
      if (d <= inner) queries.push_back(inside->size());
      inside->push_back(p);
      break;
    }
  }
  if (inside->size() < 2 || queries.empty()) return 0.0;
  std::shuffle(queries.begin(), queries.end(), rng);
  if (queries.size() > kQueries) queries.resize(kQueries);
  pcl::KdTreeFLANN<pcl::PointXYZ> kdtree;
  kdtree.setInputCloud(inside);
  std::vector<int> index(2);
  std::vector<float> sq(2);
  std::vector<float> spacing;
  spacing.reserve(queries.size());
  for (const std::size_t q : queries) {
    // The point itself (distance 0) and its nearest neighbour.
    if (kdtree.nearestKSearch((*inside)[q], 2, index, sq) < 2) continue;
    spacing.push_back(std::min(std::sqrt(sq[1]), inner));
  }
  if (spacing.empty()) return 0.0;
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2];
}

std::shared_ptr<octomap::OcTree> loadPointCloud(const std::string& path,
                                                const MapLoadOptions& options) {
  validateTransformOptions(options);
  // PCL reports read errors on stderr in several lines; we report one line ourselves.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const std::string ext = lowerExtension(path);
  int rc = -1;
  try {
    if (ext == ".pcd") {
      checkPcdFile(path);
      rc = pcl::io::loadPCDFile(path, cloud);
    } else if (ext == ".ply") {
      checkPlyHeader(path);
      rc = pcl::io::loadPLYFile(path, cloud);
    } else {
      fail(path, "not a point cloud (.pcd or .ply)");
    }
  } catch (const pcl::PCLException& e) {
    fail(path, std::string("cannot read point cloud: ") + e.what());
  }
  if (rc < 0) fail(path, "cannot read point cloud");

  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  finite->reserve(cloud.size());
  for (const auto& p : cloud.points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite->push_back(p);
  }
  if (finite->empty()) {
    fail(path, "point cloud has no finite point (" + std::to_string(cloud.size()) + " read)");
  }
  if (options.voxel_filter > 0.0) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const auto leaf = static_cast<float>(options.voxel_filter);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(finite);
    pcl::PointCloud<pcl::PointXYZ>::Ptr filtered(new pcl::PointCloud<pcl::PointXYZ>);
    grid.filter(*filtered);
    finite = filtered;
  }

  if (options.warn) {
    // Boxes of 10 voxels: a few hundred points each at the voxels' spacing, bounded work on
    // a dense cloud.
    const double spacing =
        options.scale * medianPointSpacing(*finite, 10.0 * options.resolution / options.scale);
    if (spacing > options.resolution) {
      std::ostringstream os;
      os << std::setprecision(3) << path << ": points " << spacing
         << " m apart (median nearest neighbour) at " << options.resolution
         << " m voxels: the map has holes between them; a voxel size of at least " << spacing
         << " m avoids them";
      options.warn(os.str());
    }
  }
  auto tree = std::make_shared<octomap::OcTree>(options.resolution);
  try {
    for (const auto& p : finite->points) {
      insertOccupied(*tree, transformPoint(Eigen::Vector3d(p.x, p.y, p.z), options));
    }
  } catch (const Error& e) {
    fail(path, e.what());
  }
  finishInsertion(*tree);
  return tree;
}

}  // namespace tracked_planner::terrain
