#include "tracked_planner/terrain/octree_io.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_limits.h"
#include "tracked_planner/terrain/path_utils.h"

namespace tracked_planner::terrain {
namespace {

// OctoMap narrates every write on std::cerr; the CLI's stderr is reserved for errors.
class QuietCerr {
 public:
  QuietCerr() : saved_(std::cerr.rdbuf(nullptr)) {}
  ~QuietCerr() { std::cerr.rdbuf(saved_); }
  QuietCerr(const QuietCerr&) = delete;
  QuietCerr& operator=(const QuietCerr&) = delete;

 private:
  std::streambuf* saved_;
};

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::kInvalidInput, message);
}

void checkResolution(double resolution, const std::string& where) {
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    fail(where + ": resolution must be finite and positive, got " + std::to_string(resolution));
  }
}

// OctoMap's stream readers do not report a short stream, so every read is followed by a check
// that the stream neither failed nor kept unread bytes.
std::shared_ptr<octomap::OcTree> readNodes(std::istream& in, bool binary, double resolution,
                                           const std::string& where) {
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  QuietCerr quiet;
  if (binary) {
    tree->readBinaryData(in);
  } else {
    tree->readData(in);
  }
  if (in.fail()) fail(where + ": octree data is truncated");
  in.peek();
  if (!in.eof()) fail(where + ": trailing bytes after the octree data");
  return tree;
}

struct FileHeader {
  std::string id;
  std::size_t size = 0;
  bool has_size = false;
  double resolution = 0.0;
};

// Parses OctoMap's text header ("# ...", "id X", "size N", "res R", "data").
FileHeader readHeader(std::istream& in, const std::string& magic, const std::string& where) {
  std::string line;
  if (!std::getline(in, line) || line.rfind(magic, 0) != 0) {
    fail(where + ": not an OctoMap file (missing '" + magic + "' header)");
  }
  FileHeader header;
  bool has_res = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "data") {
      if (header.id.empty()) header.id = "OcTree";  // old .bt files carry no id
      if (!has_res) fail(where + ": header has no 'res' line");
      checkResolution(header.resolution, where);
      return header;
    }
    if (key == "id") {
      fields >> header.id;
    } else if (key == "size") {
      header.has_size = static_cast<bool>(fields >> header.size);
    } else if (key == "res") {
      has_res = static_cast<bool>(fields >> header.resolution);
    } else {
      fail(where + ": unknown header line '" + line + "'");
    }
    if (fields.fail()) fail(where + ": malformed header line '" + line + "'");
  }
  fail(where + ": header ends before 'data'");
}

}  // namespace

std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string& path, const MapLimits& limits) {
  const std::string ext = lowerExtension(path);
  if (ext != ".bt" && ext != ".ot") fail(path + ": not an octree file (.bt or .ot)");
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path + ": cannot open file");
  const bool binary = ext == ".bt";
  const FileHeader header =
      readHeader(file, binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file", path);
  if (header.id != "OcTree") {
    fail(path + ": octree class '" + header.id + "' is not supported (only OcTree)");
  }
  // The header's claim and the stream's real node count are checked against the limits
  // before OctoMap allocates (its recursive reader would also overflow the stack on a stream
  // nesting deeper than the tree).
  if (header.has_size && header.size > limits.max_nodes) {
    fail(path + ": the header claims " + std::to_string(header.size) +
         " nodes, more than max_map_nodes (" + std::to_string(limits.max_nodes) + ")");
  }
  const std::streampos data_start = file.tellg();
  file.seekg(0, std::ios::end);
  const std::streamoff data_size = file.tellg() - data_start;
  file.seekg(data_start);
  if (data_size < 0 || static_cast<std::size_t>(data_size) > limits.max_bytes) {
    fail(path + ": octree data of " + std::to_string(data_size) + " bytes exceeds max_map_bytes (" +
         std::to_string(limits.max_bytes) + ")");
  }
  std::string bytes(static_cast<std::size_t>(data_size), '\0');
  file.read(bytes.data(), data_size);
  if (!file) fail(path + ": cannot read the octree data");
  checkOctreeStream(bytes.data(), bytes.size(), binary, header.resolution, limits, path);
  std::istringstream in(std::move(bytes), std::ios::binary);
  auto tree = readNodes(in, binary, header.resolution, path);
  if (header.has_size && tree->size() != header.size) {
    fail(path + ": octree has " + std::to_string(tree->size()) + " nodes but the header claims " +
         std::to_string(header.size) + " (truncated?)");
  }
  return tree;
}

std::shared_ptr<octomap::OcTree> octreeFromMessageData(bool binary, const std::string& id,
                                                       double resolution,
                                                       const std::vector<int8_t>& data,
                                                       const MapLimits& limits) {
  const std::string where = "octomap message";
  if (id != "OcTree") fail(where + ": octree class '" + id + "' is not supported (only OcTree)");
  checkResolution(resolution, where);
  // Empty, oversized, truncated or too deep data and too many nodes: refused before allocating.
  checkOctreeStream(reinterpret_cast<const char*>(data.data()), data.size(), binary, resolution,
                    limits, where);
  std::istringstream in(std::string(reinterpret_cast<const char*>(data.data()), data.size()),
                        std::ios::binary);
  return readNodes(in, binary, resolution, where);
}

std::vector<int8_t> octreeToMessageData(const octomap::OcTree& tree, bool binary) {
  std::ostringstream out(std::ios::binary);
  QuietCerr quiet;
  if (binary) {
    tree.writeBinaryData(out);
  } else {
    tree.writeData(out);
  }
  const std::string bytes = out.str();
  return std::vector<int8_t>(bytes.begin(), bytes.end());
}

void writeOctreeFile(const octomap::OcTree& tree, const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".bt" && ext != ".ot") fail(path + ": output must end in .bt or .ot");
  std::ofstream file(path, std::ios::binary);
  if (!file) fail(path + ": cannot write file");
  // The same header OctoMap writes; written here because OctoMap's own writer reports on stderr.
  const bool binary = ext == ".bt";
  file << (binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file")
       << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
       << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres "
       << tree.getResolution() << "\ndata\n";
  const std::vector<int8_t> data = octreeToMessageData(tree, binary);
  file.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  file.close();
  if (!file) fail(path + ": cannot write file");
}

}  // namespace tracked_planner::terrain
