// Geometry the command line can trust: a closed box whose triangles are listed twice stays a
// solid (no plan inside it succeeds), `world` says what the loader repaired, and a start closer
// to an obstacle than the free tolerance is refused, never planned from until the time runs out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace limbic {
namespace {

namespace fs = std::filesystem;

/// A 1 m cube centred on the origin as OBJ, its 12 triangles listed `copies` times.
std::string cubeObj(int copies) {
  std::string text =
      "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv -0.5 0.5 -0.5\nv 0.5 0.5 -0.5\n"
      "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv -0.5 0.5 0.5\nv 0.5 0.5 0.5\n";
  for (int c = 0; c < copies; ++c) {
    text += "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
            "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  }
  return text;
}

/// A 10 x 10 x 4 m room with the cube of `obj` at (5, 5, 2), scaled to 2 m; one query beside it.
std::string writeCubeWorld(const fs::path& dir, const std::string& obj) {
  std::ofstream(dir / "cube.obj") << obj;
  const fs::path file = dir / "world.yaml";
  std::ofstream(file) << "bounds: {min: [0, 0, 0], max: [10, 10, 4]}\nrobot_radius: 0.3\n"
                         "obstacles:\n  - name: cube\n    mesh: {file: cube.obj, scale: 2}\n"
                         "    position: [5, 5, 2]\n"
                         "queries:\n  - {name: q, start: [1, 1, 2], goal: [9, 9, 2]}\n";
  return file.string();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

TEST(GeometryTrust, WorldReportsTheRepairOfADoubledBox) {
  const fs::path dir = testing::freshScratch("trust_world_doubled");
  const std::string world = writeCubeWorld(dir, cubeObj(2));
  const auto run = testing::runLimbic({"world", world}, dir);
  ASSERT_EQ(run.exit_code, 0) << joined(run.stderr_lines);
  EXPECT_NE(run.stdout_text.find("mesh repair: 12 repeated triangles collapsed, 0 internal "
                                 "triangles cancelled, 0 open parts"),
            std::string::npos)
      << run.stdout_text;
  const auto json = testing::runLimbic({"world", world, "--json"}, dir);
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_NE(json.stdout_text.find("\"collapsed_triangles\": 12"), std::string::npos);

  // A clean cube: nothing repaired, and the summary says so too.
  const fs::path clean_dir = testing::freshScratch("trust_world_clean");
  const auto clean = testing::runLimbic({"world", writeCubeWorld(clean_dir, cubeObj(1))}, clean_dir);
  EXPECT_NE(clean.stdout_text.find("mesh repair: 0 repeated triangles collapsed, 0 internal "
                                   "triangles cancelled, 0 open parts"),
            std::string::npos);
}

TEST(GeometryTrust, NoPlannerSucceedsBetweenTwoPointsInsideADoubledBox) {
  const fs::path dir = testing::freshScratch("trust_plan_doubled");
  const std::string world = writeCubeWorld(dir, cubeObj(2));
  for (const char* planner : {"bel", "rrtconnect"}) {
    SCOPED_TRACE(planner);
    const auto run = testing::runLimbic({"plan", world, "--planner", planner, "--start", "4.8,5,2",
                                         "--goal", "5.2,5,2", "--no-plots", "--out",
                                         (dir / planner).string()},
                                        dir);
    EXPECT_EQ(run.exit_code, 2);
    ASSERT_FALSE(run.stderr_lines.empty());
    EXPECT_NE(run.stderr_lines.back().find("--start: (4.8, 5, 2) is in collision"),
              std::string::npos)
        << joined(run.stderr_lines);
  }
}

TEST(GeometryTrust, WorldRefusesAQueryInsideADoubledBox) {
  const fs::path dir = testing::freshScratch("trust_query_doubled");
  std::ofstream(dir / "cube.obj") << cubeObj(2);
  const fs::path file = dir / "world.yaml";
  std::ofstream(file) << "bounds: {min: [0, 0, 0], max: [10, 10, 4]}\n"
                         "obstacles:\n  - mesh: {file: cube.obj, scale: 2}\n    position: [5, 5, 2]\n"
                         "queries:\n  - {name: q, start: [5, 5, 2], goal: [9, 9, 2]}\n";
  const auto run = testing::runLimbic({"world", file.string()}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(joined(run.stderr_lines).find("queries[0].start: in collision"), std::string::npos)
      << joined(run.stderr_lines);
}

// A Collada mesh (centimetres, Z_UP) stands on z with `up_axis: z`; a malformed glTF is bad
// input naming the mesh.
TEST(GeometryTrust, WorldReadsADaeAndRefusesAMalformedGltf) {
  const fs::path dir = testing::freshScratch("trust_formats");
  fs::copy_file(fs::path(LIMBIC_SOURCE_DIR) / "tests/data/meshes/box_cm_z_up.dae", dir / "box.dae");
  std::ofstream(dir / "bad.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 8, \"uri\": \"../x.bin\"}]}";
  const auto world = [&dir](const std::string& mesh) {
    const fs::path file = dir / "world.yaml";
    std::ofstream(file) << "bounds: {min: [-1, -1, -1], max: [5, 5, 5]}\nrobot_radius: 0.2\n"
                           "obstacles:\n  - mesh: {" << mesh << "}\n"
                           "queries:\n  - {name: q, start: [4, 4, 4], goal: [4, 4, 0.5]}\n";
    return file.string();
  };
  const auto json = testing::runLimbic({"world", world("file: box.dae, up_axis: z"), "--json"}, dir);
  ASSERT_EQ(json.exit_code, 0) << joined(json.stderr_lines);
  const nlohmann::json summary = nlohmann::json::parse(json.stdout_text);
  const nlohmann::json& box = summary["static_obstacles"][0];
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(box["aabb_min"][k].get<double>(), 0.0, 1e-6);
    EXPECT_NEAR(box["aabb_max"][k].get<double>(), k + 1.0, 1e-6);  // 1 x 2 x 3 m, z up
  }
  const auto bad = testing::runLimbic({"world", world("file: bad.gltf")}, dir);
  EXPECT_EQ(bad.exit_code, 2);
  ASSERT_EQ(bad.stderr_lines.size(), 1u) << joined(bad.stderr_lines);
  EXPECT_NE(bad.stderr_lines[0].find("obstacles[0].mesh.file: mesh '"), std::string::npos);
  EXPECT_NE(bad.stderr_lines[0].find("bad.gltf': buffers[0].uri '../x.bin' is not a file in the "
                                     "glTF file's folder"),
            std::string::npos)
      << bad.stderr_lines[0];
}

// libxml2 reports some errors (an encoding it cannot convert) outside its parser options; the
// user still sees one line.
TEST(GeometryTrust, AnUnconvertibleDaeIsOneLineOfBadInput) {
  const fs::path dir = testing::freshScratch("trust_encoding");
  const char bytes[] =
      "<?xml version=\"1.0\" encoding=\"SHIFT_JIS\"?>\n<COLLADA><a>\xff\xfe\0\0\xd8\0\xdc\0\0\0\0\0 x</a>"
      "</COLLADA>\n";
  std::ofstream(dir / "enc.dae", std::ios::binary).write(bytes, sizeof bytes - 1);
  const fs::path file = dir / "world.yaml";
  std::ofstream(file) << "bounds: {min: [0, 0, 0], max: [10, 10, 4]}\n"
                         "obstacles:\n  - mesh: {file: enc.dae}\n"
                         "queries:\n  - {name: q, start: [1, 1, 2], goal: [9, 9, 2]}\n";
  const auto run = testing::runLimbic({"world", file.string()}, dir);
  EXPECT_EQ(run.exit_code, 2);
  ASSERT_EQ(run.stderr_lines.size(), 1u) << joined(run.stderr_lines);
  EXPECT_NE(run.stderr_lines[0].find("enc.dae': malformed XML"), std::string::npos) << run.stderr_lines[0];
}

// The cube's face x = 6 and a robot of radius 0.3: a start at x = 6.3 + gap is `gap` from it.
// Every start is either refused as bad input or planned from; none is a timeout (exit 3).
TEST(GeometryTrust, AStartNearAFaceIsRefusedOrPlannedFromNeverATimeout) {
  const fs::path dir = testing::freshScratch("trust_gap");
  const std::string world = writeCubeWorld(dir, cubeObj(1));
  struct Case {
    double gap_m;
    int exit_code;
  };
  for (const Case c : {Case{0.0, 2}, Case{1e-7, 2}, Case{1e-6, 2}, Case{2e-5, -1}, Case{3e-5, 0}}) {
    for (const char* planner : {"bel", "rrtconnect"}) {
      std::ostringstream start;
      start.precision(17);
      start << 6.3 + c.gap_m << ",5,2";
      SCOPED_TRACE(std::string(planner) + " from " + start.str());
      const auto run = testing::runLimbic(
          {"plan", world, "--planner", planner, "--start", start.str(), "--goal", "9,9,2",
           "--time-limit", "5", "--no-plots", "--out", (dir / planner).string()},
          dir);
      if (c.exit_code >= 0) {
        EXPECT_EQ(run.exit_code, c.exit_code) << joined(run.stderr_lines);
      } else {
        EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 2) << joined(run.stderr_lines);
      }
      if (run.exit_code == 2) {
        ASSERT_FALSE(run.stderr_lines.empty());
        EXPECT_NE(run.stderr_lines.back().find("--start: "), std::string::npos);
        EXPECT_NE(run.stderr_lines.back().find("clearance"), std::string::npos);
      }
    }
  }
}

}  // namespace
}  // namespace limbic
