// The element-test driver mixture-element-test (libmixture/tools) on the
// shipped examples (data/element_tests): the drained triaxial test of loose
// sand ends at the critical state, the stress-controlled components hold
// their targets, malformed files are refused with the line, and gnuplot
// draws the PNGs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "models/hypoplastic_parameters.hpp"
#include "models/hypoplastic_rate.hpp"

namespace {

namespace fs = std::filesystem;

const std::string driver = ELEMENT_TEST_DRIVER;
const std::string examples = ELEMENT_TESTS_DIR;
const fs::path output = fs::path(ELEMENT_TEST_OUTPUT_DIR);

int run(const std::string& arguments, const fs::path& log) {
  const int status = std::system((driver + " " + arguments + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// CSV as columns by header name.
std::map<std::string, std::vector<double>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i) {
      columns[names[i]].push_back(std::stod(cell));
    }
  }
  return columns;
}

TEST(HypoplasticElementDriver, DrainedTriaxialOfLooseSandEndsAtTheCriticalState) {
  fs::create_directories(output);
  ASSERT_EQ(run("--no-plot --output-dir '" + output.string() + "' '" + examples + "/drained_triaxial_loose.txt'",
                output / "loose.log"),
            0)
      << read(output / "loose.log");
  auto csv = read_csv(output / "drained_triaxial_loose.csv");
  ASSERT_EQ(csv["q_over_p"].size(), 401u);
  const double sin_phi = std::sin(33.1 * std::numbers::pi / 180.0);
  const double critical_ratio = 6.0 * sin_phi / (3.0 - sin_phi);
  const double p = csv["p"].back();
  const double e_c = mixture::hypoplastic::limit_void_ratios(mixture::hypoplastic::Parameters{}, p).e_c;
  std::printf("driver: q/p = %.5f (critical %.5f), e = %.5f, e_c(p) = %.5f\n", csv["q_over_p"].back(), critical_ratio,
              csv["void_ratio"].back(), e_c);
  EXPECT_NEAR(csv["q_over_p"].back() / critical_ratio, 1.0, 0.01);
  EXPECT_NEAR(csv["void_ratio"].back() / e_c, 1.0, 0.01);
  for (std::size_t i = 0; i < csv["sigma_xx"].size(); ++i) {
    EXPECT_NEAR(csv["sigma_xx"][i], -1e5, 1e-3) << i;  // stress-controlled lateral components
    EXPECT_NEAR(csv["sigma_zz"][i], -1e5, 1e-3) << i;
  }
  EXPECT_NEAR(csv["eps_yy"].back(), -0.4, 1e-12);
}

TEST(HypoplasticElementDriver, IsotropicStressControlReachesTheTargets) {
  fs::create_directories(output);
  ASSERT_EQ(run("--no-plot --output-dir '" + output.string() + "' '" + examples + "/isotropic_compression.txt'",
                output / "iso.log"),
            0)
      << read(output / "iso.log");
  auto csv = read_csv(output / "isotropic_compression.csv");
  ASSERT_EQ(csv["p"].size(), 301u);
  EXPECT_NEAR(csv["p"][200], 1e6, 1e-2);
  EXPECT_NEAR(csv["p"].back(), 1e5, 1e-3);
  EXPECT_NEAR(csv["q"][200], 0.0, 1e-3);
  // Bauer (1996): isotropic compression of a sample denser than e_i stays below e_i(p).
  const double e_i = mixture::hypoplastic::limit_void_ratios(mixture::hypoplastic::Parameters{}, 1e6).e_i;
  EXPECT_LT(csv["void_ratio"][200], e_i);
  EXPECT_LT(csv["void_ratio"][200], csv["void_ratio"][0]);
}

TEST(HypoplasticElementDriver, EveryShippedExampleRuns) {
  const fs::path dir = output / "all";
  fs::create_directories(dir);
  int examples_run = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    if (entry.path().extension() != ".txt") continue;
    const fs::path log = dir / (entry.path().stem().string() + ".log");
    EXPECT_EQ(run("--no-plot --output-dir '" + dir.string() + "' '" + entry.path().string() + "'", log), 0)
        << entry.path() << "\n" << read(log);
    const auto csv = read_csv(dir / (entry.path().stem().string() + ".csv"));
    EXPECT_GT(csv.at("p").size(), 100u) << entry.path();
    ++examples_run;
  }
  EXPECT_EQ(examples_run, 6);
}

