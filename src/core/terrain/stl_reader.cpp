#include "tracked_planner/terrain/stl_reader.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "tracked_planner/common/status.h"

namespace tracked_planner::terrain {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kTriangleBytes = 50;  // normal, 3 vertices (12 floats) + attribute word

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw Error(Status::kInvalidInput, path + ": " + why);
}

void checkFinite(const std::array<Eigen::Vector3d, 3>& t, const std::string& path) {
  for (const auto& v : t) {
    if (!v.allFinite()) fail(path, "STL has a non-finite vertex");
  }
}

TriangleMesh parseBinary(const std::string& bytes, const std::string& path) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + kHeaderBytes, sizeof(count));
  TriangleMesh mesh;
  mesh.triangles.reserve(count);
  const char* p = bytes.data() + kHeaderBytes + sizeof(count);
  for (std::uint32_t i = 0; i < count; ++i, p += kTriangleBytes) {
    float f[12];
    std::memcpy(f, p, sizeof(f));
    std::array<Eigen::Vector3d, 3> t;
    for (int v = 0; v < 3; ++v)
      t[v] = Eigen::Vector3d(f[3 + 3 * v], f[4 + 3 * v], f[5 + 3 * v]);
    checkFinite(t, path);
    mesh.triangles.push_back(t);
  }
  return mesh;
}

TriangleMesh parseAscii(const std::string& bytes, const std::string& path) {
  std::istringstream in(bytes);
  std::string word;
  in >> word;
  if (word != "solid") fail(path, "not an STL file (neither binary nor ASCII 'solid')");
  TriangleMesh mesh;
  std::array<Eigen::Vector3d, 3> t;
  int vertex = 0;
  while (in >> word) {
    if (word == "vertex") {
      if (vertex >= 3) fail(path, "STL facet has more than 3 vertices");
      double x, y, z;
      if (!(in >> x >> y >> z)) fail(path, "malformed STL vertex");
      t[vertex++] = Eigen::Vector3d(x, y, z);
    } else if (word == "endfacet") {
      if (vertex != 3) fail(path, "STL facet without 3 vertices");
      checkFinite(t, path);
      mesh.triangles.push_back(t);
      vertex = 0;
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh readStl(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot open file");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  TriangleMesh mesh;
  // Binary files may also start with "solid", so the size check decides the format.
  bool binary = false;
  if (bytes.size() >= kHeaderBytes + 4) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + kHeaderBytes, sizeof(count));
    binary = bytes.size() == kHeaderBytes + 4 + std::size_t{count} * kTriangleBytes;
  }
  if (binary) {
    mesh = parseBinary(bytes, path);
  } else if (bytes.compare(0, 5, "solid") == 0) {
    mesh = parseAscii(bytes, path);
  } else {
    fail(path, "not an STL file (size does not match a binary STL and no ASCII 'solid' header)");
  }
  if (mesh.triangles.empty()) fail(path, "STL has no triangles");
  return mesh;
}

}  // namespace tracked_planner::terrain
