#include <iostream>
#include <memory>
#include <string>

#include <pcl/io/pcd_io.h>

#include "cli/cli_parsing.h"
#include "cli/commands.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"
#include "tracked_planner/terrain/octree_io.h"
#include "tracked_planner/terrain/path_utils.h"
#include "tracked_planner/terrain/scan_source.h"

namespace tracked_planner::cli {
namespace {

struct ConvertArgs {
  std::string in;
  std::string out;
  double resolution = 0.05;
  double scale = 1.0;
  std::string translate = "0,0,0";
  double voxel_filter = 0.0;
  bool json = false;
  bool condition = false;
};

void runConvert(const ConvertArgs& args) {
  terrain::MapLoadOptions options = mapLoadOptions(args.resolution, args.condition);
  options.scale = args.scale;
  const auto t = parseNumbers(args.translate, 3, "--translate");
  options.translate = Eigen::Vector3d(t[0], t[1], t[2]);
  options.voxel_filter = args.voxel_filter;
  const auto tree = terrain::loadMap(args.in, options);
  if (terrain::lowerExtension(args.out) == ".pcd") {
    // The cloud itself, for scans to be voxelised or filtered elsewhere.
    if (!terrain::isScanSource(args.in)) {
      throw Error(Status::kInvalidInput, "--out .pcd is for scan: sources only");
    }
    if (pcl::io::savePCDFileBinary(args.out, terrain::loadScanCloud(args.in)) != 0) {
      throw Error(Status::kError, "cannot write " + args.out);
    }
  } else if (!args.out.empty()) {
    terrain::writeOctreeFile(*tree, args.out);
  }
  const terrain::MapSummary summary = terrain::summarizeMap(*tree);
  if (args.json) {
    auto j = toJson(summary);
    j["status"] = "ok";
    j["input"] = args.in;
    j["output"] = args.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.out);
    printJson(j);
  } else {
    std::cout << args.in << " -> " << (args.out.empty() ? "(not written)" : args.out) << ": "
              << summary.occupied_leaves << " occupied leaves at " << summary.resolution << " m, "
              << summary.memory_bytes << " bytes\n";
  }
}

}  // namespace

void registerConvertCommand(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert a point cloud (.pcd/.ply), mesh (.stl), octree (.bt/.ot) or builtin:NAME "
      "to an OctoMap and summarise it");
  cmd->add_option("--in", args->in,
                  "input file, builtin:NAME[:k=v,...] or scan:[k=v,...:]MAP (a simulated scan)")
      ->required();
  cmd->add_option(
      "--out", args->out,
      "output octree (.bt or .ot), or the point cloud of a scan: source (.pcd); omit to only "
      "summarise");
  cmd->add_option("--resolution", args->resolution,
                  "voxel size in m for clouds, meshes and builtin worlds")
      ->capture_default_str();
  cmd->add_option("--scale", args->scale, "scale applied to clouds and meshes")
      ->capture_default_str();
  cmd->add_option("--translate", args->translate,
                  "x,y,z translation applied after scaling to clouds and meshes")
      ->capture_default_str();
  cmd->add_option("--voxel-filter", args->voxel_filter,
                  "PCL voxel-grid leaf (m) applied to clouds first; 0 = off")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print a JSON summary on stdout");
  cmd->add_flag("--condition", args->condition,
                "condition a sensor map as the planner does (docs/architecture.md, Map input)");
  cmd->callback([args] { runConvert(*args); });
}

}  // namespace tracked_planner::cli