TEST(HypoplasticElementDriver, MalformedFilesAreRefusedWithTheLine) {
  fs::create_directories(output);
  const fs::path bad = output / "bad.txt";
  std::ofstream(bad) << "model = hypoplastic\nparameter.density = 1500\n"
                        "stage = increments=10 xx=strain:0 yy=pressure:-1 zz=strain:0 xy=strain:0\n";
  EXPECT_EQ(run("--no-plot '" + bad.string() + "'", output / "bad.log"), 2);
  EXPECT_NE(read(output / "bad.log").find("bad.txt:3: stage: component 'yy' must be strain:<value> or stress:<value>"),
            std::string::npos)
      << read(output / "bad.log");
  // A model parameter error comes from the C API, naming the parameter.
  std::ofstream(bad) << "model = hypoplastic\nparameter.density = 1500\nparameter.initial_void_ratio = 0.8\n"
                        "parameter.e_i0 = 0.5\n"
                        "stage = increments=10 xx=strain:0 yy=strain:-0.01 zz=strain:0 xy=strain:0\n";
  EXPECT_EQ(run("--no-plot '" + bad.string() + "'", output / "bad.log"), 3);
  EXPECT_NE(read(output / "bad.log").find("'e_i0'"), std::string::npos) << read(output / "bad.log");
  // The standard plot sets: an unknown set, and e - log p' for a model
  // without a void ratio.
  std::ofstream(bad) << "model = hypoplastic\nparameter.density = 1500\nparameter.initial_void_ratio = 0.8\n"
                        "plots = shear\n"
                        "stage = increments=10 xx=strain:0 yy=strain:-0.01 zz=strain:0 xy=strain:0\n";
  EXPECT_EQ(run("--no-plot '" + bad.string() + "'", output / "bad.log"), 2);
  EXPECT_NE(read(output / "bad.log").find("bad.txt:4: plots: unknown set 'shear' (triaxial, compression)"),
            std::string::npos)
      << read(output / "bad.log");
  std::ofstream(bad) << "model = linear_elastic\nparameter.density = 2000\nparameter.young_modulus = 1e7\n"
                        "parameter.poisson_ratio = 0.3\n"
                        "plots = compression\n"
                        "stage = increments=10 xx=strain:0 yy=strain:-0.01 zz=strain:0 xy=strain:0\n";
  EXPECT_EQ(run("--no-plot '" + bad.string() + "'", output / "bad.log"), 2);
  EXPECT_NE(read(output / "bad.log").find("plots = compression needs a void ratio"), std::string::npos)
      << read(output / "bad.log");
}

TEST(HypoplasticElementDriver, DrawsThePlotsWithGnuplot) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path dir = output / "plots";
  fs::create_directories(dir);
  ASSERT_EQ(run("--output-dir '" + dir.string() + "' '" + examples + "/undrained_triaxial.txt'", dir / "log"), 0)
      << read(dir / "log");
  for (const char* png : {"undrained_triaxial_q_effective_vs_p_effective.png",
                          "undrained_triaxial_pore_pressure_vs_eps_yy.png",
                          // plots = triaxial: the standard set of soil mechanics
                          "undrained_triaxial_q_vs_axial_strain.png",
                          "undrained_triaxial_excess_pore_pressure_vs_axial_strain.png",
                          "undrained_triaxial_stress_path.png"}) {
    ASSERT_TRUE(fs::exists(dir / png)) << png;
    EXPECT_GT(fs::file_size(dir / png), 1000u) << png;
  }
  // Compression-positive axial strain in %, stresses in kPa, and the critical
  // state line of phi_c = 33.1 deg (the default): M = 6 sin / (3 - sin).
  const std::string script = read(dir / "undrained_triaxial.gp");
  EXPECT_NE(script.find("using (-100*column('eps_yy')):(column('q')/1000)"), std::string::npos) << script;
  const double sin_phi = std::sin(33.1 * std::acos(-1.0) / 180.0);
  char m[32];
  std::snprintf(m, sizeof m, "M = %.3f", 6.0 * sin_phi / (3.0 - sin_phi));
  EXPECT_NE(script.find(m), std::string::npos) << m << "\n" << script;
  EXPECT_NE(script.find("excess pore pressure du [kPa]"), std::string::npos);
  ASSERT_EQ(run("--output-dir '" + dir.string() + "' '" + examples + "/oedometer.txt'", dir / "log"), 0)
      << read(dir / "log");
  EXPECT_TRUE(fs::exists(dir / "oedometer_void_ratio_vs_mean_stress.png"));
  EXPECT_NE(read(dir / "oedometer.gp").find("set logscale x"), std::string::npos);
  auto csv = read_csv(dir / "undrained_triaxial.csv");
  EXPECT_GT(*std::max_element(csv["pore_pressure"].begin(), csv["pore_pressure"].end()), 5e4);
}

}  // namespace
