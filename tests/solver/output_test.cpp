// The output writers (solver/output/, solver/app/result_files.cpp): history
// CSV and PVD content, atomic replacement (links, devices, failures), the
// output directory's lock and clean-up, field size checks.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "test_files.hpp"
#include "app/result_files.hpp"
#include "mesh/structured_mesh.hpp"
#include "output/atomic_file.hpp"
#include "output/history_csv.hpp"
#include "output/output_directory.hpp"
#include "output/pvd_writer.hpp"
#include "output/vtu_writer.hpp"

namespace mmale {
namespace {

using mmale::testing::contains;

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fresh_directory(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// No temporary is left behind in a directory.
bool has_temporaries(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().string().ends_with(partial_suffix)) return true;
  return false;
}

TEST(HistoryCsv, WritesHeaderAndRowsAtFullPrecision) {
  const std::string dir = fresh_directory("history");
  HistoryCsv csv(dir + "/h.csv", {"force", "u"});
  csv.add_row(0.0, {1.0, -2.5});
  csv.add_row(0.1, {1.0 / 3.0, 4e-300});
  csv.flush();
  EXPECT_EQ(read_all(dir + "/h.csv"), "time,force,u\n0,1,-2.5\n0.10000000000000001,0.33333333333333331,4.0000000000000001e-300\n");
  EXPECT_THROW(csv.add_row(0.2, {1.0}), std::invalid_argument);
  EXPECT_FALSE(has_temporaries(dir));
}

TEST(AtomicFile, FailedWriteLeavesThePreviousFile) {
  const std::string dir = fresh_directory("atomic");
  write_file_atomically(dir + "/f.txt", [](std::ostream& out) { out << "first"; });
  EXPECT_THROW(write_file_atomically(dir + "/f.txt",
                                     [](std::ostream& out) {
                                       out << "second";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_all(dir + "/f.txt"), "first");
  EXPECT_FALSE(has_temporaries(dir));
  try {  // a missing directory is not created
    write_file_atomically(dir + "/no/such/dir/f.txt", [](std::ostream&) {});
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "does not exist")) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/no"));
}

// A symbolic link is followed (the file it names is replaced, the link
// kept); a device is written in place, not replaced by a regular file, and
// a write that fails there (/dev/full) is an error; a directory is refused.
TEST(AtomicFile, LinksAndDevicesAreWrittenThroughNotReplaced) {
  namespace fs = std::filesystem;
  const std::string dir = fresh_directory("atomic_targets");
  write_file_atomically(dir + "/data.txt", [](std::ostream& out) { out << "old"; });
  fs::create_symlink("data.txt", dir + "/link.txt");
  write_file_atomically(dir + "/link.txt", [](std::ostream& out) { out << "new"; });
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/link.txt")));
  EXPECT_EQ(read_all(dir + "/data.txt"), "new");

  write_file_atomically("/dev/null", [](std::ostream& out) { out << "discarded"; });
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    const std::string large(1 << 16, 'x');  // more than the stream buffers
    try {
      write_file_atomically("/dev/full", [&](std::ostream& out) { out << large; });
      ADD_FAILURE() << "a write to /dev/full succeeded";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(contains(e.what(), "cannot write '/dev/full'")) << e.what();
    }
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
  EXPECT_THROW(write_file_atomically(dir, [](std::ostream&) {}), std::runtime_error);
  EXPECT_FALSE(has_temporaries(dir));
}

// Two runs into one directory: the second is refused while the first holds
// it; a run clears the result files and temporaries an earlier run of the
// same case left, and nothing else.
TEST(OutputDirectory, IsLockedForTheRunAndClearedOfAnEarlierRunsFiles) {
  const std::string dir = fresh_directory("output_directory");
  for (const char* name : {"case_0000.vtu", "case_0012.vtu", "case_interfaces_0003.vtp", "case_0001.vtu.7-0.partial",
                           "notes.txt", "case_final.vtu", "other_0000.vtu"})
    std::ofstream(dir + "/" + name) << "x";
  {
    const OutputDirectory first(dir, "case");
    EXPECT_EQ(first.removed(), 4);
    try {
      const OutputDirectory second(dir, "case");
      ADD_FAILURE() << "a second run got the directory";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(contains(e.what(), "another run is writing into")) << e.what();
    }
  }
  for (const char* kept : {"notes.txt", "case_final.vtu", "other_0000.vtu"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + kept)) << kept;
  EXPECT_FALSE(std::filesystem::exists(dir + "/case_0000.vtu"));
  EXPECT_FALSE(has_temporaries(dir));
  const OutputDirectory again(dir, "case");  // released with the first
  EXPECT_EQ(again.removed(), 0);
}

// A restart keeps the result files its checkpoint lists (numbers below
// kept_outputs) and removes the later ones and the temporaries.
TEST(OutputDirectory, ARestartKeepsTheOutputsItsCheckpointLists) {
  const std::string dir = fresh_directory("output_directory_restart");
  for (const char* name : {"case_0000.vtu", "case_0001.vtu", "case_0002.vtu", "case_interfaces_0001.vtp",
                           "case_interfaces_0002.vtp", "case_12345678901234567890.vtu", "case_0002.vtu.9-1.partial"})
    std::ofstream(dir + "/" + name) << "x";
  const OutputDirectory restart(dir, "case", 2);
  EXPECT_EQ(restart.removed(), 3);
  for (const char* kept : {"case_0000.vtu", "case_0001.vtu", "case_interfaces_0001.vtp", "case_12345678901234567890.vtu"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + kept)) << kept;
  EXPECT_FALSE(std::filesystem::exists(dir + "/case_0002.vtu"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/case_interfaces_0002.vtp"));
}

TEST(PvdWriter, ListsTheDatasetsInOrder) {
  const std::string dir = fresh_directory("pvd");
  write_pvd(dir + "/run.pvd", {{0.0, "run_0000.vtu", 0}, {0.5, "run_0001.vtu", 0}});
  const std::string text = read_all(dir + "/run.pvd");
  EXPECT_TRUE(contains(text, "<VTKFile type=\"Collection\""));
  EXPECT_TRUE(contains(text, "<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"run_0000.vtu\"/>\n"
                              "<DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"run_0001.vtu\"/>"));
}

TEST(VtuWriter, RejectsFieldsOfTheWrongSize) {
  const Mesh2D mesh = rectangle_mesh({0.0, 0.0, 1.0, 1.0, 2, 1, 1.0, 1.0, CellShape::quadrilateral});
  const PolygonMeshView view{mesh.node_xy, mesh.element_offsets, mesh.element_nodes};
  const std::string dir = fresh_directory("vtu");
  EXPECT_THROW(write_vtu(dir + "/a.vtu", view, {{"velocity", 2, std::vector<double>(5)}}, {}), std::runtime_error);
  EXPECT_THROW(write_vtu(dir + "/a.vtu", view, {}, {{"stress", 4, std::vector<double>(4)}}), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.vtu"));
  write_vtu(dir + "/a.vtu", view, {{"velocity", 2, std::vector<double>(12, 1.0)}}, {{"p", 1, {1.0, 2.0}}});
  const std::string text = read_all(dir + "/a.vtu");
  EXPECT_TRUE(contains(text, "Name=\"velocity\" NumberOfComponents=\"3\""));  // padded to 3D
  EXPECT_TRUE(contains(text, "1 1 0\n"));
  write_vtu(dir + "/b.vtu", view, {}, {{"volume_fraction_<sand & \"clay\">", 1, {0.5, 1.0}}});
  EXPECT_TRUE(contains(read_all(dir + "/b.vtu"), "Name=\"volume_fraction_&lt;sand &amp; &quot;clay&quot;&gt;\""));
}

TEST(ResultFiles, NumbersTheVtuFilesAndKeepsThePvdCurrent) {
  const Mesh2D mesh = rectangle_mesh({0.0, 0.0, 1.0, 1.0, 1, 1, 1.0, 1.0, CellShape::triangle});
  const PolygonMeshView view{mesh.node_xy, mesh.element_offsets, mesh.element_nodes};
  const std::string dir = fresh_directory("results");
  ResultFiles files(dir, "box", {"f"});
  EXPECT_EQ(files.write_output(0.0, view, {}, {}), dir + "/box_0000.vtu");
  EXPECT_EQ(files.write_output(0.25, view, {}, {}), dir + "/box_0001.vtu");
  EXPECT_EQ(files.n_outputs(), 2);
  EXPECT_TRUE(contains(read_all(files.pvd_path()), "timestep=\"0.25\" group=\"\" part=\"0\" file=\"box_0001.vtu\""));
  files.add_history(0.25, {3.0});
  files.flush_history();
  EXPECT_EQ(read_all(dir + "/history.csv"), "time,f\n0.25,3\n");
}

}  // namespace
}  // namespace mmale
